// Reading comma-separated tables with messages that name the file, the line and the column: the
// measured records (gait_data.hpp) and the time-normalised stride tables (stride_import.hpp).
#pragma once
#include <string>
#include <vector>

namespace gait {

// A CSV file as header fields plus data rows, each with its 1-based line number. Blank lines at
// the end of the file are ignored; a blank line between rows is an error (a truncated or merged
// file, not a formatting choice). Fields are trimmed of blanks.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
};

// Throws DataError: unreadable or empty file, no data rows, an empty or repeated column name, a
// row with another number of fields than the header.
CsvTable read_csv_table(const std::string& path);
// The field as a finite number; DataError naming the file, line and column otherwise.
double parse_number(const std::string& field, const std::string& path, int line, const std::string& column);
// Index of the header's column `name`; DataError naming the file and the column if absent.
std::size_t column_index(const CsvTable& table, const std::string& path, const std::string& name);
// "'<path>', line <n>" and "'<path>', line <n>, column '<name>'", the start of every message.
std::string where(const std::string& path, int line);
std::string where(const std::string& path, int line, const std::string& column);

}  // namespace gait
