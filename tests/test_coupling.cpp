// Eq. (15): the runtime's assembly of the healthy and prosthesis subsystems against the coupled
// model derived as one Lagrangian by the generator (models/coupled.yaml), and the closure drift
// over 20 s of driven gait.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "runtime/mechanics/multibody.hpp"
#include "runtime/prosthesis/prosthesis_experiment.hpp"
#include "runtime/walker/coupled_gait.hpp"

using namespace gait;
using gait_generated::find_model;

TEST(Coupling, AssembledSubsystemsEqualTheGeneratedCoupledModel) {
  MultibodySystem assembled({find_model("healthy"), find_model("prosthesis")}, coupled_coordinate_order());
  MultibodySystem whole({find_model("coupled")});
  ASSERT_EQ(assembled.coord_names(), whole.coord_names());
  Kinematics a = assembled.make_workspace(), w = whole.make_workspace();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5);
  const int n = assembled.n_coords();
  for (int trial = 0; trial < 200; ++trial) {
    double q[10], qd[10];
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng);
    assembled.evaluate(q, qd, a);
    whole.evaluate(q, qd, w);
    const double scale = w.M.cwiseAbs().maxCoeff();
    EXPECT_LT((a.M - w.M).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT((a.h - w.h).cwiseAbs().maxCoeff(), 1e-12 * (1 + w.h.cwiseAbs().maxCoeff()));
    EXPECT_LT((a.N - w.N).cwiseAbs().maxCoeff(), 1e-12 * (1 + w.N.cwiseAbs().maxCoeff()));
    EXPECT_LT((a.Phi - w.Phi).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((a.cbias - w.cbias).cwiseAbs().maxCoeff(), 1e-12 * (1 + w.cbias.cwiseAbs().maxCoeff()));
    for (const char* p : {"heel1", "toe1", "heel2", "toe2", "H", "D"}) {
      const int ia = assembled.point(p), iw = whole.point(p);
      for (int d = 0; d < 2; ++d) {
        EXPECT_NEAR(a.r[2 * ia + d], w.r[2 * iw + d], 1e-14);
        EXPECT_NEAR(a.v[2 * ia + d], w.v[2 * iw + d], 1e-12);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(a.J[(2 * ia + d) * n + i], w.J[(2 * iw + d) * n + i], 1e-14);
      }
    }
    double Ta, Va, Tw, Vw;
    assembled.energies(q, qd, Ta, Va);
    whole.energies(q, qd, Tw, Vw);
    EXPECT_NEAR(Ta, Tw, 1e-10 * (1 + Tw));
    EXPECT_NEAR(Va, Vw, 1e-10 * (1 + std::abs(Vw)));
  }
}

// A single subsystem in its own coordinate order takes the fast paths of evaluate() and
// evaluate_derivatives() (the kernel writes straight into the workspace, no zero-fill): the same
// model with its coordinates in reverse order takes the general zero-fill-and-scatter path. They
// must agree entry by entry over a sequence of states (a stale entry from an earlier call would
// show here).
TEST(Coupling, SingleSubsystemFastPathsEqualTheGeneralAssembly) {
  const gait_generated::ModelDescriptor* model = find_model("prosthesis");
  MultibodySystem fast({model});
  std::vector<std::string> reversed = fast.coord_names();
  std::reverse(reversed.begin(), reversed.end());
  MultibodySystem general({model}, reversed);
  const int n = fast.n_coords(), nc = fast.n_constraints();
  std::vector<int> perm(n);  // fast index -> general index
  for (int i = 0; i < n; ++i) perm[i] = general.coord(fast.coord_names()[i]);
  Kinematics kf = fast.make_workspace(), kg = general.make_workspace();
  KinematicsDerivatives df = fast.make_derivative_workspace(), dg = general.make_derivative_workspace();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(n), qd(n), a(n), b(n), mu(std::max(nc, 1)), qg(n), qdg(n), ag(n), bg(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng), a[i] = rate(rng), b[i] = rate(rng);
    for (auto& m : mu) m = rate(rng);
    for (int i = 0; i < n; ++i) qg[perm[i]] = q[i], qdg[perm[i]] = qd[i], ag[perm[i]] = a[i], bg[perm[i]] = b[i];
    fast.evaluate(q.data(), qd.data(), kf);
    general.evaluate(qg.data(), qdg.data(), kg);
    fast.evaluate_derivatives(q.data(), qd.data(), a.data(), b.data(), mu.data(), df);
    general.evaluate_derivatives(qg.data(), qdg.data(), ag.data(), bg.data(), mu.data(), dg);
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(kf.h[i], kg.h[perm[i]]) << "trial " << trial;
      for (int j = 0; j < n; ++j) {
        const int gi = perm[i], gj = perm[j];
        ASSERT_EQ(kf.M(i, j), kg.M(gi, gj));
        ASSERT_EQ(df.dMa(i, j), dg.dMa(gi, gj)) << "trial " << trial << " (" << i << ", " << j << ")";
        ASSERT_EQ(df.dh_dq(i, j), dg.dh_dq(gi, gj));
        ASSERT_EQ(df.dh_dqd(i, j), dg.dh_dqd(gi, gj));
        ASSERT_EQ(df.dN(i, j), dg.dN(gi, gj));
        ASSERT_EQ(df.dPhimu(i, j), dg.dPhimu(gi, gj));
        for (int p = 0; p < 2 * fast.n_points(); ++p)
          ASSERT_EQ(df.Hr[(p * n + i) * n + j], dg.Hr[(p * n + gi) * n + gj]) << "trial " << trial << " point row " << p;
        for (int f = 0; f < fast.n_forces(); ++f) ASSERT_EQ(df.Hl[(f * n + i) * n + j], dg.Hl[(f * n + gi) * n + gj]);
        for (int k = 0; k < fast.n_joints(); ++k) ASSERT_EQ(df.HG[(k * n + i) * n + j], dg.HG[(k * n + gi) * n + gj]);
      }
      for (int r = 0; r < nc; ++r) {
        ASSERT_EQ(kf.Phi(r, i), kg.Phi(r, perm[i]));
        ASSERT_EQ(df.dPhib(r, i), dg.dPhib(r, perm[i]));
        ASSERT_EQ(df.dcb_dq(r, i), dg.dcb_dq(r, perm[i]));
        ASSERT_EQ(df.dcb_dqd(r, i), dg.dcb_dqd(r, perm[i]));
      }
    }
  }
}

// The right-hand side's evaluation (rhs_terms: the feet's contact points only) gives exactly the
// full evaluation's numbers for everything a right-hand side reads, in the assembled walker and
// in the single prosthesis' fast path, and NaN for the points it does not compute. It alternates
// with full evaluations in one workspace, so a value left over from the other kind would show.
TEST(Coupling, RhsEvaluationEqualsTheFullOneAtTheFeetAndMarksTheOtherPoints) {
  MultibodySystem walker({find_model("healthy"), find_model("prosthesis")}, coupled_coordinate_order());
  MultibodySystem prosthesis({find_model("prosthesis")});
  EXPECT_FALSE(walker.rhs_terms_cover({walker.point("heel1"), walker.point("knee1")}));
  EXPECT_FALSE(prosthesis.rhs_terms_cover({prosthesis.point("ankle2")}));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5);
  for (MultibodySystem* sys : {&walker, &prosthesis}) {
    std::vector<int> feet;
    for (const std::string& p : sys->point_names())
      if (p == "heel1" || p == "toe1" || p == "heel2" || p == "toe2") feet.push_back(sys->point(p));
    ASSERT_EQ(feet.size(), sys == &walker ? 4u : 2u);
    ASSERT_TRUE(sys->rhs_terms_cover(feet));
    Kinematics lean = sys->make_workspace(feet), full = sys->make_workspace(feet);
    const int n = sys->n_coords();
    for (int trial = 0; trial < 60; ++trial) {
      std::vector<double> q(n), qd(n);
      for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng);
      sys->evaluate(q.data(), qd.data(), full);
      if (trial % 3 == 2) {  // a full evaluation in between, at another state
        std::vector<double> q2(n, 0.1), qd2(n, -0.2);
        sys->evaluate(q2.data(), qd2.data(), lean);
      }
      sys->evaluate_for_rhs(q.data(), qd.data(), lean);
      ASSERT_EQ(lean.M, full.M) << "trial " << trial;
      ASSERT_EQ(lean.h, full.h);
      ASSERT_EQ(lean.N, full.N);
      ASSERT_EQ(lean.Phi, full.Phi);
      ASSERT_EQ(lean.xi, full.xi);
      ASSERT_EQ(lean.cbias, full.cbias);
      ASSERT_EQ(lean.l, full.l);
      ASSERT_EQ(lean.dl, full.dl);
      ASSERT_EQ(lean.theta, full.theta);
      ASSERT_EQ(lean.theta_rate, full.theta_rate);
      ASSERT_EQ(lean.G, full.G);
      for (int p = 0; p < sys->n_points(); ++p) {
        const bool declared = std::find(feet.begin(), feet.end(), p) != feet.end();
        for (int d = 0; d < 2; ++d) {
          if (declared) {
            ASSERT_EQ(lean.r[2 * p + d], full.r[2 * p + d]) << sys->point_names()[p];
            ASSERT_EQ(lean.v[2 * p + d], full.v[2 * p + d]) << sys->point_names()[p];
            for (int i = 0; i < n; ++i) ASSERT_EQ(lean.J[(2 * p + d) * n + i], full.J[(2 * p + d) * n + i]);
          } else {
            ASSERT_TRUE(std::isnan(lean.r[2 * p + d])) << sys->point_names()[p];
            ASSERT_TRUE(std::isnan(lean.v[2 * p + d])) << sys->point_names()[p];
          }
        }
      }
    }
  }
}

// A derivative workspace for the contact points only (what the analytic Jacobian of the walker
// uses), reused over a sequence of states, holds exactly the numbers of a fresh workspace for
// every point evaluated once at each state: the assembly skips no fill that an entry needs.
TEST(Coupling, DerivativesForTheDeclaredPointsEqualTheFullAssembly) {
  MultibodySystem walker({find_model("healthy"), find_model("prosthesis")}, coupled_coordinate_order());
  const std::vector<int> feet = {walker.point("heel1"), walker.point("toe1"), walker.point("heel2"), walker.point("toe2")};
  KinematicsDerivatives lean = walker.make_derivative_workspace(feet);
  const int n = walker.n_coords(), nc = walker.n_constraints();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<double> q(n), qd(n), a(n), b(n), mu(nc);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng), a[i] = rate(rng), b[i] = rate(rng);
    for (double& m : mu) m = rate(rng);
    KinematicsDerivatives full = walker.make_derivative_workspace();
    walker.evaluate_derivatives(q.data(), qd.data(), a.data(), b.data(), mu.data(), lean);
    walker.evaluate_derivatives(q.data(), qd.data(), a.data(), b.data(), mu.data(), full);
    ASSERT_EQ(lean.dMa, full.dMa) << "trial " << trial;
    ASSERT_EQ(lean.dh_dq, full.dh_dq);
    ASSERT_EQ(lean.dh_dqd, full.dh_dqd);
    ASSERT_EQ(lean.dN, full.dN);
    ASSERT_EQ(lean.dPhimu, full.dPhimu);
    ASSERT_EQ(lean.dPhib, full.dPhib);
    ASSERT_EQ(lean.dcb_dq, full.dcb_dq);
    ASSERT_EQ(lean.dcb_dqd, full.dcb_dqd);
    ASSERT_EQ(lean.Hl, full.Hl);
    ASSERT_EQ(lean.HG, full.HG);
    for (int p : feet)
      for (int e = 2 * p * n * n; e < (2 * p + 2) * n * n; ++e) ASSERT_EQ(lean.Hr[e], full.Hr[e]) << walker.point_names()[p];
  }
}

TEST(Coupling, ClosureDriftStaysBelow1e8Over20SecondsOfDrivenGait) {
  const ProsthesisExperiment experiment(ProsthesisExperimentOptions{});
  const int cycles = static_cast<int>(std::ceil(20.0 / experiment.period()));
  const ProsthesisRun run = experiment.simulate(20400, 1020, cycles, 100);
  ASSERT_TRUE(run.ok()) << run.sim.message;
  EXPECT_GE(run.sim.t_end, 20.0);
  double worst = 0;
  for (double v : run.sim.trajectory.series("closure_residual")) worst = std::max(worst, v);
  EXPECT_LT(worst, 1e-8) << "largest |xi| over " << run.sim.t_end << " s: " << worst << " m";
}
