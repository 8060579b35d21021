#include "runtime/support/resumable_results.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "runtime/support/atomic_file.hpp"
#include "runtime/support/csv_metadata.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/shared_files.hpp"

namespace gait {
namespace {

const char kFingerprintPrefix[] = "# fingerprint: ";

bool clean_field(const std::string& s) { return s.find_first_of(",\"\n\r") == std::string::npos; }

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string header_line(const std::vector<std::string>& columns) {
  std::string h = "index";
  for (const auto& c : columns) h += "," + c;
  return h;
}

}  // namespace

std::string fingerprint_hash(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;  // FNV prime
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

std::string inputs_fingerprint(const std::vector<std::string>& paths) {
  std::string text;
  auto add_file = [&](const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream content;
    if (in) content << in.rdbuf();
    // Named as reports name it, so that the same inputs give the same fingerprint on every machine.
    text += display_path(file.string()) + "\n" + (in ? content.str() : "<missing>") + "\n";
  };
  for (const std::string& path : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path, ec))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
      for (const auto& f : files) add_file(f);
    } else {
      add_file(path);
    }
  }
  return fingerprint_hash(text);
}

std::string format_field(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

namespace {
std::vector<std::string> fingerprint_items(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  for (char ch : text) {
    if (ch == ';' || ch == ',' || ch == ' ') {
      if (!item.empty()) items.push_back(item);
      item.clear();
    } else {
      item += ch;
    }
  }
  if (!item.empty()) items.push_back(item);
  return items;
}
}  // namespace

std::string fingerprint_difference(const std::string& on_file, const std::string& this_run) {
  const std::vector<std::string> a = fingerprint_items(on_file), b = fingerprint_items(this_run);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  auto shown = [&](const std::vector<std::string>& items) {
    if (i >= items.size()) return std::string("(nothing)");
    const std::string before = i > 0 && items[i - 1].find_first_of("0123456789") == std::string::npos ? items[i - 1] + " " : "";
    std::string text = before + items[i];
    return text.size() > 80 ? text.substr(0, 77) + "..." : text;
  };
  return "'" + shown(a) + "' on file, '" + shown(b) + "' in this run";
}

ResumableResults::ResumableResults(std::string path, std::string fingerprint,
                                   std::vector<std::string> columns, bool overwrite,
                                   std::size_t flush_every, std::string replace_option)
    : path_(std::move(path)),
      fingerprint_(std::move(fingerprint)),
      columns_(std::move(columns)),
      flush_every_(flush_every),
      replace_option_(std::move(replace_option)) {
  if (fingerprint_.find_first_of("\n\r") != std::string::npos)
    throw std::invalid_argument("results file '" + path_ + "': the fingerprint must be one line");
  if (flush_every_ == 0)
    throw std::invalid_argument("results file '" + path_ + "': flush_every must be >= 1");
  for (const auto& c : columns_)
    if (c.empty() || !clean_field(c) || c == "index")
      throw std::invalid_argument("results file '" + path_ + "': bad column name '" + c + "'");

  std::error_code ec;
  bool exists = std::filesystem::exists(path_, ec);
  if (exists && !overwrite) {
    load_existing();
  } else {
    std::lock_guard<std::mutex> lock(mutex_);
    write_locked();
  }
}

ResumableResults::~ResumableResults() {
  try {
    flush();
  } catch (...) {
    // A destructor must not throw; callers that care call flush() themselves.
  }
}

void ResumableResults::load_existing() {
  std::ifstream in(path_);
  if (!in) throw ResultsFileError("cannot read results file '" + path_ + "'");
  const std::string hint = replace_option_.empty() ? " (choose another output folder, or delete the file)"
                                                   : " (rerun with " + replace_option_ + " to replace it, or choose another output folder)";
  std::string line;
  if (!std::getline(in, line))
    throw ResultsFileError("results file '" + path_ + "' is empty" + hint);
  // The fingerprint: in the sidecar <name>.meta.json, or (files written before the CSV outputs
  // became plain) in a first line "# fingerprint: ...".
  std::string found;
  int line_no = 1;
  if (line.rfind(kFingerprintPrefix, 0) == 0) {
    found = line.substr(sizeof(kFingerprintPrefix) - 1);
    if (!std::getline(in, line)) line.clear();
    line_no = 2;
  } else {
    std::optional<nlohmann::json> meta;
    try {
      meta = read_csv_metadata(path_);
    } catch (const std::exception& e) {
      throw ResultsFileError(e.what() + hint);
    }
    if (!meta || !meta->contains("fingerprint") || !(*meta)["fingerprint"].is_string())
      throw ResultsFileError("'" + path_ + "' is not a results file: no fingerprint in '" + csv_metadata_path(path_) +
                             "' nor a first line '" + kFingerprintPrefix + "...'" + hint);
    found = (*meta)["fingerprint"].get<std::string>();
  }
  if (found != fingerprint_)
    throw ResultsFileError("results file '" + path_ + "' belongs to another run configuration: " +
                           fingerprint_difference(found, fingerprint_) + hint);
  if (line != header_line(columns_))
    throw ResultsFileError("results file '" + path_ + "' has columns '" + line + "', this run '" +
                           header_line(columns_) + "'" + hint);
  while (std::getline(in, line)) {
    ++line_no;
    std::vector<std::string> f = split_csv(line);
    const std::string where = "results file '" + path_ + "' line " + std::to_string(line_no);
    if (f.size() != columns_.size() + 1)
      throw ResultsFileError(where + ": " + std::to_string(f.size()) + " fields, expected " +
                             std::to_string(columns_.size() + 1));
    char* end = nullptr;
    errno = 0;
    long index = std::strtol(f[0].c_str(), &end, 10);
    if (f[0].empty() || *end != '\0' || errno != 0 || index < 0)
      throw ResultsFileError(where + ": bad index '" + f[0] + "'");
    if (!rows_.emplace(index, line).second)
      throw ResultsFileError(where + ": index " + f[0] + " appears twice");
  }
  resumed_ = rows_.size();
}

void ResumableResults::write_locked() {
  std::string content = header_line(columns_) + "\n";
  for (const auto& [index, row] : rows_) content += row + "\n";
  try {
    // The sidecar first: a results file on disk always has its fingerprint.
    if (!metadata_written_) write_csv_metadata(path_, {{"fingerprint", fingerprint_}, {"columns", columns_}});
    metadata_written_ = true;
    write_file_atomic(path_, content);
  } catch (const std::exception& e) {
    throw ResultsFileError("cannot write results file '" + path_ + "': " + e.what());
  }
  pending_ = 0;
}

bool ResumableResults::done(long index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_.count(index) != 0;
}

std::size_t ResumableResults::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rows_.size();
}

std::vector<std::string> ResumableResults::fields(long index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = rows_.find(index);
  if (it == rows_.end())
    throw std::out_of_range("results file '" + path_ + "': point " + std::to_string(index) +
                            " is not recorded");
  std::vector<std::string> f = split_csv(it->second);
  f.erase(f.begin());
  return f;
}

std::vector<long> ResumableResults::indices() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<long> out;
  out.reserve(rows_.size());
  for (const auto& kv : rows_) out.push_back(kv.first);
  return out;
}

void ResumableResults::record(long index, const std::vector<std::string>& fields) {
  if (index < 0)
    throw std::invalid_argument("results file '" + path_ + "': negative index " +
                                std::to_string(index));
  if (fields.size() != columns_.size())
    throw std::invalid_argument("results file '" + path_ + "': point " + std::to_string(index) +
                                " has " + std::to_string(fields.size()) + " fields, expected " +
                                std::to_string(columns_.size()));
  std::string row = std::to_string(index);
  for (const auto& f : fields) {
    if (!clean_field(f))
      throw std::invalid_argument("results file '" + path_ + "': field '" + f +
                                  "' contains ',', '\"' or a newline");
    row += "," + f;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!rows_.emplace(index, std::move(row)).second)
    throw std::logic_error("results file '" + path_ + "': point " + std::to_string(index) +
                           " recorded twice");
  if (++pending_ >= flush_every_) write_locked();
}

void ResumableResults::record(long index, const std::vector<double>& values) {
  std::vector<std::string> f;
  f.reserve(values.size());
  for (double v : values) f.push_back(format_field(v));
  record(index, f);
}

void ResumableResults::flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (pending_ > 0) write_locked();
}

namespace {
std::string join_fields(const std::vector<std::string>& fields) {
  std::string s;
  for (std::size_t i = 0; i < fields.size(); ++i) s += (i ? "," : "") + fields[i];
  return s;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) return fields;
    begin = comma + 1;
  }
}
}  // namespace

SweepOutcome run_resumable(
    ResumableResults& results, long n_points, unsigned n_threads,
    const std::function<std::optional<std::vector<std::string>>(long index)>& evaluate,
    const std::function<bool()>& stop, const std::string& progress_label) {
  ResumableRunOptions options;
  options.run.threads = n_threads;
  options.run.stop = stop;
  options.run.progress = !progress_label.empty();
  options.progress_label = progress_label;
  return run_resumable(results, n_points, evaluate, options);
}

SweepOutcome run_resumable(
    ResumableResults& results, long n_points,
    const std::function<std::optional<std::vector<std::string>>(long index)>& evaluate,
    const ResumableRunOptions& options) {
  if (n_points < 0) throw std::invalid_argument("run_resumable: negative number of points");
  SweepOutcome outcome;
  std::vector<long> todo;  // rank 0's list is the one handed out (distributed_for)
  for (long i = 0; i < n_points; ++i) {
    if (results.done(i))
      ++outcome.skipped;
    else
      todo.push_back(i);
  }
  std::unique_ptr<ProgressReporter> progress;
  if (options.run.progress && !todo.empty() && is_output_process())
    progress = std::make_unique<ProgressReporter>(options.progress_label, todo.size(), options.progress_style);

  // A point travels as 'r' + its fields joined by commas (no field holds a comma), an abandoned
  // one as 'a'; rank 0 records it and keeps the line for the other ranks.
  BytePacker recorded_rows;
  std::int64_t computed = 0, discarded = 0;
  try {
    distributed_for(
        todo, options.run.threads,
        [&](long index) -> std::optional<std::string> {
          std::optional<std::vector<std::string>> f = evaluate(index);
          return f ? "r" + join_fields(*f) : std::string("a");
        },
        [&](long index, std::string&& point) {
          if (point[0] == 'a') {
            ++discarded;
            return;
          }
          const std::vector<std::string> fields = split_fields(point.substr(1));
          results.record(index, fields);
          ++computed;
          if (process_count() > 1) {  // for the other ranks, after the section
            recorded_rows.put(static_cast<std::int64_t>(index));
            recorded_rows.put(point);
          }
          if (progress) progress->advance();
          if (options.on_record) options.on_record(index, fields);
        },
        options.run.stop);
  } catch (...) {
    results.flush();
    throw;
  }
  results.flush();
  if (progress) progress->finish();
  // Every rank ends with rank 0's points and counts (the others' files are not written).
  BytePacker summary;
  summary.put(computed);
  summary.put(discarded);
  summary.put(recorded_rows.bytes());
  broadcast_from_root(summary.bytes());
  ByteReader r(summary.bytes());
  outcome.computed = static_cast<std::size_t>(r.get_int());
  outcome.discarded = static_cast<std::size_t>(r.get_int());
  if (!is_output_process()) {
    const std::string rows = r.get_string();
    ByteReader row(rows);
    while (!row.at_end()) {
      const long index = static_cast<long>(row.get_int());
      const std::string point = row.get_string();
      if (!results.done(index)) results.record(index, split_fields(point.substr(1)));
    }
  }
  outcome.status = outcome.skipped + outcome.computed == static_cast<std::size_t>(n_points)
                       ? Outcome::completed
                       : Outcome::interrupted;
  return outcome;
}

}  // namespace gait
