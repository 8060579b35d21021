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

// Every term of the able-bodied cost at once, each computed by hand from the weights and the
// bounds the files state (params/gait_search.yaml, params/gait_quality.yaml).
TEST(GaitSearchCost, EveryAbleBodiedTermOnAHandBuiltQualityGivesTheHandComputedCost) {
  GaitSearchSettings settings = GaitSearchSettings::from_files(default_params_dir());
  MeasuredGait m;
  m.stance_share = 65;
  const GaitSearchProblem p(settings, m);
  WalkResult walk;
  walk.outcome = Outcome::completed;
  GaitQuality q = good_gait(1.07);  // the speed band's upper end: one half-width off its centre
  q.force_rms = 0.3;                                                // weight_force 0.5, per 0.2 BW
  q.force_peak_healthy = 1.7, q.force_peak_prosthetic = 1.55;      // per 0.1 BW above 1.5
  q.contact_phases_healthy = 3, q.contact_phases_prosthetic = 2;   // per phase beyond 1
  q.healthy_knee_min = -5;                                         // per deg below -2
  q.prosthetic_knee_peak = 35;                                     // per 5 deg below 45
  q.stance_share_measured = q.stance_share_measured_prosthetic = 65;
  q.stance_share_healthy = 70, q.stance_share_prosthetic = 55;     // per 5 % off 65 %
  const double periodicity = 0.2;                                  // weight_periodicity 5
  const double tracking = 2.0 / 5 + 4.0 / 8 + 3.0 / 6;
  const double hand = tracking + 0.5 * 0.3 / 0.2 + (0.2 + 0.05) / 0.1 + (2 + 1) + 3.0 + 10.0 / 5 + 1.0 + 5 * 0.2 +
                      (5.0 + 10.0) / 5;
  EXPECT_NEAR(p.cost(q, walk, periodicity), hand, 1e-9);
  // A walk that falls after two of the six strides costs the fall and the strides it missed.
  walk.outcome = Outcome::fall;
  walk.gait.strides.resize(2);
  EXPECT_NEAR(p.cost(q, walk, periodicity), 50 + 10 * 4, 1e-12);
}
