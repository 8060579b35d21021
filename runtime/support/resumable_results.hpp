// Point-by-point results of sweeps and swarms that survive interruption and can be resumed.
//
// A sweep over, e.g., the hydraulic stiffness k of paper section 3.2 or a swarm over the Poincare
// map of section 3.3 costs one stride simulation per point. Each finished point is one CSV line
// keyed by its integer index:
//
//   index,<column 1>,<column 2>,...
//   0,<field>,<field>,...
//   1,...
//
// with the run configuration's fingerprint beside it in <name>.meta.json (runtime/support/csv_metadata.hpp;
// files with it in a first line "# fingerprint: ..." are read too). On start, an existing file with the same
// fingerprint and columns is read and its indices count as done; a different one is an error that
// names the file, unless overwriting is asked for. The whole file is rewritten atomically (temp +
// rename, AtomicFile) after each point or batch, so a crash or Ctrl-C never leaves a truncated
// line, and lines are sorted by index, so the final file is byte-identical whatever the thread
// count and whatever the interruption history (given deterministic point values).
#pragma once
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/support/interrupt.hpp"
#include "runtime/support/run_options.hpp"
#include "runtime/support/parallel_map.hpp"

namespace gait {

// A results file that does not belong to this run (other fingerprint or columns) or is malformed.
// The message names the file.
struct ResultsFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A short fingerprint for a long configuration text (all parameters, model version, options):
// 16 hex digits of its 64-bit FNV-1a hash. Deterministic across platforms and runs.
std::string fingerprint_hash(std::string_view configuration_text);

// The fingerprint of input files by their contents: each path that is a directory stands for
// the regular files directly in it (sorted by name), each other path for itself; a missing file
// counts as missing. A results file records this so that a changed parameter file, data file or
// start state refuses a resume instead of mixing results of two configurations.
std::string inputs_fingerprint(const std::vector<std::string>& paths);

// The first setting in which two fingerprints differ, as "'<on file>' on file, '<this run>' in this
// run": the texts are compared item by item (items separated by ';', ',' or spaces), each shown
// with the item before it, which names the setting ("cycles 60").
std::string fingerprint_difference(const std::string& on_file, const std::string& this_run);

// Formats a double so that it reads back to the same bits ("%.17g"); non-finite values are
// written as nan, inf, -inf.
std::string format_field(double value);

class ResumableResults {
 public:
  // `path`: the results file (its directory must exist). `fingerprint`: one line of any text
  // without newlines (see fingerprint_hash for long configurations). `columns`: value column names
  // (not "index"), each a non-empty CSV field without ',', '"' or newlines. `flush_every`: rewrite
  // the file after this many new points (>= 1); flush() and the destructor write the rest. If the
  // file exists: same fingerprint and columns -> its points are loaded; otherwise ResultsFileError,
  // unless `overwrite` (then it is replaced). A new file is written at once with its header, so the
  // fingerprint is on disk before the first point. Throws ResultsFileError on I/O and format
  // errors; a fingerprint that differs is one line naming the first setting that differs and
  // `replace_option`, the option of the app that replaces the file (empty: none).
  ResumableResults(std::string path, std::string fingerprint, std::vector<std::string> columns,
                   bool overwrite = false, std::size_t flush_every = 1, std::string replace_option = {});
  ~ResumableResults();  // flushes pending points (errors are swallowed: call flush() to see them)
  ResumableResults(const ResumableResults&) = delete;
  ResumableResults& operator=(const ResumableResults&) = delete;

  // Thread safe. done(i): point i is recorded (loaded from the file or recorded by this run).
  bool done(long index) const;
  std::size_t size() const;
  // The recorded fields of point i (without the index); throws std::out_of_range if not done.
  std::vector<std::string> fields(long index) const;
  // Indices recorded so far, increasing.
  std::vector<long> indices() const;

  // Records point `index` (>= 0, not yet done) with one field per column, and rewrites the file
  // if `flush_every` new points are pending. Thread safe (the file write is serialised: one
  // object per file per process). Throws std::invalid_argument for a bad index/field count or
  // fields containing ',', '"' or newlines, std::logic_error if already done, ResultsFileError on
  // write failure.
  void record(long index, const std::vector<std::string>& fields);
  void record(long index, const std::vector<double>& values);  // fields via format_field
  // Writes the file now if points are pending.
  void flush();

  const std::string& path() const { return path_; }
  const std::string& fingerprint() const { return fingerprint_; }
  const std::vector<std::string>& columns() const { return columns_; }
  // Number of points loaded from an existing file at construction.
  std::size_t resumed() const { return resumed_; }

 private:
  void load_existing();
  void write_locked();
  std::string path_, fingerprint_;
  std::vector<std::string> columns_;
  std::size_t flush_every_, pending_ = 0, resumed_ = 0;
  std::string replace_option_;  // the option that replaces a file of another configuration (hint)
  bool metadata_written_ = false;  // the sidecar is written once per object (the fingerprint is fixed)
  mutable std::mutex mutex_;
  std::map<long, std::string> rows_;  // index -> rendered line without newline
};

struct SweepOutcome {
  Outcome status = Outcome::completed;
  std::size_t computed = 0;   // points evaluated and recorded by this call
  std::size_t skipped = 0;    // points already done (resumed) and not evaluated again
  std::size_t discarded = 0;  // points whose evaluation returned nullopt (abandoned mid-way)
};

// Evaluates the points 0..n_points-1 not yet in `results` on `n_threads` threads (0 = all cores)
// and records each as soon as it is finished. `evaluate(i)` returns the point's fields, or
// std::nullopt to abandon the point (e.g. it noticed interrupted() mid-simulation): nothing is
// recorded and it is run again on resume. It must be thread safe and deterministic in i.
// Stops scheduling new points once `stop()` is true (default: gait::interrupted()), finishes the
// ones in flight and returns; status is completed iff all n_points are done afterwards (so a stop
// request or an abandoned point gives interrupted). The file is flushed before returning.
// Exceptions from evaluate are rethrown (first by index, see parallel_for) after the points
// finished so far are written. A non-empty `progress_label` shows a ProgressReporter (default
// options: only on a terminal, only after 2 s) over the points still to do.
//
// Under MPI (runtime/support/distributed.hpp) the points are shared out over the ranks; rank 0 records
// them and writes the file, and every rank returns with rank 0's points and counts.
SweepOutcome run_resumable(
    ResumableResults& results, long n_points, unsigned n_threads,
    const std::function<std::optional<std::vector<std::string>>(long index)>& evaluate,
    const std::function<bool()>& stop = interrupted, const std::string& progress_label = "");

struct ResumableRunOptions {
  // Threads of one process (0 = all cores); stop: no new points once true; progress: a line
  // labelled progress_label over the points to do, in progress_style.
  RunOptions run;
  std::string progress_label = "points";
  ProgressReporter::Options progress_style;
  // Called after each newly computed point was recorded (on rank 0, one call at a time).
  std::function<void(long index, const std::vector<std::string>& fields)> on_record;
};
// The same with all options.
SweepOutcome run_resumable(
    ResumableResults& results, long n_points,
    const std::function<std::optional<std::vector<std::string>>(long index)>& evaluate,
    const ResumableRunOptions& options);

}  // namespace gait
