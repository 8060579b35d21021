// One journaled evaluation: the record that lets an interrupted study resume where it stopped.
//
// Every study of the project evaluates decision vectors that each cost one or more simulations:
// a swarm's particles and a CMA-ES island's samples (the Poincare map, paper section 3.3), the
// knee fit's (k, c, ...) runs (section 3.2), the continuation's knee stiffnesses. Each
// evaluation is one row of a ResumableResults file, keyed by its index:
//
//   index,<value columns ...>,<decision columns ...>,<more value columns ...>
//
// where the decision vector occupies `decision_count` consecutive columns starting at column
// `decision_column` (0 = the first column after the index). Because each study is deterministic
// given its evaluations' values, replaying it with the recorded values reproduces the same
// decision vectors; an index whose recorded decision vector differs from the replayed one means
// the journal belongs to another study, and is refused with a message naming the file, the
// evaluation and the first coordinate that differs. Decision vectors are compared in their
// written form (format_field, which reads back to the same bits), so the check is exact.
//
// Threads: replay, record and evaluate may be called from any thread (ResumableResults is thread
// safe). MPI (runtime/support/distributed.hpp): rank 0 alone writes the file. A worker rank's
// evaluation reaches it as a report: inside a distributed_for section, send(index, values) packs
// the row and report_to_root()s it, and the section's on_report is receiver(), which records it
// on rank 0 (in one process it records at once).
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/support/resumable_results.hpp"

namespace gait {

class EvaluationJournal {
 public:
  // `results`: the file (not owned; must outlive the journal). The decision vector is in the
  // `decision_count` columns from `decision_column` on. `stale_hint`: what to do about a journal
  // of another study, appended to the refusal ("use a fresh output folder").
  EvaluationJournal(ResumableResults& results, std::size_t decision_column, std::size_t decision_count,
                    std::string stale_hint);

  // The recorded fields of evaluation `index` (every column, decision included), or nullopt if it
  // has not been recorded. Throws ResultsFileError if it was recorded for another decision
  // vector, or with another number of columns.
  std::optional<std::vector<std::string>> replay(long index, const std::vector<double>& decision) const;

  // Records evaluation `index`: one field per column. The number form writes each value with
  // format_field. Throws what ResumableResults::record throws.
  void record(long index, const std::vector<std::string>& fields);
  void record(long index, const std::vector<double>& values);

  // The recorded fields, or else `evaluate()`'s (one per column), recorded now. `replayed` (if
  // given) says which.
  std::vector<std::string> evaluate(long index, const std::vector<double>& decision,
                                    const std::function<std::vector<std::string>()>& evaluate,
                                    bool* replayed = nullptr);

  // Inside a distributed_for compute on any rank: records `values` of evaluation `index` on rank 0
  // (through report_to_root; the section's on_report must be receiver()).
  static void send(long index, const std::vector<double>& values);
  // The on_report of a distributed_for section whose computes send(): records each row.
  std::function<void(std::string&&)> receiver();

  void flush() { results_.flush(); }
  ResumableResults& results() { return results_; }
  const ResumableResults& results() const { return results_; }

 private:
  ResumableResults& results_;
  std::size_t decision_column_, decision_count_;
  std::string stale_hint_;
};

}  // namespace gait
