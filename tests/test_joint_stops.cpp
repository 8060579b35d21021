// The joint-stop law of MODEL.md ("Hydraulic cylinder": every joint stop uses one continuous law):
// with penetration d >= 0 past the limit, tau = max(0, k_s d + c_s min(d / d_s, 1) dd/dt).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/walker/walk_driver.hpp"
#include "runtime/mechanics/force_elements.hpp"

using namespace gait;
using gait_generated::find_model;

namespace {

JointSpringParameters knee_stop() {
  JointSpringParameters p;
  p.lower = 0.0;
  p.stop_stiffness = 2000;          // N m/rad
  p.stop_damping = 20;              // N m s/rad
  p.stop_damping_depth = M_PI / 180;  // 1 deg
  return p;
}

}  // namespace

TEST(JointStop, TorqueIsContinuousWhenTheStopEngagesAtSpeed) {
  const MultibodySystem sys({find_model("prosthesis")});
  const JointSpring stop(sys, "knee2", knee_stop());
  // A knee extending at 10 rad/s into the stop: at 1e-9 rad of penetration the torque is that of
  // the spring and the ramped damping (both ~0), not the 200 N m a damping switched on at once gives.
  const double rate = -10;
  EXPECT_EQ(stop.torque(1e-3, rate), 0.0);                       // outside the stop: nothing
  EXPECT_LT(std::abs(stop.torque(-1e-9, rate)), 1e-3);            // just inside: continuous
  // Inside the ramp: k_s d + c_s (d / d_s) (-rate), exactly.
  const double d = 0.5 * M_PI / 180;
  EXPECT_NEAR(stop.torque(-d, rate), 2000 * d + 20 * 0.5 * 10, 1e-12);
  // Past the ramp: the full damping.
  const double deep = 3 * M_PI / 180;
  EXPECT_NEAR(stop.torque(-deep, rate), 2000 * deep + 20 * 10, 1e-12);
  // Leaving fast: the damping would pull; the stop never pulls (max(0, .)).
  EXPECT_EQ(stop.torque(-d, 50.0), 0.0);
}

TEST(JointStop, DerivativesMatchFiniteDifferencesOnBothStopsAndTheRamp) {
  const MultibodySystem sys({find_model("prosthesis")});
  JointSpringParameters p = knee_stop();
  p.stiffness = 300, p.damping = 2, p.lower = -0.35, p.upper = 0.35;  // the prosthetic ankle's range
  const JointSpring spring(sys, "ankle2", p);
  const double h = 1e-7;
  int checked = 0;
  for (double theta : {-0.5, -0.352, -0.3499, 0.0, 0.3501, 0.355, 0.6})
    for (double rate : {-3.0, -0.4, 0.0, 0.4, 3.0}) {
      double d_theta, d_rate;
      spring.torque_derivatives(theta, rate, d_theta, d_rate);
      const double fd_theta = (spring.torque(theta + h, rate) - spring.torque(theta - h, rate)) / (2 * h);
      const double fd_rate = (spring.torque(theta, rate + h) - spring.torque(theta, rate - h)) / (2 * h);
      // Skip the kinks (max(0, .) clipping exactly at this state).
      if (std::abs(fd_theta - d_theta) > 1e-3 * (1 + std::abs(d_theta)) &&
          std::abs(spring.torque(theta, rate) - (-300 * theta - 2 * rate)) < 1e-6)
        continue;
      EXPECT_NEAR(d_theta, fd_theta, 1e-4 * (1 + std::abs(fd_theta))) << "theta " << theta << ", rate " << rate;
      EXPECT_NEAR(d_rate, fd_rate, 1e-4 * (1 + std::abs(fd_rate))) << "theta " << theta << ", rate " << rate;
      ++checked;
    }
  EXPECT_GE(checked, 30);
}

TEST(JointStop, CoupledModelHasTheHealthyKneeAndAnkleLimits) {
  // params/healthy_joints.yaml: the healthy knee stops hyperextension and the ankle has a range.
  const CoupledGaitModel with{CoupledGaitOptions{}};
  CoupledGaitOptions o;
  o.healthy_joint_limits = false;
  const CoupledGaitModel without(o);
  const MultibodySystem& sys = with.system();
  // A valid state, then the healthy shank and foot turned so that the knee is hyperextended 5 deg
  // and the ankle plantarflexed 40 deg (the healthy leg is not in the four-bar's closure).
  std::vector<double> y = complete_eq18(with, kPaperOptimalEta, 1e-12).y;
  ASSERT_FALSE(y.empty());
  const double a1 = y[with.y_index("a1")];
  y[with.y_index("a11")] = a1 + 5 * M_PI / 180;
  y[with.y_index("b1")] = y[with.y_index("a11")] - 40 * M_PI / 180;
  std::vector<double> dy_with(y.size()), dy_without(y.size());
  DynamicsWorkspace work_with(with.dynamics()), work_without(without.dynamics());
  with.dynamics().derivatives(work_with, 0, y.data(), dy_with.data());
  without.dynamics().derivatives(work_without, 0, y.data(), dy_without.data());
  const Kinematics& k = with.dynamics().evaluate(work_with, 0, y.data());
  EXPECT_NEAR(k.theta[sys.joint("knee1")], -5 * M_PI / 180, 1e-9);
  EXPECT_NEAR(k.theta[sys.joint("ankle1")], -40 * M_PI / 180, 1e-9);
  const int nf = with.dynamics().n_free();
  const int a11 = with.y_index("a11") + nf;
  const int a1r = with.y_index("a1") + nf, b1r = with.y_index("b1") + nf;
  EXPECT_GT((dy_with[a1r] - dy_with[a11]) - (dy_without[a1r] - dy_without[a11]), 10.0);  // rad/s^2
  EXPECT_GT((dy_with[b1r] - dy_with[a11]) - (dy_without[b1r] - dy_without[a11]), 10.0);
}
