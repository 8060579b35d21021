// Regression guards on the results the README states, recomputed from the bundled data and the
// project's parameter files. Each names the command that produces the committed result and the
// tolerance it is held to; a change of the physics that moves a headline figure fails here,
// and the README, docs/results and this file then change together.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/sanitizer_build.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/prosthesis/knee_fit.hpp"
#include "runtime/prosthesis/period_sweep.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"

using namespace gait;

// README "The prosthesis driven by measured hip motion": `prosthesis_sim --k 20400 --c 1020
// --cycles 10` differs from the measured knee by 13.7 deg RMS over the last cycle.
TEST(Headline, KneeRmsAtThePapersStiffnessAndDamping) {
  const ProsthesisExperiment experiment{ProsthesisExperimentOptions{}};
  const ProsthesisRun run = experiment.simulate(20400, 1020, 10, 100);
  ASSERT_TRUE(run.ok()) << run.sim.message;
  EXPECT_NEAR(run.rms_deg, 13.7, 0.05);
}

// README "Fitting k and c": `fit_knee --k-start 10200 --c-start 510` on the bundled record gives
// k = 10760 +- 290 N/m with the 95 % profile interval 10390-10900 N/m, c not identified (at the low
// end of its range), RMS 8.66 deg. The fit sits at a cliff of the knee response (the interval's
// upper end is a jump to another branch), so round-off moves k by about a standard error: k is
// held to the stated 95 % interval, not to its digits; the RMS moves in the third digit.
TEST(Headline, KneeFitOnTheBundledRecord) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  const ProsthesisExperiment experiment{ProsthesisExperimentOptions{}};
  KneeFitOptions options;  // the app's defaults: start 10200, 510, 5 x 5 grid
  options.run.progress = false;
  const KneeFitResult fit = fit_knee(experiment, options);
  ASSERT_TRUE(fit.converged) << fit.report;
  EXPECT_NEAR(fit.rms_deg, 8.66, 0.02);
  EXPECT_GE(fit.k, 10390);
  EXPECT_LE(fit.k, 10900);
  EXPECT_LT(fit.c, 100);
  // README: k is identified (its 95 % profile interval holds it), c is not: its profile stays
  // within the threshold down to the bound of its range.
  const FittedParameter &k = fit.parameters.at(0), &c = fit.parameters.at(1);
  EXPECT_TRUE(k.identified) << k.verdict;
  EXPECT_LT(k.interval_lower, k.value);
  EXPECT_GT(k.interval_upper, k.value);
  EXPECT_FALSE(c.identified) << c.verdict;
  EXPECT_FALSE(std::isfinite(c.interval_lower));
  EXPECT_NE(c.verdict.find("not identified"), std::string::npos) << c.verdict;
}

// README "Fitting k and c": with the cylinder's lower mount free as well (`fit_knee --free
// k,c,cylinder_lower_offset`) the fit moves the mount 17 mm down the pylon and the RMS falls from
// 8.6 to 1.4 deg, with every parameter identified; the held-out cycle 1 is within 1.9 deg.
TEST(Headline, KneeFitWithTheLowerMountOnTheBundledRecord) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  ProsthesisExperimentOptions fitted, held_out;
  held_out.cycle = 1;
  const ProsthesisExperiment experiment{fitted}, validation{held_out};
  KneeFitOptions options;
  options.free = {"k", "c", "cylinder_lower_offset"};
  options.profiles = false;  // the standard errors suffice here; the intervals are tested on synthetic data
  options.run.progress = false;
  const KneeFitResult fit = fit_knee({&experiment}, options, {}, &validation);
  ASSERT_TRUE(fit.converged) << fit.report;
  EXPECT_NEAR(fit.rms_deg, 1.39, 0.05);
  EXPECT_NEAR(fit.parameters.at(2).value, 0.0171, 0.0005);  // m
  EXPECT_NEAR(fit.k, 15500, 300);
  EXPECT_NEAR(fit.c, 1377, 100);
  EXPECT_NEAR(fit.validation_rms_deg, 1.89, 0.05);
  for (const FittedParameter& p : fit.parameters) EXPECT_TRUE(p.identified) << p.name << ": " << p.verdict;
}

namespace {
SweepPoint driven_prosthesis_point(double k, double hip_y_offset) {
  PeriodSweepSettings s;  // the README's sweep: 60 cycles, 30 transient, c = 0.05 k, scales 1 deg, 10 deg/s, 1 deg
  s.axis = {SweepParameter::hip_y_offset, hip_y_offset, hip_y_offset, 1};
  s.k = k;
  const PeriodSweep sweep(ProsthesisExperimentOptions{}, s);
  return sweep.evaluate(0);
}
}  // namespace

// Period detection on the real driven prosthesis (docs/results/period_doubling, section 1:
// `period_sweep --param hip_y_offset --from 0.040 --to 0.085 --points 10 --k 14000`). With the
// project's foot, k = 14000 N/m at a 70 mm hip offset is period 1; at 85 mm it is period 2, with
// two section states far apart (spread 17.9 at n = 1, 0.0016 at n = 2, in units of 1 deg,
// 10 deg/s, 1 deg). (The paper's free foot at k = 20400 has no period in this model, and its
// periodic windows are single grid points that round-off can move; the project's foot is the
// robust case.)
TEST(Headline, DrivenProsthesisPeriodOneAndPeriodTwo) {
  const SweepPoint one = driven_prosthesis_point(14000, 0.070);
  EXPECT_EQ(one.outcome, Outcome::completed) << one.message;
  EXPECT_EQ(one.period, 1);
  EXPECT_LT(one.spreads[0], 0.02);
  const SweepPoint two = driven_prosthesis_point(14000, 0.085);
  EXPECT_EQ(two.outcome, Outcome::completed) << two.message;
  EXPECT_EQ(two.period, 2);
  ASSERT_GE(two.spreads.size(), 2u);
  EXPECT_GT(two.spreads[0], 10) << "the two states of the period-2 orbit";
  EXPECT_LT(two.spreads[1], 0.02);
}

// README "Periodic gait": `find_gait --start params/human_gait_start.json --out
// docs/results/gait_search` refines a fixed point of the full-state stride map (scaled residual
// 2.7e-9) whose largest Floquet multiplier has modulus 0.251. The committed fixed point must still
// be one (to the refinement's 1e-8 goal, with margin for round-off) and keep that multiplier.
TEST(Headline, HumanLikeGaitIsAStableFixedPointOfTheStrideMap) {
  GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY();
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  PoincareOptions map_options;  // find_gait's defaults
  map_options.model.walk_settings =
      std::make_shared<const WalkSettings>(CoupledGaitModel(map_options.model).walk_settings());
  const StrideStateMap F(fixed_point_map_options(map_options));
  const Eigen::VectorXd s = F.coordinates(read_state_file(state_file, F.model()));
  const StateMapResult next = F(s);
  ASSERT_TRUE(next.ok()) << next.message;
  EXPECT_LT((next.s_next - s).cwiseProduct(F.scales()).norm(), 1e-7);
  EXPECT_NEAR(next.stride_time, 1.1955, 5e-4);
  EXPECT_NEAR(next.hip_advance, 1.145, 5e-4);
  GaitStabilityOptions o;
  o.run.progress = false;
  o.refine_iterations = 0;  // judge the committed point itself
  o.monodromy = false;      // the difference route, whose steps are checked below (the monodromy: Monodromy.*)
  const GaitStability g = refine_and_judge(F, s, o);
  ASSERT_TRUE(g.jacobian.ok) << g.jacobian.message;
  EXPECT_NEAR(g.eigen.largest_modulus, 0.251, 0.005);
  EXPECT_TRUE(g.eigen.stable);
  // The Jacobian's forward differences of Eq. (20) are in their plateau: halving or doubling every
  // perturbation moves the largest multiplier by less than the 1e-3 it is stated to.
  for (double factor : {0.5, 2.0}) {
    SectionMap scaled = section_map(F);
    scaled.perturbations *= factor;
    const GaitStability h = refine_and_judge(scaled, s, o);
    ASSERT_TRUE(h.jacobian.ok) << h.jacobian.message;
    EXPECT_LT(std::abs(h.eigen.largest_modulus - g.eigen.largest_modulus), 1e-3)
        << "perturbations x " << factor << ": " << h.eigen.largest_modulus << " against " << g.eigen.largest_modulus;
  }
}

// An independent route to the leading multiplier, without the stability Jacobian: the stride map
// iterated from the committed fixed point plus a perturbation. Once the faster modes (moduli 0.14
// and below) have died out, the scaled deviations d_n = S (s_n - s*) follow the leading complex
// pair r e^{+-i w} alone, d_{n+2} = a d_{n+1} + b d_n with a = 2 r cos w and b = -r^2 exactly; a
// least-squares fit of (a, b) over strides 3-8 gives r. It must match the committed |lambda_1|
// (docs/results/gait_search/report.json) to 0.03.
TEST(Headline, APerturbationOfTheHumanLikeGaitDecaysAtItsLargestMultiplier) {
  const std::string folder = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/";
  PoincareOptions map_options;
  map_options.model.walk_settings =
      std::make_shared<const WalkSettings>(CoupledGaitModel(map_options.model).walk_settings());
  const StrideStateMap F(fixed_point_map_options(map_options));
  const Eigen::VectorXd fixed = F.coordinates(read_state_file(folder + "fixed_point_state.json", F.model()));
  const double committed = nlohmann::json::parse(std::ifstream(folder + "report.json"))["stability"]["largest_modulus"].get<double>();
  const Eigen::VectorXd S = F.scales();
  // 1e-3 in the scaled norm per coordinate, signs alternating: every mode is excited, and eight
  // strides later (0.25^8 ~ 2e-5) the deviation is still far above the point's 3e-9 residual.
  Eigen::VectorXd s = fixed;
  for (int i = 0; i < s.size(); ++i) s[i] += (i % 2 ? -1e-3 : 1e-3) / S[i];
  std::vector<Eigen::VectorXd> d;
  for (int n = 0; n <= 8; ++n) {
    d.push_back((s - fixed).cwiseProduct(S));
    if (n == 8) break;
    const StateMapResult next = F(s);
    ASSERT_TRUE(next.ok()) << "stride " << n + 1 << ": " << next.message;
    s = next.s_next;
  }
  const int m = static_cast<int>(fixed.size());
  Eigen::MatrixXd A(m * 4, 2);
  Eigen::VectorXd rhs(m * 4);
  for (int k = 0; k < 4; ++k) {  // d_{n+2} from d_{n+1}, d_n for n = 3..6
    A.block(k * m, 0, m, 1) = d[k + 4], A.block(k * m, 1, m, 1) = d[k + 3];
    rhs.segment(k * m, m) = d[k + 5];
  }
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(rhs);
  ASSERT_LT(ab[1], 0) << "the leading pair is complex: b = -r^2 < 0";
  const double r = std::sqrt(-ab[1]);
  const double per_stride = std::pow(d[8].norm() / d[1].norm(), 1.0 / 7);
  EXPECT_NEAR(r, committed, 0.03) << "recurrence fit over strides 3-8: r = " << r << ", committed |lambda_1| = "
                                  << committed << " (mean decay of |d| per stride over strides 1-8: " << per_stride << ")";
}
