// Design by simulation (runtime/design): the design space, the objectives and constraints, the
// recommendation rule, the brute-force comparison on fronts with known answers, and a small real
// study of TF19's gait resumed from its journal on another thread count (tests/mpi: on 3 ranks).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "runtime/design/design_study.hpp"
#include "runtime/presentation/design_report.hpp"
#include "runtime/support/shared_files.hpp"
#include "runtime/walker/named_gait.hpp"
#include "tests/params_copy.hpp"
#include "tests/sanitizer_build.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {

CoupledGaitOptions single_axis() {
  CoupledGaitOptions o;
  o.prosthesis_model = "prosthesis_single_axis";
  return o;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "(no ParameterError)";
}

DesignRecord record_with(const std::string& outcome, std::vector<double> objectives, long index) {
  DesignRecord r;
  r.index = index;
  r.outcome = outcome;
  r.objectives = std::move(objectives);
  r.values = {1.0, 1.0};
  r.converged = outcome != "not_periodic";
  return r;
}

}  // namespace

TEST(DesignSpace, TheDefaultFreeParametersAreTheKneesAndTheFourBarsLowerMount) {
  const DesignSpace four_bar(CoupledGaitOptions{}, {});
  EXPECT_EQ(four_bar.names(), (std::vector<std::string>{"hydraulic_stiffness", "hydraulic_damping", "cylinder_lower_offset"}));
  EXPECT_TRUE(four_bar.parameters()[0].log_scale);
  EXPECT_TRUE(four_bar.parameters()[1].log_scale);
  EXPECT_FALSE(four_bar.parameters()[2].log_scale);  // a mount offset may be negative
  EXPECT_EQ(four_bar.current(), (std::vector<double>{20400, 1020, 0.0}));
  const DesignSpace knee(single_axis(), {});
  EXPECT_EQ(knee.names(), (std::vector<std::string>{"knee_stiffness", "knee_damping"}));
}

TEST(DesignSpace, UnitCoordinatesRoundTripAndSpanLogarithmicRangesInLog) {
  const DesignSpace space(CoupledGaitOptions{}, {});
  const std::vector<double> x = {3000, 50, 0.01};
  const std::vector<double> back = space.from_unit(space.to_unit(x));
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(back[i], x[i], 1e-12 * std::max(1.0, std::abs(x[i])));
  const std::vector<double> mid = space.from_unit({0.5, 0.5, 0.5});
  const DesignParameter& k = space.parameters()[0];
  EXPECT_NEAR(mid[0], std::sqrt(k.lower * k.upper), 1e-9 * mid[0]);  // the geometric middle of k's range
  EXPECT_NEAR(mid[2], 0.02, 1e-15);                                    // the arithmetic middle of the mount's
  EXPECT_NEAR(space.distance(space.from_unit({0, 0, 0}), space.from_unit({1, 1, 1})), std::sqrt(3.0), 1e-12);
}

TEST(DesignSpace, BadFreeParametersAreRefusedNamingTheFile) {
  EXPECT_NE(message_of([] { DesignSpace(single_axis(), {"nonsense"}); }).find("no prosthesis constant 'nonsense'"),
            std::string::npos);
  const std::string no_range = message_of([] { DesignSpace(single_axis(), {"knee_stop_stiffness"}); });
  EXPECT_NE(no_range.find("prosthesis_single_axis.yaml:"), std::string::npos) << no_range;
  EXPECT_NE(no_range.find("has no fit_range"), std::string::npos) << no_range;
  EXPECT_NE(message_of([] { DesignSpace(single_axis(), {"k", "knee_stiffness"}); }).find("given twice"), std::string::npos);
  DesignSpace space(single_axis(), {});
  EXPECT_NE(message_of([&] { space.set_range("k", 0.1, 10); }).find("outside its fit_range"), std::string::npos);
  EXPECT_NE(message_of([&] { space.set_range("ankle_stiffness", 1, 10); }).find("not a free design parameter"), std::string::npos);
  space.set_range("k", 10, 100);
  EXPECT_EQ(space.parameters()[0].lower, 10);
  EXPECT_EQ(space.parameters()[0].upper, 100);
}

TEST(DesignSpace, ADesignsConstantsAreTheModelsKneeConstants) {
  const DesignSpace space(single_axis(), {});
  const CoupledGaitModel model(space.model_at({123.0, 4.5}));
  const auto [k, c] = model.knee_constants();
  EXPECT_EQ(k.name, "knee_stiffness");
  EXPECT_EQ(k.value, 123.0);
  EXPECT_EQ(c.value, 4.5);
  EXPECT_EQ(k.unit, "N m/rad");
}

// A resume must never mix designs of two studies: every setting of params/design_study.yaml, the
// seed, the design count and the free ranges change the journal's fingerprint.
TEST(DesignStudy, EverySettingOfTheStudyChangesItsJournalsFingerprint) {
  DesignStudyOptions o;
  o.base = single_axis();
  const DesignSpace space(o.base, {});
  const DesignStudySettings base;
  const std::string reference = study_fingerprint(o, space, base, "tune_prosthesis");
  EXPECT_EQ(study_fingerprint(o, space, base, "tune_prosthesis"), reference);
  EXPECT_NE(study_fingerprint(o, space, base, "tune_prosthesis grid"), reference);
  const std::vector<std::pair<const char*, std::function<void(DesignStudySettings&)>>> changes = {
      {"population", [](DesignStudySettings& s) { s.population += 2; }},
      {"crossover_probability", [](DesignStudySettings& s) { s.crossover_probability = 0.9; }},
      {"crossover_distribution", [](DesignStudySettings& s) { s.crossover_distribution = 12; }},
      {"mutation_distribution", [](DesignStudySettings& s) { s.mutation_distribution = 25; }},
      {"settle_iterates", [](DesignStudySettings& s) { s.settle_iterates += 1; }},
      {"walk_in_iterates", [](DesignStudySettings& s) { s.walk_in_iterates += 1; }},
      {"walk_strides", [](DesignStudySettings& s) { s.walk_strides += 1; }},
      {"refine_iterations", [](DesignStudySettings& s) { s.refine_iterations += 1; }},
      {"chord_refinement", [](DesignStudySettings& s) { s.chord_refinement = !s.chord_refinement; }},
      {"residual_max", [](DesignStudySettings& s) { s.residual_max = 2e-8; }},
      {"largest_modulus_max", [](DesignStudySettings& s) { s.largest_modulus_max = 0.9; }},
      {"speed_tolerance", [](DesignStudySettings& s) { s.speed_tolerance = 0.1; }},
      {"infeasible_objective", [](DesignStudySettings& s) { s.infeasible_objective = 1e6; }}};
  for (const auto& [name, change] : changes) {
    DesignStudySettings changed = base;
    change(changed);
    EXPECT_NE(study_fingerprint(o, space, changed, "tune_prosthesis"), reference) << name;
  }
  DesignStudyOptions other = o;
  other.seed += 1;
  EXPECT_NE(study_fingerprint(other, space, base, "tune_prosthesis"), reference) << "seed";
  other = o;
  other.designs += 20;
  EXPECT_NE(study_fingerprint(other, space, base, "tune_prosthesis"), reference) << "designs";
  DesignSpace narrower(o.base, {});
  narrower.set_range("knee_damping", 1.0, 10.0);
  EXPECT_NE(study_fingerprint(o, narrower, base, "tune_prosthesis"), reference) << "range";
}

TEST(DesignObjectives, SquaredTorquesIntegrateByTheTrapezoidRuleOverTheWindow) {
  Trajectory tr;
  tr.names = {"t", "tau_hip1", "tau_hip2", "tau_knee", "tau_ankle"};
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3;
    tr.rows.push_back({t, 1.0, 2.0, 3.0, t});  // 1 + 4 + 9 + t^2
  }
  // Over [0.5, 1.5]: 14 + (1.5^3 - 0.5^3) / 3; the trapezoid rule's error on t^2 is h^2 (b - a) / 6.
  const double exact = 14.0 + (1.5 * 1.5 * 1.5 - 0.125) / 3.0;
  EXPECT_NEAR(squared_torque_integral(tr, 0.5, 1.5), exact, 2e-7);
  EXPECT_NEAR(squared_torque_integral(tr, 0.0, 2.0), 28.0 + 8.0 / 3.0, 1e-6);
}

TEST(DesignObjectives, TheObjectivesOfAWalkAreItsAsymmetriesPeakEffortAndDistance) {
  GaitQuality q;
  q.ok = true;
  q.step_time_symmetry = 4, q.step_length_symmetry = 6, q.force_peak_healthy = 1.3;
  q.thigh_rms = 3, q.knee_rms = 4, q.ankle_rms = 12;
  q.stride_length = 2.0;
  q.healthy_cycle.t_start = 0, q.healthy_cycle.t_end = 1;
  Trajectory tr;
  tr.names = {"t", "tau_hip1", "tau_hip2", "tau_knee", "tau_ankle"};
  for (int i = 0; i <= 10; ++i) tr.rows.push_back({0.1 * i, 10.0, 0.0, 0.0, 0.0});
  const std::vector<double> f = walk_objectives(q, tr);
  ASSERT_EQ(f.size(), design_objectives().size());
  EXPECT_EQ(f[0], 4);
  EXPECT_EQ(f[1], 6);
  EXPECT_EQ(f[2], 1.3);
  EXPECT_NEAR(f[3], 100.0 / 2.0, 1e-9);                       // 100 (N m)^2 for 1 s, over 2 m
  EXPECT_NEAR(f[4], std::sqrt((9.0 + 16.0 + 144.0) / 3), 1e-12);
  q.ok = false;
  for (double v : walk_objectives(q, tr)) EXPECT_TRUE(std::isnan(v));
}

TEST(DesignConstraints, EachMissedConstraintIsNamedAndOnlyAFeasibleDesignHasNoViolation) {
  DesignStudySettings s;
  const auto judged = [&](double residual, double modulus, double speed, bool walked = true, bool cycle = true) {
    DesignRecord r;
    r.converged = residual < 1e-8;
    r.scaled_residual = residual, r.largest_modulus = modulus, r.walk_speed = speed;
    judge_constraints(r, walked, cycle, 0.8, s);
    return r;
  };
  const DesignRecord ok = judged(1e-9, 0.5, 0.81);
  EXPECT_EQ(ok.outcome, "feasible");
  EXPECT_EQ(ok.violation, 0);
  EXPECT_EQ(judged(1e-6, 0.5, 0.81).outcome, "not_periodic");
  EXPECT_EQ(judged(1e-9, 1.2, 0.81).outcome, "unstable");
  EXPECT_EQ(judged(1e-9, 0.85, 0.81).outcome, "low_margin");
  EXPECT_EQ(judged(1e-9, 0.5, 0.9).outcome, "speed");          // 12.5 % fast
  EXPECT_EQ(judged(1e-9, 0.5, 0.83).outcome, "feasible");      // 3.75 %: inside 5 %
  EXPECT_EQ(judged(1e-9, 0.5, 0.81, false).outcome, "fell");
  EXPECT_EQ(judged(1e-9, 0.5, 0.81, true, false).outcome, "no_cycle");
  // The further out, the larger the violation; every infeasible design ranks above every feasible one.
  EXPECT_LT(judged(1e-9, 0.85, 0.81).violation, judged(1e-9, 0.95, 0.81).violation);
  EXPECT_LT(judged(1e-9, 0.5, 0.9).violation, judged(1e-9, 0.5, 1.0).violation);
  DesignRecord feasible = ok;
  feasible.objectives = {50, 50, 3, 1e5, 40};
  const DesignRecord barely = judged(1e-9, 0.8000001, 0.81);
  for (double v : search_objectives(barely, s))
    for (double w : search_objectives(feasible, s)) EXPECT_GT(v, w);
}

TEST(DesignStudy, AnUnstableOrNonPeriodicDesignIsNeverRecommended) {
  std::vector<DesignRecord> designs = {
      record_with("feasible", {5, 5, 5, 5, 5}, 0),      // the current setting
      record_with("unstable", {0, 0, 0, 0, 0}, 1),      // best in everything, but unstable
      record_with("not_periodic", {0.1, 0.1, 0.1, 0.1, 0.1}, 2),
      record_with("low_margin", {0.2, 0.2, 0.2, 0.2, 0.2}, 3),
      record_with("feasible", {4, 4, 4, 4, 6}, 4),      // a trade-off against the current
      record_with("feasible", {1, 9, 9, 9, 9}, 5)};
  EXPECT_EQ(feasible_pareto_set(designs), (std::vector<std::size_t>{0, 4, 5}));
  bool dominates = true;
  const long chosen = recommended_design(designs, feasible_pareto_set(designs), &dominates);
  EXPECT_TRUE(chosen == 0 || chosen == 4 || chosen == 5) << chosen;
  EXPECT_FALSE(dominates);
  // A feasible design better than the current one in every objective is preferred to the trade-offs.
  designs.push_back(record_with("feasible", {4.5, 4.5, 4.5, 4.5, 4.5}, 6));
  EXPECT_EQ(recommended_design(designs, feasible_pareto_set(designs), &dominates), 6);
  EXPECT_TRUE(dominates);
  // No feasible design: nothing is recommended.
  for (DesignRecord& r : designs) r.outcome = "unstable";
  EXPECT_EQ(recommended_design(designs, feasible_pareto_set(designs)), -1);
}

namespace {

// An 11 x 11 grid over (x, y) in [0, 1]^2 with f1 = x, f2 = 1 - x + y: its front is the row y = 0.
std::vector<DesignRecord> analytic_grid(int n) {
  std::vector<DesignRecord> grid;
  for (int row = 0; row < n; ++row)
    for (int i = 0; i < n; ++i) {
      const double x = static_cast<double>(i) / (n - 1), y = static_cast<double>(row) / (n - 1);
      grid.push_back(record_with("feasible", {x, 1 - x + y, 0, 0, 0}, row * n + i));
    }
  return grid;
}

std::vector<DesignRecord> analytic_study(const std::vector<double>& xs, double y, std::vector<std::vector<double>>& unit) {
  std::vector<DesignRecord> study;
  unit.clear();
  for (double x : xs) {
    study.push_back(record_with("feasible", {x, 1 - x + y, 0, 0, 0}, static_cast<long>(study.size())));
    unit.push_back({x, y});
  }
  return study;
}

}  // namespace

TEST(DesignStudy, TheBruteForceComparisonAgreesOnAFrontWithinTheGridsResolutionOnly) {
  const int n = 11;
  const std::vector<DesignRecord> grid = analytic_grid(n);
  const std::vector<std::size_t> grid_front = feasible_pareto_set(grid);
  ASSERT_EQ(grid_front.size(), static_cast<std::size_t>(n));  // the row y = 0
  // Between the grid's points on the front: within one grid step.
  std::vector<double> between;
  for (int i = 0; i < n - 1; ++i) between.push_back((i + 0.5) / (n - 1));
  std::vector<std::vector<double>> unit;
  const auto on_front = analytic_study(between, 0.0, unit);
  DesignComparison c = compare_with_grid(on_front, unit, feasible_pareto_set(on_front), grid, grid_front, n);
  EXPECT_NEAR(c.median_resolution, 0.1, 1e-12);  // f1 moves 0.1 of its range per step, f2 0.05
  EXPECT_NEAR(c.epsilon_study_over_grid, 0.05, 1e-12);  // half a step in f1
  EXPECT_NEAR(c.epsilon_grid_over_study, 0.025, 1e-12);  // half a step in f2
  EXPECT_EQ(c.grid_points_beyond, 0u);
  EXPECT_EQ(c.study_points_beyond, 0u);
  EXPECT_TRUE(c.agree);
  // Most of the front missed (x <= 0.35): the grid's end x = 1 is covered only by shifting the
  // study's x = 0.35 by (1 - 0.35) / 2 in the normalised f2 (its range is 2).
  const auto part = analytic_study({0.05, 0.15, 0.25, 0.35}, 0.0, unit);
  c = compare_with_grid(part, unit, feasible_pareto_set(part), grid, grid_front, n);
  EXPECT_NEAR(c.epsilon_study_over_grid, 0.325, 1e-12);
  EXPECT_EQ(c.grid_points_beyond, 5u);  // x = 0.6 ... 1: shifts of (x - 0.35) / 2 = 0.125 ... 0.325 against 0.1
  EXPECT_EQ(c.study_points_beyond, 0u);
  EXPECT_FALSE(c.agree);
  // A front 0.3 behind in f2 (0.15 of its normalised range): at the grid's end x = 1 the nearest
  // study point (x = 0.95) is 0.05 better in f1 and (0.3 + 0.05) / 2 = 0.175 worse in f2.
  const auto behind = analytic_study(between, 0.3, unit);
  c = compare_with_grid(behind, unit, feasible_pareto_set(behind), grid, grid_front, n);
  EXPECT_NEAR(c.epsilon_study_over_grid, 0.175, 1e-12);
  EXPECT_EQ(c.epsilon_grid_over_study, 0);  // the grid's front dominates the study's (ties in the constant objectives)
  EXPECT_FALSE(c.agree);
}

namespace {

// A small study of TF19's gait with the study's settings cut down to seconds: 8 designs a
// generation, one generation after the initial population, short walks, k and c within 20 % of
// TF19's (where every design has its gait, so that none needs the fallback's long walk-in).
DesignStudyOptions small_study(const std::string& out, unsigned threads) {
  static const gait_test::TempDir settings("design_settings");
  static const bool copied = [] {
    gait_test::copy_params(default_params_dir(), settings,
                           {{"design_study.yaml",
                             {{"population", "8"}, {"walk_strides", "4"}, {"settle_iterates", "1"}, {"walk_in_iterates", "4"}}}});
    return true;
  }();
  static_cast<void>(copied);
  DesignStudyOptions o = named_gait_study("amputee_tf19", "", "");
  o.settings_file = settings.file("design_study.yaml");
  o.ranges = {{"k", {70, 95}}, {"c", {5.5, 8.2}}};
  o.designs = 16;
  o.seed = 3;
  o.threads = threads;
  o.out = out;
  return o;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(DesignStudy, ASmallStudyResumesFromItsJournalToTheSameDesignsOnAnotherThreadCount) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  gait_test::TempDir dir("design_study");
  const std::string out = dir.path().string();
  const DesignStudyResult a = run_design_study(small_study(out, 2));
  ASSERT_EQ(a.designs.size(), 17u);
  EXPECT_EQ(a.generations, 1);
  EXPECT_EQ(a.evaluated, 17);
  EXPECT_EQ(a.designs[0].path, DesignPath::gait);
  EXPECT_TRUE(a.designs[0].feasible()) << a.designs[0].outcome;  // the committed gait at its own setting
  // The second generation's designs start from earlier designs' fixed points, not all from design 0.
  bool continued = false;
  for (std::size_t i = 9; i < a.designs.size(); ++i) continued = continued || a.designs[i].start_design > 0;
  EXPECT_TRUE(continued);
  const std::string csv_a = designs_csv(a, a.designs, a.pareto, a.recommended);

  // The journal without its last five designs; the rerun on one thread evaluates only those, to
  // the same table as the two-thread run's.
  const std::string journal = out + "/design_journal.csv";
  std::stringstream kept;
  std::istringstream lines(text_of(journal));
  std::string line;
  while (std::getline(lines, line)) {
    const bool row = !line.empty() && std::isdigit(static_cast<unsigned char>(line[0]));
    if (!row || std::stol(line.substr(0, line.find(','))) < 12) kept << line << "\n";
  }
  std::ofstream(journal) << kept.str();
  const DesignStudyResult b = run_design_study(small_study(out, 1));
  EXPECT_EQ(b.evaluated, 5);
  EXPECT_EQ(b.replayed, 12);
  EXPECT_EQ(designs_csv(b, b.designs, b.pareto, b.recommended), csv_a);
}
