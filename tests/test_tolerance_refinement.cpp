// Are the production tolerances (params/solver.yaml: relative 1e-7, absolute 1e-9; the walker's
// absolute 1e-8 on positions, 3e-6 on rates, 1e-7 on internal states) tight enough for what the
// results report? Each case is run again with every tolerance 1000x tighter, and the
// difference is held below a bound far under the resolution of the reported figures:
// - the driven prosthesis (prosthesis_sim's run at the paper's k, c, 10 cycles): the knee angle
//   over the last cycle, and the RMS against the measured knee (reported to 0.01 deg);
// - one stride of the walker from the committed human-like gait (find_gait's fixed point): the
//   state at the next prosthetic heel strike, the stride time and length.
// Measured differences (this test prints them): see the bounds' comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/walker/poincare_map.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "tests/params_copy.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {
// The project's parameter folder with the production tolerances divided by 1000: the general
// ones (the prosthesis) and the walker's own set.
struct TightParams : gait_test::TempDir {
  explicit TightParams(const std::string& from = default_params_dir()) : gait_test::TempDir("tight_tolerances") {
    const ParameterSet solver = load_params(from, "solver.yaml");
    std::map<std::string, std::string> thousandths;
    for (const char* key : {"relative_tolerance", "absolute_tolerance", "walker_absolute_tolerance",
                            "walker_rate_absolute_tolerance", "walker_internal_absolute_tolerance"}) {
      char text[32];
      std::snprintf(text, sizeof text, "%.3g", solver.get(key, "1") / 1000);
      thousandths[key] = text;
    }
    gait_test::copy_params(from, *this, {{"solver.yaml", thousandths}});
  }
};

// One stride map from the committed human-like gait's fixed point with `options`, and S.
std::pair<StateMapResult, Eigen::VectorXd> committed_stride(const PoincareOptions& options) {
  const StrideStateMap F(options);
  const std::string state_file = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/fixed_point_state.json";
  return {F(F.coordinates(read_state_file(state_file, F.model()))), F.scales()};
}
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
  auto stride = [&](const std::string& params_dir) {
    PoincareOptions options;
    options.model.params_dir = params_dir;
    return committed_stride(options);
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
  // The stride's state to 1e-5 in the map's cost norm (the swarm's costs are ~0.7, a settled
  // gait's 1e-6: find_gait's refinement runs at its own tighter tolerances for that reason).
  EXPECT_LT(state, 1e-5);
  EXPECT_LT(time, 1e-5);
  EXPECT_LT(length, 1e-5);
}

// The CPG's states off the Newton matrix (params/solver.yaml internal_states_in_newton_matrix = 0)
// is a modified Newton iteration: it converges to the same BDF steps, so a stride with it ends
// where a stride with the full Newton matrix ends, to the integration's own accuracy (the bound
// of the test above), at the production tolerances and at the fixed-point ones alike.
TEST(ToleranceRefinement, TheCpgOffTheNewtonMatrixEndsTheStrideWhereTheFullMatrixDoes) {
  for (const bool fixed_point_tolerances : {false, true}) {
    auto stride = [&](bool internal_rows) {
      PoincareOptions options = fixed_point_tolerances ? fixed_point_map_options(PoincareOptions{}) : PoincareOptions{};
      SolverOptions solver = options.model.solver_options ? *options.model.solver_options
                                                          : CoupledGaitModel::walking_solver_options(default_params_dir());
      solver.internal_states_in_newton_matrix = internal_rows;
      options.model.solver_options = std::make_shared<const SolverOptions>(solver);
      return committed_stride(options);
    };
    const auto [modified, scales] = stride(false);
    const StateMapResult full = stride(true).first;
    ASSERT_TRUE(modified.ok()) << modified.message;
    ASSERT_TRUE(full.ok()) << full.message;
    const double difference = (modified.s_next - full.s_next).cwiseProduct(scales).norm();
    std::printf("%s tolerances: |S (s_modified - s_full)| %.3g\n", fixed_point_tolerances ? "fixed-point" : "production",
                difference);
    EXPECT_LT(difference, fixed_point_tolerances ? 1e-8 : 1e-5);
  }
}

// The walker's tolerances are chosen by component (params/solver.yaml walker_*): what a user reads
// off a walk must hold at the stated resolution. TF19's committed gait (its healthy foot touches
// down twice a stride, the most tolerance-sensitive of the committed gaits) walked by the walk app
// with its own parameter folder and with every tolerance 1000x tighter: each gait-quality curve
// (joint angles in deg, vertical forces in body weights, per cent of the cycle) agrees.
TEST(ToleranceRefinement, TheAmputeeGaitsQualityCurvesAt1000xTighterTolerances) {
  const std::string tf19 = std::string(GAIT_SOURCE_DIR) + "/docs/results/amputee_tf19";
  const TightParams tight(tf19 + "/params");
  const gait_test::TempDir out("tf19_walks");
  auto walk = [&](const std::string& params, const std::string& name) {
    const std::string cmd = std::string(GAIT_BINARY_DIR) + "/apps/walk --params " + params +
                            " --cpg cpg_tf19.yaml --model prosthesis_single_axis --state-file " + tf19 +
                            "/gait/fixed_point_state.json --reference " + tf19 + "/records/TF19 --strides 20 --out " +
                            out.str() + "/" + name + " > " + out.str() + "/" + name + ".log 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    std::ifstream in(out.str() + "/" + name + "/gait_quality.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json production = walk(tf19 + "/params", "production"), reference = walk(tight.str(), "tight");
  double worst_angle = 0, worst_force = 0;
  int curves = 0;
  for (const auto& [name, values] : production["curves"].items()) {
    if (!values.is_array() || name.rfind("model_", 0) != 0) continue;
    const nlohmann::json& other = reference["curves"][name];
    ASSERT_EQ(values.size(), other.size()) << name;
    double& worst = name.find("_deg") != std::string::npos ? worst_angle : worst_force;
    for (std::size_t i = 0; i < values.size(); ++i)
      worst = std::max(worst, std::abs(values[i].get<double>() - other[i].get<double>()));
    ++curves;
  }
  std::printf("TF19, 20 strides, %d curves: largest difference %.3g deg (angles), %.3g body weights (forces)\n", curves,
              worst_angle, worst_force);
  EXPECT_GE(curves, 6) << "the report's model curves were found";
  EXPECT_LT(worst_angle, 0.01);   // the angles' stated resolution
  EXPECT_LT(worst_force, 1e-3);   // a thousandth of body weight
}
