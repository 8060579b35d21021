#include "runtime/support/evaluation_journal.hpp"

#include <cstdint>
#include <utility>

#include "runtime/support/distributed.hpp"

namespace gait {

EvaluationJournal::EvaluationJournal(ResumableResults& results, std::size_t decision_column,
                                     std::size_t decision_count, std::string stale_hint)
    : results_(results),
      decision_column_(decision_column),
      decision_count_(decision_count),
      stale_hint_(std::move(stale_hint)) {
  if (decision_column_ + decision_count_ > results_.columns().size())
    throw std::invalid_argument("EvaluationJournal: decision columns " + std::to_string(decision_column_) + "+" +
                                std::to_string(decision_count_) + " beyond the " +
                                std::to_string(results_.columns().size()) + " columns of " + results_.path());
}

std::optional<std::vector<std::string>> EvaluationJournal::replay(long index, const std::vector<double>& decision) const {
  if (!results_.done(index)) return std::nullopt;
  std::vector<std::string> f = results_.fields(index);
  const std::string where = "'" + results_.path() + "': evaluation " + std::to_string(index);
  if (decision.size() != decision_count_)
    throw ResultsFileError(where + " is replayed with " + std::to_string(decision.size()) +
                           " coordinates, the journal has " + std::to_string(decision_count_) + ": " + stale_hint_);
  for (std::size_t k = 0; k < decision_count_; ++k) {
    const std::string given = format_field(decision[k]);
    const std::string& recorded = f[decision_column_ + k];
    if (recorded != given)
      throw ResultsFileError(where + " was recorded for another decision vector (" +
                             results_.columns()[decision_column_ + k] + " = " + recorded + " there, " + given +
                             " in this run): " + stale_hint_);
  }
  return f;
}

void EvaluationJournal::record(long index, const std::vector<std::string>& fields) { results_.record(index, fields); }

void EvaluationJournal::record(long index, const std::vector<double>& values) { results_.record(index, values); }

std::vector<std::string> EvaluationJournal::evaluate(long index, const std::vector<double>& decision,
                                                     const std::function<std::vector<std::string>()>& evaluate,
                                                     bool* replayed) {
  if (std::optional<std::vector<std::string>> f = replay(index, decision)) {
    if (replayed) *replayed = true;
    return std::move(*f);
  }
  std::vector<std::string> fields = evaluate();
  record(index, fields);
  if (replayed) *replayed = false;
  return fields;
}

void EvaluationJournal::send(long index, const std::vector<double>& values) {
  BytePacker report;
  report.put(static_cast<std::int64_t>(index));
  report.put(values);
  report_to_root(report.bytes());
}

std::function<void(std::string&&)> EvaluationJournal::receiver() {
  return [this](std::string&& bytes) {
    ByteReader r(bytes);
    const long index = static_cast<long>(r.get_int());
    record(index, r.get_doubles());
  };
}

}  // namespace gait
