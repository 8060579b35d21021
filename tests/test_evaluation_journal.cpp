// The one journaled-evaluation primitive (runtime/support/evaluation_journal.hpp): an evaluation
// is replayed only for the decision vector it was recorded for, evaluated and recorded otherwise,
// and a journal of another study is refused with the file, the evaluation and the coordinate.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/support/distributed.hpp"
#include "runtime/support/evaluation_journal.hpp"
#include "temp_dir.hpp"

namespace {

using gait::EvaluationJournal;
using gait::ResumableResults;

// A study's row: cost, then a two-coordinate decision vector, then one more value column.
const std::vector<std::string> kColumns = {"cost", "x0", "x1", "steps"};

std::vector<std::string> row(double cost, const std::vector<double>& x, double steps) {
  return {gait::format_field(cost), gait::format_field(x[0]), gait::format_field(x[1]), gait::format_field(steps)};
}

}  // namespace

TEST(EvaluationJournal, EvaluatesOnceAndReplaysTheRecordedFieldsAfterARestart) {
  gait_test::TempDir dir("evaluation_journal");
  const std::string path = dir.path().string() + "/journal.csv";
  const std::vector<double> x = {0.1, 1.0 / 3.0};
  int evaluations = 0;
  auto evaluate = [&] {
    ++evaluations;
    return row(2.5, x, 17);
  };
  {
    ResumableResults file(path, "study", kColumns);
    EvaluationJournal journal(file, 1, 2, "use a fresh folder");
    bool replayed = true;
    EXPECT_EQ(journal.evaluate(4, x, evaluate, &replayed), row(2.5, x, 17));
    EXPECT_FALSE(replayed);
    EXPECT_EQ(journal.evaluate(4, x, evaluate, &replayed), row(2.5, x, 17));
    EXPECT_TRUE(replayed);
    EXPECT_EQ(evaluations, 1);
  }
  // A new process (the file read back): the same vector replays without evaluating.
  ResumableResults file(path, "study", kColumns);
  EvaluationJournal journal(file, 1, 2, "use a fresh folder");
  EXPECT_FALSE(journal.replay(5, x).has_value());
  const auto replayed = journal.replay(4, x);
  ASSERT_TRUE(replayed.has_value());
  EXPECT_EQ(*replayed, row(2.5, x, 17));
  EXPECT_EQ(std::stod((*replayed)[3]), 17.0);
  EXPECT_EQ(evaluations, 1);
}

TEST(EvaluationJournal, AnotherDecisionVectorIsRefusedNamingTheFileEvaluationAndCoordinate) {
  gait_test::TempDir dir("evaluation_journal_refused");
  const std::string path = dir.path().string() + "/journal.csv";
  ResumableResults file(path, "study", kColumns);
  EvaluationJournal journal(file, 1, 2, "use a fresh folder");
  journal.record(0, row(1.0, {0.5, 0.25}, 3));
  // The last bit of x1 differs: an exact check, not a tolerance.
  const double moved = std::nextafter(0.25, 1.0);
  try {
    journal.replay(0, {0.5, moved});
    FAIL() << "a journal of another decision vector was replayed";
  } catch (const gait::ResultsFileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("evaluation 0"), std::string::npos) << message;
    EXPECT_NE(message.find("x1 = 0.25 there"), std::string::npos) << message;
    EXPECT_NE(message.find(gait::format_field(moved) + " in this run"), std::string::npos) << message;
    EXPECT_NE(message.find("use a fresh folder"), std::string::npos) << message;
  }
  EXPECT_THROW(journal.replay(0, {0.5}), gait::ResultsFileError);  // another dimension
  // Decision columns beyond the file's are a programming error, caught at construction.
  EXPECT_THROW(EvaluationJournal(file, 3, 2, ""), std::invalid_argument);
}

TEST(EvaluationJournal, RowsSentFromADistributedSectionAreRecordedOnce) {
  gait_test::TempDir dir("evaluation_journal_sent");
  ResumableResults file(dir.path().string() + "/journal.csv", "study", kColumns);
  EvaluationJournal journal(file, 1, 2, "");
  const std::vector<long> items = {0, 1, 2, 3};
  const bool complete = gait::distributed_for(
      items, 2,
      [&](long i) -> std::optional<std::string> {
        EvaluationJournal::send(10 + i, {static_cast<double>(i), 0.5 * i, -1.0 * i, 7});
        return std::string();
      },
      [](long, std::string&&) {}, {}, journal.receiver());
  ASSERT_TRUE(complete);
  EXPECT_EQ(file.size(), 4u);
  for (long i : items) {
    const auto f = journal.replay(10 + i, {0.5 * i, -1.0 * i});
    ASSERT_TRUE(f.has_value()) << i;
    EXPECT_EQ((*f)[0], gait::format_field(static_cast<double>(i)));
  }
}
