// The human-like gait search's cost (runtime/walker/gait_search.hpp) against an amputee's record
// pair: the prosthetic thigh and knee RMS and the prosthetic knee's stance maximum enter with the
// weights of params/gait_search_amputee.yaml and the bounds of params/gait_quality_amputee.yaml,
// the speed about the record's belt speed; against the able-bodied record they do not.
#include <gtest/gtest.h>

#include "runtime/walker/gait_search.hpp"

using namespace gait;

namespace {

GaitSearchProblem problem(bool pair) {
  GaitSearchSettings settings = GaitSearchSettings::from_files(default_params_dir());
  MeasuredGait m;
  m.amputee_pair = pair;
  m.belt_speed = 0.8;
  m.stance_share = std::numeric_limits<double>::quiet_NaN();
  return GaitSearchProblem(settings, m);
}

// An assessed walk that meets every bound: the cost is its tracking terms alone.
GaitQuality good_gait(double speed) {
  GaitQuality q;
  q.ok = true;
  q.thigh_rms = 2, q.knee_rms = 4, q.ankle_rms = 3;
  q.force_rms = std::numeric_limits<double>::quiet_NaN();
  q.force_peak_healthy = q.force_peak_prosthetic = 1.2;
  q.contact_phases_healthy = q.contact_phases_prosthetic = 1;
  q.healthy_knee_min = 3, q.prosthetic_knee_peak = 55;
  q.speed = speed;
  q.stance_share_measured = std::numeric_limits<double>::quiet_NaN();
  q.amputee.prosthetic_thigh_rms = 3, q.prosthetic_knee_rms = 3, q.amputee.knee_stance_max_model = 2;
  return q;
}

}  // namespace

TEST(GaitSearchCost, APairTracksBothLegsAndAStraightStanceKnee) {
  const GaitSearchProblem p = problem(true);
  WalkResult walk;
  walk.outcome = Outcome::completed;
  GaitQuality q = good_gait(0.8);
  // Sound 2/5 + 4/8 + 3/6, prosthetic thigh 3/6 and knee 3/6 (weights 1), the speed at the belt's.
  const double base = p.cost(q, walk, 0.0);
  EXPECT_NEAR(base, 2.0 / 5 + 4.0 / 8 + 3.0 / 6 + 3.0 / 6 + 3.0 / 6, 1e-12);
  GaitQuality thigh = q;
  thigh.amputee.prosthetic_thigh_rms += 6;  // one target_prosthetic_thigh_rms more
  EXPECT_NEAR(p.cost(thigh, walk, 0.0) - base, 1.0, 1e-12);
  GaitQuality knee = q;
  knee.prosthetic_knee_rms += 3;
  EXPECT_NEAR(p.cost(knee, walk, 0.0) - base, 0.5, 1e-12);
  GaitQuality flexed = q;
  flexed.amputee.knee_stance_max_model = 8;  // 3 deg above the 5 deg bound
  EXPECT_NEAR(p.cost(flexed, walk, 0.0) - base, 3.0, 1e-12);
  GaitQuality fast = q;
  fast.speed = 0.85;  // one tolerance (0.05 m/s) off the belt speed
  EXPECT_NEAR(p.cost(fast, walk, 0.0) - base, 1.0, 1e-12);
}

TEST(GaitSearchCost, TheAbleBodiedCostHasNoProstheticSideTerms) {
  const GaitSearchProblem p = problem(false);
  WalkResult walk;
  walk.outcome = Outcome::completed;
  GaitQuality q = good_gait(0.97);  // the centre of the able-bodied speed band
  const double base = p.cost(q, walk, 0.0);
  EXPECT_NEAR(base, 2.0 / 5 + 4.0 / 8 + 3.0 / 6, 1e-12);
  q.amputee.prosthetic_thigh_rms += 6;
  q.amputee.knee_stance_max_model = 20;
  EXPECT_NEAR(p.cost(q, walk, 0.0), base, 1e-12);
}
