// Are the production tolerances (params/solver.yaml: relative 1e-7, absolute 1e-9) tight enough
// for what the results report? Each case is run again with both tolerances 1000x tighter, and the
// difference is held below a bound far under the resolution of the reported figures:
// - the driven prosthesis (prosthesis_sim's run at the paper's k, c, 10 cycles): the knee angle
//   over the last cycle, and the RMS against the measured knee (reported to 0.01 deg);
// - one stride of the walker from the committed human-like gait (find_gait's fixed point): the
//   state at the next prosthetic heel strike, the stride time and length.
// Measured differences (this test prints them): see the bounds' comments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "apps/eta_file.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "tests/params_copy.hpp"

using namespace gait;

namespace {
// The project's parameter folder with the production tolerances divided by 1000.
struct TightParams : gait_test::TempDir {
  TightParams() : gait_test::TempDir("tight_tolerances") {
    const SolverOptions production = SolverOptions::from(load_params(default_params_dir(), "solver.yaml"));
    char rel[32], abs[32];
    std::snprintf(rel, sizeof rel, "%.3g", production.relative_tolerance / 1000);
    std::snprintf(abs, sizeof abs, "%.3g", production.absolute_tolerance / 1000);
    gait_test::copy_params(default_params_dir(), *this,
                           {{"solver.yaml", {{"relative_tolerance", rel}, {"absolute_tolerance", abs}}}});
  }
};
}  // namespace

TEST(ToleranceRefinement, DrivenProsthesisKneeAngleAt1000xTighterTolerances) {
  const TightParams tight;
  ProsthesisExperimentOptions o;
  o.params_dir = tight.str();
  const ProsthesisRun production = ProsthesisExperiment(ProsthesisExperimentOptions{}).simulate(20400, 1020, 10, 100);
  const ProsthesisRun reference = ProsthesisExperiment(o).simulate(20400, 1020, 10, 100);
  ASSERT_TRUE(production.ok()) << production.sim.message;
  ASSERT_TRUE(reference.ok()) << reference.sim.message;
  EXPECT_GT(reference.sim.stats.steps, 2 * production.sim.stats.steps) << "the tighter run did not use its tolerances";
  ASSERT_EQ(production.knee_model.size(), reference.knee_model.size());
  double worst = 0;
  for (std::size_t i = 0; i < production.knee_model.size(); ++i)
    worst = std::max(worst, std::abs(production.knee_model[i] - reference.knee_model[i]));
  const double worst_deg = worst * 180 / M_PI, rms_change = std::abs(production.rms_deg - reference.rms_deg);
  std::printf("driven prosthesis, 10 cycles: largest knee-angle difference %.3g deg, RMS %.6f vs %.6f deg, steps %ld vs %ld\n",
              worst_deg, production.rms_deg, reference.rms_deg, production.sim.stats.steps, reference.sim.stats.steps);
  EXPECT_LT(worst_deg, 0.01);
  EXPECT_LT(rms_change, 0.001);
}

TEST(ToleranceRefinement, OneWalkerStrideAt1000xTighterTolerances) {
  const TightParams tight;
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  auto stride = [&](const std::string& params_dir) {
    PoincareOptions options;
    options.model.params_dir = params_dir;
    const StrideStateMap F(options);
    const Eigen::VectorXd s = F.coordinates(read_state_file(state_file, CoupledGaitModel(options.model)));
    return std::make_pair(F(s), F.scales());
  };
  const auto [production, scales] = stride("");
  const auto reference = stride(tight.str()).first;
  ASSERT_TRUE(production.ok()) << production.message;
  ASSERT_TRUE(reference.ok()) << reference.message;
  const double state = (production.s_next - reference.s_next).cwiseProduct(scales).norm();
  const double time = std::abs(production.stride_time - reference.stride_time);
  const double length = std::abs(production.hip_advance - reference.hip_advance);
  std::printf("one stride: |S (s_production - s_tight)| %.3g (46 section coordinates), stride time %.3g s, length %.3g m\n",
              state, time, length);
  // The stride's state to 1e-4 in the map's cost norm (the swarm's costs are ~0.7, a settled
  // gait's 1e-6: find_gait's refinement runs at its own tighter tolerances for that reason).
  EXPECT_LT(state, 1e-4);
  EXPECT_LT(time, 1e-5);
  EXPECT_LT(length, 1e-5);
}
