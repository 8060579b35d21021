// The committed amputee-like gait (walk --gait amputee_tf19: TF19's body and record pair, the
// single-axis knee at TF19's fitted constants with its weight-activated stance control; found by
// search_gait, refined by find_gait; docs/amputees.md section 3): it is a fixed point of the
// full-state stride map, and it walks with the quality its committed report states. A change of
// the model, the solver or the parameter files that moves the gait fails here.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/subject_body.hpp"
#include "runtime/walker/gait_quality.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/walker/named_gait.hpp"

using namespace gait;

namespace {

const std::string kReport = std::string(GAIT_SOURCE_DIR) + "/docs/results/amputee_tf19/walk/gait_quality.json";

CoupledGaitOptions gait_model_options(const NamedGait& g) {
  CoupledGaitOptions o;
  o.params_dir = g.params_dir;
  o.prosthesis_model = g.model;
  o.cpg_file = g.cpg_file;
  o.body = subject_body_option(g.reference + ".subject.yaml", g.model, g.params_dir);
  return o;
}

}  // namespace

TEST(AmputeeGait, CommittedStateIsAStableFixedPointOfTheStrideMap) {
  const NamedGait g = load_named_gait("amputee_tf19");
  PoincareOptions map;
  map.model = gait_model_options(g);
  const StrideStateMap F(fixed_point_map_options(map));
  const Eigen::VectorXd s = F.coordinates(read_state_file(g.state_file, CoupledGaitModel(map.model)));
  const StateMapResult r = F(s);
  ASSERT_TRUE(r.ok()) << r.message;
  // find_gait refined it to |S (F(s) - s)| < 1e-8 at the fixed-point tolerances.
  EXPECT_LT((r.s_next - s).cwiseProduct(F.scales()).norm(), 1e-7);
}

TEST(AmputeeGait, WalksWithItsCommittedQualityAgainstTF19) {
  const NamedGait g = load_named_gait("amputee_tf19");
  const CoupledGaitModel model(gait_model_options(g));
  const WalkResult w = simulate_walk(model, read_state_file(g.state_file, model), 6, model.walk_settings());
  ASSERT_EQ(w.outcome, Outcome::completed) << w.message;
  MeasuredGaitSources sources;
  sources.pair = g.reference;
  const MeasuredGait measured = load_measured_gait(sources);
  GaitQualitySettings settings = gait_quality_settings(g.params_dir, true);
  settings.body_weight = model.total_mass() * model.gravity();
  const GaitQuality q = assess_gait(w.run.trajectory, w.gait, measured, settings);
  ASSERT_TRUE(q.ok) << q.message;
  const nlohmann::json committed = read_json_file(kReport, "gait quality report");
  const nlohmann::json& a = committed["amputee"];
  EXPECT_NEAR(q.thigh_rms, a["sound_rms_deg"]["thigh"].get<double>(), 0.05);  // the healthy leg vs the sound side
  EXPECT_NEAR(q.knee_rms, a["sound_rms_deg"]["knee"].get<double>(), 0.05);
  EXPECT_NEAR(q.ankle_rms, a["sound_rms_deg"]["ankle"].get<double>(), 0.05);
  EXPECT_NEAR(q.amputee.prosthetic_thigh_rms, a["prosthetic_rms_deg"]["thigh"].get<double>(), 0.05);
  EXPECT_NEAR(q.prosthetic_knee_rms, a["prosthetic_rms_deg"]["knee"].get<double>(), 0.05);
  EXPECT_NEAR(q.speed, committed["speed_m_s"].get<double>(), 1e-3);
  // Every target the committed gait meets stays met (params/gait_quality_amputee.yaml).
  const nlohmann::json now = q.targets();
  for (const auto& [name, target] : committed["targets"].items())
    if (target["met"].get<bool>()) {
      EXPECT_TRUE(now[name]["met"].get<bool>()) << name << ": " << now[name].dump();
    }
  // What a passive knee aligned and locked for stance must do, whatever the search finds next.
  EXPECT_LE(q.amputee.knee_stance_max_model, settings.amputee.prosthetic_knee_stance_max);
  EXPECT_EQ(q.contact_phases_prosthetic, 1);
}
