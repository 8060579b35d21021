#include "runtime/signals/csv_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "runtime/support/parameters.hpp"

namespace gait {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();  // trailing empty field
  return fields;
}

}  // namespace

std::string where(const std::string& path, int line) {
  return "'" + path + "', line " + std::to_string(line);
}

std::string where(const std::string& path, int line, const std::string& column) {
  return where(path, line) + ", column '" + column + "'";
}

CsvTable read_csv_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw DataError("cannot open gait data file '" + path + "'");
  std::vector<std::string> text;
  for (std::string line; std::getline(in, line);) text.push_back(line);
  while (!text.empty() && trim(text.back()).empty()) text.pop_back();
  if (text.empty()) throw DataError("'" + path + "' is empty (no header line)");

  // A UTF-8 byte-order mark (spreadsheet exports) would otherwise become part of the first name.
  if (text[0].rfind("\xEF\xBB\xBF", 0) == 0) text[0].erase(0, 3);

  CsvTable table;
  table.header = split_fields(text[0]);
  std::set<std::string> seen;
  for (const auto& name : table.header) {
    if (name.empty()) throw DataError(where(path, 1) + ": empty column name in the header");
    if (!seen.insert(name).second)
      throw DataError(where(path, 1, name) + ": column name appears twice in the header");
  }
  for (std::size_t i = 1; i < text.size(); ++i) {
    const int line = static_cast<int>(i) + 1;
    if (trim(text[i]).empty()) throw DataError(where(path, line) + ": blank line between rows");
    auto fields = split_fields(text[i]);
    if (fields.size() != table.header.size()) {
      throw DataError(where(path, line) + ": " + std::to_string(fields.size()) +
                      " fields, the header has " + std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
    table.lines.push_back(line);
  }
  if (table.rows.empty()) throw DataError("'" + path + "' has a header but no data rows");
  return table;
}

double parse_number(const std::string& field, const std::string& path, int line,
                    const std::string& column) {
  const char* begin = field.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (field.empty() || end != begin + field.size() || errno == ERANGE)
    throw DataError(where(path, line, column) + ": '" + field + "' is not a number");
  if (!std::isfinite(v))
    throw DataError(where(path, line, column) + ": value '" + field + "' is not finite");
  return v;
}

std::size_t column_index(const CsvTable& table, const std::string& path,
                         const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  if (it == table.header.end())
    throw DataError(where(path, 1, name) + ": required column is missing from the header");
  return static_cast<std::size_t>(it - table.header.begin());
}

}  // namespace gait
