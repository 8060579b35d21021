// The journaled CMA-ES driver (runtime/numerics/cmaes_search.hpp): it minimises, its result does not depend
// on the thread count, and an interrupted search resumes from its journal to the same result; the
// same for the human-like gait search on a small budget.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "runtime/walker/eta_file.hpp"
#include "runtime/numerics/cmaes_search.hpp"
#include "runtime/walker/gait_search.hpp"
#include "temp_dir.hpp"

using namespace gait;

namespace {

// A shifted, badly scaled ellipsoid with its minimum 0 at x* (inside the box).
double ellipsoid(const std::vector<double>& x, std::vector<double>& extra) {
  double f = 0;
  for (std::size_t i = 0; i < x.size(); ++i) f += std::pow(10.0, double(i)) * std::pow(x[i] - 0.3 * (i + 1), 2);
  extra = {double(x.size())};
  return f;
}

const std::vector<double> kLower = {-1, -1, -1, -1}, kUpper = {2, 2, 2, 2}, kStart = {0, 0, 0, 0};

CmaesResult run(const std::string& journal_path, unsigned threads, int generations) {
  CmaesOptions o;
  o.islands = 2, o.population = 8, o.generations = generations, o.run.threads = threads, o.seed = 7;
  ResumableResults journal(journal_path, "test", cmaes_journal_columns(4, {"n"}), false, 8);
  return minimize_cmaes(ellipsoid, kLower, kUpper, kStart, o, journal, 1);
}

}  // namespace

TEST(CmaesSearch, MinimisesAnIllConditionedEllipsoid) {
  gait_test::TempDir dir("cmaes");
  const CmaesResult r = run(dir.path().string() + "/j.csv", 2, 120);
  EXPECT_EQ(r.status, Outcome::completed);
  EXPECT_LT(r.best_cost, 1e-6);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.best_x[i], 0.3 * (i + 1), 1e-3);
  EXPECT_EQ(r.evaluations, 2 * 8 * 121);  // the initial population and 120 generations, two runs
  ASSERT_EQ(r.history.size(), 2u);
  for (const auto& h : r.history)
    for (std::size_t g = 1; g < h.size(); ++g) EXPECT_LE(h[g], h[g - 1]);  // best so far never rises
}

TEST(CmaesSearch, ResultDoesNotDependOnTheThreadCount) {
  gait_test::TempDir dir("cmaes");
  const CmaesResult one = run(dir.path().string() + "/one.csv", 1, 30), two = run(dir.path().string() + "/two.csv", 2, 30);
  EXPECT_EQ(one.best_cost, two.best_cost);
  EXPECT_EQ(one.best_x, two.best_x);
  std::ifstream a(dir.path().string() + "/one.csv"), b(dir.path().string() + "/two.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf(), sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());  // the journals are byte-identical
}

TEST(CmaesSearch, AnInterruptedSearchResumesFromItsJournalToTheSameResult) {
  gait_test::TempDir dir("cmaes");
  const CmaesResult whole = run(dir.path().string() + "/whole.csv", 2, 30);
  // The first 10 generations' journal stands for a search stopped there.
  run(dir.path().string() + "/part.csv", 2, 10);
  const CmaesResult resumed = run(dir.path().string() + "/part.csv", 2, 30);
  EXPECT_EQ(resumed.resumed, 2 * 8 * 11);
  EXPECT_EQ(resumed.best_x, whole.best_x);
  EXPECT_EQ(resumed.best_cost, whole.best_cost);
}

TEST(CmaesSearch, AJournalOfAnotherSearchIsRefusedByName) {
  gait_test::TempDir dir("cmaes");
  run(dir.path().string() + "/j.csv", 1, 2);
  CmaesOptions o;
  o.islands = 2, o.population = 8, o.generations = 2, o.seed = 8;  // another seed: other points
  ResumableResults journal(dir.path().string() + "/j.csv", "test", cmaes_journal_columns(4, {"n"}), false, 8);
  try {
    minimize_cmaes(ellipsoid, kLower, kUpper, {0.5, 0, 0, 0}, o, journal, 1);
    FAIL() << "no error";
  } catch (const ResultsFileError& e) {
    EXPECT_NE(std::string(e.what()).find("j.csv"), std::string::npos) << e.what();
  }
}

// The real search on a small budget (apps/search_gait's problem: CPG constants, start and phase
// of params/gait_search_space.yaml, each evaluation a walk): the same journal for 1 and 2 threads,
// and a resumed search takes the journaled walks instead of simulating them again.
TEST(GaitSearch, SmallSearchIsDeterministicAndResumes) {
  GaitSearchSettings settings = GaitSearchSettings::from_files(default_params_dir());
  settings.strides = 3;
  double phase = -1;
  settings.start_eta = read_eta_file(default_params_dir() + "/human_gait_start.json", &phase);
  settings.start_phase = phase;
  settings.cpg_file = "cpg_human.yaml";
  const GaitSearchProblem problem(settings, load_measured_gait());
  auto cost = [&](const std::vector<double>& x, std::vector<double>& extra) {
    extra = {0.0};
    return problem.evaluate(x).cost;
  };
  CmaesOptions o;
  o.islands = 2, o.population = 5, o.generations = 1, o.sigma0 = 0.05, o.seed = 3;
  gait_test::TempDir dir("gait_search");
  auto search = [&](const std::string& name, unsigned threads, int generations) {
    o.run.threads = threads, o.generations = generations;
    ResumableResults journal(dir.path().string() + "/" + name, "small", cmaes_journal_columns(problem.dimension(), {"n"}), false, 5);
    return minimize_cmaes(cost, problem.lower(), problem.upper(), problem.start(), o, journal, 1);
  };
  const CmaesResult one = search("one.csv", 1, 1), two = search("two.csv", 2, 1);
  EXPECT_EQ(one.best_x, two.best_x);
  EXPECT_EQ(one.best_cost, two.best_cost);
  std::ifstream a(dir.path().string() + "/one.csv"), b(dir.path().string() + "/two.csv");
  std::stringstream sa, sb;
  sa << a.rdbuf(), sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
  // The start itself walks (the committed gait's start): its cost is that of a walk, not a fall.
  EXPECT_LT(problem.evaluate(problem.start()).cost, settings.fall_cost);
  const CmaesResult resumed = search("one.csv", 2, 2);
  EXPECT_EQ(resumed.resumed, 2 * 5 * 2);  // the initial populations and generation 1 from the journal
  EXPECT_EQ(resumed.evaluations, 2 * 5 * 3);
  EXPECT_LE(resumed.best_cost, one.best_cost);
}

// Contact constants in the decision vector ("contact:<name>") reach the model's contact law, and
// the rewritten contact file carries them (the walker contact-set search).
TEST(GaitSearch, ContactEntriesSetTheModelsContactLaw) {
  gait_test::TempDir dir("gait_search_space");
  const std::string space = dir.path().string() + "/space.yaml";
  std::ofstream(space) << "free:\n  - {name: \"contact:contact_damping\", unit: N s/m, lower: 20, upper: 3000}\n"
                          "  - {name: offset_knee, unit: rad, lower: 0.2, upper: 0.9}\n";
  GaitSearchSettings settings = GaitSearchSettings::from_files(default_params_dir(), space);
  settings.cpg_file = "cpg_human.yaml";
  const GaitSearchProblem problem(settings, load_measured_gait());
  EXPECT_EQ(problem.start()[0], ContactParameters::from(load_params(default_params_dir(), "contact.yaml")).damping);
  const CoupledGaitModel model(problem.model_options({750.0, 0.5}));
  EXPECT_EQ(model.contact().damping, 750.0);
  EXPECT_EQ(problem.model_options({750.0, 0.5}).cpg_parameters->get("offset_knee", "rad"), 0.5);
  const std::string text = problem.contact_file_text({750.0, 0.5}, "# test\n");
  EXPECT_NE(text.find("contact_damping:      {value: 750,"), std::string::npos) << text;
  EXPECT_EQ(problem.cpg_file_text({750.0, 0.5}, "").find("contact_damping"), std::string::npos);
  // An unknown contact constant is refused by name.
  std::ofstream(space) << "free:\n  - {name: \"contact:contact_hardness\", unit: N/m, lower: 1, upper: 2}\n";
  try {
    const GaitSearchProblem bad(GaitSearchSettings::from_files(default_params_dir(), space), load_measured_gait());
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("contact_hardness"), std::string::npos) << e.what();
  }
}
