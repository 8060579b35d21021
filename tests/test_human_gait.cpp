// The committed default gait (params/human_gait_state.json with params/cpg_human.yaml, found by
// apps/search_gait and refined by apps/find_gait; docs/results/human_gait): it is a fixed point of
// the full-state stride map, and it walks with the quality its committed report states. A change
// of the model, the solver or the parameter files that moves the gait fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/walker/gait_stability.hpp"

using namespace gait;

namespace {
const std::string kState = default_params_dir() + "/human_gait_state.json";
const std::string kReport = std::string(GAIT_SOURCE_DIR) + "/docs/results/gait_search/gait_quality.json";
}  // namespace

TEST(HumanGait, CommittedStateIsAFixedPointOfTheStrideMap) {
  // At the fixed-point tolerances (rtol 1e-10), as find_gait refined it to |S (F(s) - s)| < 1e-8.
  const StrideStateMap F(fixed_point_map_options({}));
  const Eigen::VectorXd s = F.coordinates(read_state_file(kState, CoupledGaitModel{}));
  const StateMapResult r = F(s);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_LT((r.s_next - s).cwiseProduct(F.scales()).norm(), 1e-7);
  EXPECT_NEAR(r.stride_time, 1.1955, 0.005);  // entrained to the CPG's period
}

TEST(HumanGait, WalksWithItsCommittedQuality) {
  const CoupledGaitModel model;
  const WalkResult w = simulate_walk(model, read_state_file(kState, model), 8, model.walk_settings());
  ASSERT_EQ(w.outcome, Outcome::completed) << w.message;
  GaitQualitySettings settings = GaitQualitySettings::from(load_params(model.params_dir(), "gait_quality.yaml"));
  settings.body_weight = model.total_mass() * model.gravity();
  const GaitQuality q = assess_gait(w.run.trajectory, w.gait, load_measured_gait(), settings);
  ASSERT_TRUE(q.ok) << q.message;
  // The committed report (the 200-stride run's last cycle) states the same gait: a periodic orbit
  // has the same cycle after 8 strides, to the integration tolerance.
  const nlohmann::json committed = read_json_file(kReport, "gait quality report");
  const nlohmann::json& angles = committed["angles_deg"];
  EXPECT_NEAR(q.thigh_rms, angles["thigh_rms"].get<double>(), 0.05);
  EXPECT_NEAR(q.knee_rms, angles["knee_rms"].get<double>(), 0.05);
  EXPECT_NEAR(q.ankle_rms, angles["ankle_rms"].get<double>(), 0.05);
  EXPECT_NEAR(q.healthy_knee_min, angles["healthy_knee_min"].get<double>(), 0.05);
  EXPECT_NEAR(q.prosthetic_knee_peak, angles["prosthetic_knee_swing_peak"].get<double>(), 0.05);
  const nlohmann::json& force = committed["vertical_force_bw"];
  EXPECT_NEAR(q.force_peak_healthy, force["peak_healthy"].get<double>(), 0.01);
  EXPECT_NEAR(q.force_peak_prosthetic, force["peak_prosthetic"].get<double>(), 0.01);
  EXPECT_NEAR(q.force_rms, force["rms_healthy_vs_plate"].get<double>(), 0.005);
  EXPECT_NEAR(q.speed, committed["speed_m_s"].get<double>(), 1e-3);
  // Every target the committed gait meets stays met (params/gait_quality.yaml).
  const nlohmann::json now = q.targets();
  for (const auto& [name, target] : committed["targets"].items())
    if (target["met"].get<bool>()) {
      EXPECT_TRUE(now[name]["met"].get<bool>()) << name << ": " << now[name].dump();
    }
  // And these hold for the default gait whatever the search finds next: the MODEL.md essentials.
  EXPECT_EQ(q.contact_phases_healthy, 1);
  EXPECT_EQ(q.contact_phases_prosthetic, 1);
  EXPECT_GE(q.healthy_knee_min, settings.healthy_knee_min);
  EXPECT_LE(q.force_peak_healthy, settings.grf_peak_max);
  EXPECT_LE(q.force_peak_prosthetic, settings.grf_peak_max);
  EXPECT_GE(q.speed, settings.speed_min);
  EXPECT_LE(q.speed, settings.speed_max);
}
