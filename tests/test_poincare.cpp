// The Poincare map of the coupled gait: it returns states on the section G (prosthetic
// heel at the ground), its cost is finite whatever happens, and a collapse is the fall outcome.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/poincare_map.hpp"

using namespace gait;

TEST(PoincareMap, ReturnsStatesOnTheSection) {
  const PoincareMap P;
  const MapResult r = P(kPaperOptimalEta);
  ASSERT_TRUE(r.ok()) << outcome_name(r.outcome) << ": " << r.message;
  EXPECT_LT(std::abs(r.heel_height), 1e-9) << "heel2 height at the returned state";
  EXPECT_GT(r.stride_time, P.options().min_time);
  for (double v : r.eta_next) EXPECT_TRUE(std::isfinite(v));
  const double f = P.cost(kPaperOptimalEta);
  EXPECT_TRUE(std::isfinite(f));
  EXPECT_GT(f, 0);
}

TEST(PoincareMap, ACollapseIsTheFallOutcomeWithAFiniteCost) {
  PoincareOptions o;
  o.model.cpg_drive = false;  // no joint torques: the walker folds up and the hip drops
  o.min_time = 2.0;           // past any early heel contact, so the collapse decides
  o.max_time = 4.0;
  const PoincareMap P(o);
  const MapResult r = P(kPaperOptimalEta);
  EXPECT_EQ(r.outcome, Outcome::fall) << outcome_name(r.outcome) << ": " << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(P.cost(kPaperOptimalEta), o.failure_cost);
}

TEST(PoincareMap, InvalidStartIsAnOutcomeNotAnException) {
  const PoincareMap P;
  Eq18Vector eta = kPaperOptimalEta;
  eta[0] = std::nan("");
  EXPECT_EQ(P(eta).outcome, Outcome::invalid_start);
  EXPECT_EQ(P.cost(eta), P.options().failure_cost);
}

// The map's evaluations share one immutable model, each simulation with a workspace of its own
// (DynamicsWorkspace): a second evaluation, and two evaluations running at once on two threads on
// the same model, give the result of the first evaluation to the last bit.
TEST(PoincareMap, OneSharedModelGivesTheSameResultOnAnyThread) {
  const PoincareMap P;
  const MapResult first = P(kPaperOptimalEta);
  ASSERT_TRUE(first.ok()) << first.message;
  const MapResult again = P(kPaperOptimalEta);  // the same model, reused
  EXPECT_EQ(again.eta_next, first.eta_next);
  EXPECT_EQ(again.stride_time, first.stride_time);
  MapResult a, b;
  std::thread ta([&] { a = P(kPaperOptimalEta); }), tb([&] { b = P(kPaperOptimalEta); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.eta_next, first.eta_next);
  EXPECT_EQ(b.eta_next, first.eta_next);
  EXPECT_EQ(a.stride_time, first.stride_time);
  EXPECT_EQ(b.stride_time, first.stride_time);
}

// ---- the full-state stride map ----------------------------------------------------------------

// A state of G reached by the model, its section coordinates, and back: state(coordinates(y))
// reproduces y up to the dropped horizontal position, with heel2 on the ground and the four-bar
// closed; the map's image lies on G.
TEST(StrideStateMap, SectionCoordinatesRoundTripOnTheSection) {
  const StrideStateMap F;
  EXPECT_EQ(F.size(), 6 + 8 + 32);
  // From the default gait's start (the paper's g reaches its first heel strike with the four-bar on
  // an assembly that the section's closure from the working-branch guess does not find again).
  double phase = -1;
  const StateMapResult first = F.from_eq18(read_eta_file(default_params_dir() + "/human_gait_start.json", &phase));
  ASSERT_TRUE(first.ok()) << outcome_name(first.outcome) << ": " << first.message;
  EXPECT_LT(std::abs(first.heel_height), 1e-9);

  std::vector<double> y;
  std::string why;
  ASSERT_TRUE(F.state(first.s_next, y, &why)) << why;
  const CoupledGaitModel model;
  DynamicsWorkspace work_k(model.dynamics());
  const Kinematics& k = model.dynamics().evaluate(work_k, 0, y.data());
  EXPECT_LT(std::abs(k.r[2 * model.system().point("heel2") + 1]), 1e-12);
  EXPECT_LT(k.xi.lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_EQ(y[model.y_index("x")], 0.0);
  // Same state as the simulated one but for x: y, thA, thB and the closure's rates recovered.
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (static_cast<int>(i) == model.y_index("x")) continue;
    EXPECT_NEAR(y[i], first.y_next[i], 1e-8) << model.state_names()[i];
  }
  EXPECT_EQ(F.coordinates(y), first.s_next);

  const StateMapResult next = F(first.s_next);
  ASSERT_TRUE(next.ok()) << next.message;
  EXPECT_LT(std::abs(next.heel_height), 1e-9);
  EXPECT_GT(next.stride_time, F.options().min_time);
  EXPECT_TRUE(next.s_next.allFinite());

  Eigen::VectorXd bad = first.s_next;
  bad[0] = std::nan("");
  EXPECT_FALSE(F.state(bad, y, &why));
  EXPECT_NE(why.find("a1"), std::string::npos) << why;
  EXPECT_EQ(F(bad).outcome, Outcome::invalid_start);
  EXPECT_EQ(F.cost(bad), F.options().failure_cost);
}

// The default walking network (params/cpg_human.yaml) has an attracting periodic gait: iterating
// the full-state map from its start contracts the stride-to-stride change by more than an order of
// magnitude in eight strides (find_gait then refines it to 1e-8; docs/results/human_gait).
TEST(StrideStateMap, TheWalkingGaitAttractsItsIterates) {
  const StrideStateMap F;
  // params/human_gait_start.json (its CPG phase is params/walk.yaml's cpg_initial_phase).
  double phase = -1;
  const Eq18Vector start = read_eta_file(default_params_dir() + "/human_gait_start.json", &phase);
  ASSERT_NEAR(phase, WalkSettings::from(load_params(default_params_dir(), "walk.yaml")).cpg_phase, 1e-6);
  StateMapResult r = F.from_eq18(start);
  ASSERT_TRUE(r.ok()) << r.message;
  std::vector<double> change;
  for (int i = 0; i < 9; ++i) {
    const StateMapResult next = F(r.s_next);
    ASSERT_TRUE(next.ok()) << "iterate " << i << ": " << next.message;
    change.push_back((next.s_next - r.s_next).cwiseProduct(F.scales()).norm());
    std::printf("iterate %d: stride %.4f s, change %.3g\n", i, next.stride_time, change.back());
    if (i >= 4) {  // entrained once settled
      EXPECT_NEAR(next.stride_time, 1.195, 0.02) << "iterate " << i;
    }
    r = next;
  }
  EXPECT_LT(change.back(), change.front() / 10);
  EXPECT_LT(change.back(), 2e-3);
}
