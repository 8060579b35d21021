// The CPG of Eqs. (12)-(14) alone (no mechanics): limit cycle, claimed period and phase lags of
// params/cpg.yaml, attraction after perturbations, output limits, parameter errors, Eq. (12).
#include "runtime/control/matsuoka_cpg.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/support/parameters.hpp"

// ---- allocation counter (derivatives/outputs/torques run in the integrator's RHS) -------------
#if !defined(__SANITIZE_ADDRESS__)
#define GAIT_COUNT_ALLOCATIONS 1
#if defined(__GNUC__) && !defined(__clang__)
// GCC pairs the replaced operator new with the free() below after inlining and warns, although
// both sides use malloc/free consistently.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace
void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace gait {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int N = MatsuokaCpg::kStateSize;
constexpr double kStep = 1e-3;  // RK4 step [s]; lags agree with h = 5e-4 to 1e-5 rad

std::string cpg_yaml() { return default_params_dir() + "/cpg.yaml"; }

double wrap(double x) {
  x = std::fmod(x + kPi, 2 * kPi);
  if (x < 0) x += 2 * kPi;
  return x - kPi;
}

// Feedback as a function of the state (and of the previous sample), or none.
using FeedbackLaw = std::function<CpgFeedback(const double* s)>;

void rk4(const MatsuokaCpg& cpg, double t, double* s, double h, const CpgFeedback& fb) {
  double k1[N], k2[N], k3[N], k4[N], tmp[N];
  cpg.derivatives(t, s, fb, k1);
  for (int i = 0; i < N; ++i) tmp[i] = s[i] + 0.5 * h * k1[i];
  cpg.derivatives(t + 0.5 * h, tmp, fb, k2);
  for (int i = 0; i < N; ++i) tmp[i] = s[i] + 0.5 * h * k2[i];
  cpg.derivatives(t + 0.5 * h, tmp, fb, k3);
  for (int i = 0; i < N; ++i) tmp[i] = s[i] + h * k3[i];
  cpg.derivatives(t + h, tmp, fb, k4);
  for (int i = 0; i < N; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

struct Trace {
  std::vector<double> t;
  std::vector<std::array<double, 4>> ref, k, us;  // theta_ref, stiffness, u^s_e
  std::vector<std::array<double, N>> state;
};

// Integrates from s (updated in place) for `duration` s; the feedback is sampled once per step.
Trace simulate(const MatsuokaCpg& cpg, double* s, double duration, const FeedbackLaw& law = nullptr) {
  Trace tr;
  const int steps = static_cast<int>(std::lround(duration / kStep));
  double t = 0;
  auto record = [&] {
    std::array<double, 4> r, k, u;
    cpg.outputs(s, r.data(), k.data());
    for (int j = 0; j < 4; ++j) u[j] = s[MatsuokaCpg::index(1, j, 0)];
    std::array<double, N> st;
    std::copy(s, s + N, st.begin());
    tr.t.push_back(t);
    tr.ref.push_back(r);
    tr.k.push_back(k);
    tr.us.push_back(u);
    tr.state.push_back(st);
  };
  record();
  for (int i = 0; i < steps; ++i) {
    const CpgFeedback fb = law ? law(s) : CpgFeedback{};
    rk4(cpg, t, s, kStep, fb);
    t += kStep;
    record();
  }
  return tr;
}

// Upward crossings of sig(i) - level at samples i >= i0, linearly interpolated.
std::vector<double> upward_crossings(const Trace& tr, const std::function<double(size_t)>& sig, double level,
                                     size_t i0, std::vector<size_t>* at = nullptr) {
  std::vector<double> out;
  for (size_t i = std::max<size_t>(i0, 1); i < tr.t.size(); ++i) {
    const double a = sig(i - 1) - level, b = sig(i) - level;
    if (a < 0 && b >= 0) {
      out.push_back(tr.t[i - 1] + (tr.t[i] - tr.t[i - 1]) * (-a) / (b - a));
      if (at) at->push_back(i);
    }
  }
  return out;
}

struct CycleStats {
  std::vector<double> periods;
  double period = 0;
  std::array<double, 4> mean{}, amplitude{}, midrange{}, phase{}, stiffness_phase{}, k_max{}, k_min{};
};

// Measures the cycle on [t_from, end]: periods from upward crossings of theta_ref_hip1 - mean;
// lags of each joint between the last-but-one hip1 crossing and the next crossing of that joint.
CycleStats analyse(const Trace& tr, double t_from) {
  CycleStats c;
  const size_t i0 = std::lower_bound(tr.t.begin(), tr.t.end(), t_from) - tr.t.begin();
  std::array<double, 4> lo, hi;
  lo.fill(1e300), hi.fill(-1e300), c.k_max.fill(-1e300), c.k_min.fill(1e300);
  for (size_t i = i0; i < tr.t.size(); ++i)
    for (int j = 0; j < 4; ++j) {
      lo[j] = std::min(lo[j], tr.ref[i][j]), hi[j] = std::max(hi[j], tr.ref[i][j]);
      c.k_max[j] = std::max(c.k_max[j], tr.k[i][j]), c.k_min[j] = std::min(c.k_min[j], tr.k[i][j]);
    }
  auto hip1 = [&](size_t i) { return tr.ref[i][kCpgHip1]; };
  const auto coarse = upward_crossings(tr, hip1, 0.5 * (lo[0] + hi[0]), i0);
  if (coarse.size() < 3) return c;
  // Mean of every signal over whole cycles.
  const size_t a = std::lower_bound(tr.t.begin(), tr.t.end(), coarse.front()) - tr.t.begin();
  const size_t b = std::lower_bound(tr.t.begin(), tr.t.end(), coarse.back()) - tr.t.begin();
  for (int j = 0; j < 4; ++j) {
    double sum = 0;
    for (size_t i = a; i < b; ++i) sum += tr.ref[i][j];
    c.mean[j] = sum / static_cast<double>(b - a);
    c.amplitude[j] = 0.5 * (hi[j] - lo[j]);
    c.midrange[j] = 0.5 * (hi[j] + lo[j]);
  }
  const auto up = upward_crossings(tr, hip1, c.mean[kCpgHip1], i0);
  if (up.size() < 3) return c;
  for (size_t k = 1; k < up.size(); ++k) c.periods.push_back(up[k] - up[k - 1]);
  c.period = c.periods.back();
  const double t_ref = up[up.size() - 2];
  for (int j = 0; j < 4; ++j) {
    const auto uj = upward_crossings(tr, [&](size_t i) { return tr.ref[i][j]; }, c.mean[j], i0);
    const auto it = std::lower_bound(uj.begin(), uj.end(), t_ref);
    c.phase[j] = it == uj.end() ? NAN : wrap(2 * kPi * (*it - t_ref) / c.period);
    const auto us = upward_crossings(tr, [&](size_t i) { return tr.us[i][j]; }, 0.0, i0);
    const auto is = std::lower_bound(us.begin(), us.end(), t_ref);
    c.stiffness_phase[j] = is == us.end() ? NAN : wrap(2 * kPi * (*is - t_ref) / c.period);
  }
  return c;
}

// The state where theta_ref_hip1 crosses `level` upwards (a Poincare section), for t >= t_from.
std::vector<std::array<double, N>> section_states(const Trace& tr, double level, double t_from) {
  const size_t i0 = std::lower_bound(tr.t.begin(), tr.t.end(), t_from) - tr.t.begin();
  std::vector<size_t> at;
  const auto up = upward_crossings(tr, [&](size_t i) { return tr.ref[i][kCpgHip1]; }, level, i0, &at);
  std::vector<std::array<double, N>> out;
  for (size_t k = 0; k < up.size(); ++k) {
    const size_t i = at[k];
    const double w = (up[k] - tr.t[i - 1]) / (tr.t[i] - tr.t[i - 1]);
    std::array<double, N> st;
    for (int q = 0; q < N; ++q) st[q] = tr.state[i - 1][q] + w * (tr.state[i][q] - tr.state[i - 1][q]);
    out.push_back(st);
  }
  return out;
}

// Eq. (12)'s constant damping of joint j in a parameter file.
double c_of(const ParameterSet& p, int j) { return p.get(std::string("damping_") + cpg_joint_name(j), "N*m*s/rad"); }

double max_abs_diff(const std::array<double, N>& a, const std::array<double, N>& b) {
  double d = 0;
  for (int i = 0; i < N; ++i) d = std::max(d, std::fabs(a[i] - b[i]));
  return d;
}

class MatsuokaCpgTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    params_ = new ParameterSet(ParameterSet::load(cpg_yaml()));
    cpg_ = new MatsuokaCpg(MatsuokaCpg::from_params(*params_));
    double s[N];
    cpg_->initial_state(s);
    trace_ = new Trace(simulate(*cpg_, s, 40.0));
    stats_ = new CycleStats(analyse(*trace_, 28.0));  // the transient is over after about 5 s
  }
  static void TearDownTestSuite() {
    delete stats_;
    delete trace_;
    delete cpg_;
    delete params_;
  }
  static ParameterSet* params_;
  static MatsuokaCpg* cpg_;
  static Trace* trace_;
  static CycleStats* stats_;
};
ParameterSet* MatsuokaCpgTest::params_ = nullptr;
MatsuokaCpg* MatsuokaCpgTest::cpg_ = nullptr;
Trace* MatsuokaCpgTest::trace_ = nullptr;
CycleStats* MatsuokaCpgTest::stats_ = nullptr;

TEST_F(MatsuokaCpgTest, LoadsFromFile) {
  const MatsuokaCpg cpg = MatsuokaCpg::from_file(cpg_yaml());
  EXPECT_EQ(cpg.state_size(), N);
  EXPECT_EQ(std::string(cpg_joint_name(kCpgHip1)), "hip1");
  EXPECT_EQ(std::string(cpg_joint_name(kCpgAnkle)), "ankle");
  double a[N], b[N];
  cpg.initial_state(a);
  cpg_->initial_state(b);
  for (int i = 0; i < N; ++i) EXPECT_EQ(a[i], b[i]);
}

TEST_F(MatsuokaCpgTest, SettlesOnCycleWithClaimedPeriodAndLags) {
  const CycleStats& c = *stats_;
  const CpgClaims& claim = cpg_->claims();
  ASSERT_GE(c.periods.size(), 8u) << "no sustained oscillation";
  for (size_t k = 1; k < c.periods.size(); ++k)
    EXPECT_NEAR(c.periods[k], c.periods[k - 1], 1e-3 * c.periods[k - 1]) << "period " << k;
  EXPECT_NEAR(c.period, claim.period, 0.02 * claim.period);
  EXPECT_NEAR(c.period, 1.196, 0.02 * 1.196) << "measured stride 1.19-1.20 s";
  for (int j = 1; j < 4; ++j)
    EXPECT_LT(std::fabs(wrap(c.phase[j] - claim.phase[j])), 0.05)
        << cpg_joint_name(j) << ": measured lag " << c.phase[j] << ", claimed " << claim.phase[j];
  EXPECT_LT(std::fabs(wrap(c.phase[kCpgHip2] - kPi)), 0.05) << "hips not in antiphase";
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(c.amplitude[j], claim.amplitude[j], 0.02 * claim.amplitude[j]) << cpg_joint_name(j);
    EXPECT_NEAR(c.midrange[j], claim.midrange[j], 0.01) << cpg_joint_name(j);
    EXPECT_LT(std::fabs(wrap(c.stiffness_phase[j] - claim.stiffness_phase[j])), 0.05) << cpg_joint_name(j);
    EXPECT_NEAR(c.k_max[j], claim.stiffness_peak[j], 0.02 * claim.stiffness_peak[j]) << cpg_joint_name(j);
  }
  // Gait-like excursions (about +-20 deg hip, 0-60 deg knee, +-15 deg ankle).
  const double deg = kPi / 180;
  EXPECT_GT(c.amplitude[kCpgHip1], 12 * deg);
  EXPECT_LT(c.amplitude[kCpgHip1], 22 * deg);
  EXPECT_GT(c.midrange[kCpgKnee] - c.amplitude[kCpgKnee], -2 * deg);
  EXPECT_GT(c.midrange[kCpgKnee] + c.amplitude[kCpgKnee], 55 * deg);
  EXPECT_LT(c.midrange[kCpgKnee] + c.amplitude[kCpgKnee], 70 * deg);
  EXPECT_NEAR(c.amplitude[kCpgAnkle], 15 * deg, 3 * deg);
  // The describing-function estimate.
  EXPECT_NEAR(cpg_->natural_period(), c.period, 0.02 * c.period);
}

TEST_F(MatsuokaCpgTest, PerturbedStateReturnsToTheSameCycle) {
  const CycleStats& ref = *stats_;
  const double level = ref.mean[kCpgHip1];
  const auto ref_section = section_states(*trace_, level, 28.0);
  ASSERT_FALSE(ref_section.empty());
  const std::array<double, N> on_cycle = trace_->state.back();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> kick(-0.3, 0.3);
  std::vector<std::array<double, N>> starts;
  {  // a random kick of every neuron
    std::array<double, N> s = on_cycle;
    for (double& x : s) x += kick(rng);
    starts.push_back(s);
  }
  {  // the hips put (nearly) in phase: hip2's e and f swapped; stiffness pairs reset. (Exactly
     // in phase would be an invariant, unstable set: the test would only wait for round-off.)
    std::array<double, N> s = on_cycle;
    for (int v = 0; v < 4; v += 2)
      std::swap(s[MatsuokaCpg::index(0, kCpgHip2, v)], s[MatsuokaCpg::index(0, kCpgHip2, v + 1)]);
    s[MatsuokaCpg::index(0, kCpgHip2, 0)] += 0.05;
    for (int j = 0; j < 4; ++j)
      for (int v = 0; v < 4; ++v) s[MatsuokaCpg::index(1, j, v)] = 0.0;
    starts.push_back(s);
  }
  for (size_t n = 0; n < starts.size(); ++n) {
    SCOPED_TRACE("perturbation " + std::to_string(n));
    std::array<double, N> s = starts[n];
    const Trace tr = simulate(*cpg_, s.data(), 30.0);
    const CycleStats after = analyse(tr, 18.0);
    ASSERT_GE(after.periods.size(), 8u);
    EXPECT_NEAR(after.period, ref.period, 1e-5 * ref.period);
    for (int j = 0; j < 4; ++j) {
      EXPECT_LT(std::fabs(wrap(after.phase[j] - ref.phase[j])), 1e-3) << cpg_joint_name(j);
      EXPECT_NEAR(after.amplitude[j], ref.amplitude[j], 1e-4) << cpg_joint_name(j);
      EXPECT_NEAR(after.k_max[j], ref.k_max[j], 1e-2) << cpg_joint_name(j);
    }
    // Same orbit, not merely the same period: where theta_ref_hip1 crosses its mean upwards (a
    // Poincare section, which removes the free time shift) the state is the unperturbed one.
    // A neutral oscillation would keep part of the kick (e.g. a changed amplitude) for ever.
    const auto sec = section_states(tr, level, 0.0);
    ASSERT_GE(sec.size(), 20u);
    EXPECT_LT(max_abs_diff(sec.back(), ref_section.back()), 1e-4);
    // ... and it got there by contraction: the distance to the cycle shrinks cycle by cycle.
    const double d1 = max_abs_diff(sec[1], ref_section.back());
    const double d12 = max_abs_diff(sec[12], ref_section.back());
    EXPECT_GT(d1, 1e-2);
    EXPECT_LT(d12, 1e-3 * d1) << "d1 = " << d1 << ", d12 = " << d12;
  }
}

TEST_F(MatsuokaCpgTest, OutputsRespectSaturationAndStiffnessIsNonNegative) {
  for (size_t i = 0; i < trace_->t.size(); ++i)
    for (int j = 0; j < 4; ++j) {
      ASSERT_LE(std::fabs(trace_->ref[i][j]), kPi / 2);
      ASSERT_GE(trace_->k[i][j], 0.0);
      ASSERT_GE(trace_->k[i][j], params_->get(std::string("k_min_") + cpg_joint_name(j), "N*m/rad"));
    }
  // The low-stiffness half cycle sits exactly at k_min (k = k_min + gain max(0, u)).
  for (int j = 0; j < 4; ++j)
    EXPECT_DOUBLE_EQ(stats_->k_min[j], params_->get(std::string("k_min_") + cpg_joint_name(j), "N*m/rad"));

  // An amplitude far beyond pi/2 saturates the reference exactly at +-pi/2.
  ParameterSet p = *params_;
  p.set("amplitude_hip1", 10.0, "rad");
  p.set("amplitude_knee", 10.0, "rad");
  const MatsuokaCpg big = MatsuokaCpg::from_params(p);
  double s[N];
  big.initial_state(s);
  const Trace tr = simulate(big, s, 10.0);
  for (int j : {kCpgHip1, kCpgKnee}) {
    double lo = 1e9, hi = -1e9;
    for (const auto& r : tr.ref) lo = std::min(lo, r[j]), hi = std::max(hi, r[j]);
    EXPECT_EQ(hi, kPi / 2) << cpg_joint_name(j);
    EXPECT_EQ(lo, -kPi / 2) << cpg_joint_name(j);
  }
  // Arbitrary (also far-off) states: still within limits.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-50, 50);
  for (int n = 0; n < 1000; ++n) {
    for (double& x : s) x = any(rng);
    double r[4], k[4];
    big.outputs(s, r, k);
    for (int j = 0; j < 4; ++j) {
      ASSERT_LE(std::fabs(r[j]), kPi / 2);
      ASSERT_GE(k[j], 0.0);
    }
  }
}

TEST_F(MatsuokaCpgTest, TorquesFollowEq12) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-1.2, 1.2), rate(-6, 6);
  const double c[4] = {params_->get("damping_hip1", "N*m*s/rad"), params_->get("damping_hip2", "N*m*s/rad"),
                       params_->get("damping_knee", "N*m*s/rad"), params_->get("damping_ankle", "N*m*s/rad")};
  for (size_t i = 0; i < trace_->t.size(); i += 997) {
    const double* s = trace_->state[i].data();
    double theta[4], rate_[4], tau[4], ref[4], k[4];
    for (int j = 0; j < 4; ++j) theta[j] = ang(rng), rate_[j] = rate(rng);
    cpg_->torques(s, theta, rate_, tau);
    cpg_->outputs(s, ref, k);
    for (int j = 0; j < 4; ++j) {
      EXPECT_EQ(cpg_->damping(j, k[j]), c[j]);  // no damping_per_stiffness in the file: Eq. (12) as printed
      const double expected = -k[j] * (theta[j] - ref[j]) - c[j] * rate_[j];
      EXPECT_NEAR(tau[j], expected, 1e-12 * (1 + std::fabs(expected)));
    }
  }
  // A hand-built state: hip1 flexor at u = 0.4, extensor silent; hip1 stiffness neuron at 0.2.
  double s[N] = {};
  s[MatsuokaCpg::index(0, kCpgHip1, 0)] = 0.4;
  s[MatsuokaCpg::index(0, kCpgHip1, 1)] = -0.3;
  s[MatsuokaCpg::index(1, kCpgHip1, 0)] = 0.2;
  const double ref = params_->get("offset_hip1", "rad") + params_->get("amplitude_hip1", "rad") * 0.4;
  const double k = params_->get("k_min_hip1", "N*m/rad") + params_->get("k_gain_hip1", "N*m/rad") * 0.2;
  const double theta[4] = {0.5, 0, 0, 0}, rate_[4] = {1.0, 0, 0, 0};
  double tau[4];
  cpg_->torques(s, theta, rate_, tau);
  EXPECT_NEAR(tau[kCpgHip1], -k * (0.5 - ref) - c[0] * 1.0, 1e-12);
  // Joints at rest exactly on their reference carry no torque.
  double r[4], kk[4], zero[4] = {0, 0, 0, 0};
  cpg_->outputs(s, r, kk);
  cpg_->torques(s, r, zero, tau);
  for (int j = 0; j < 4; ++j) EXPECT_EQ(tau[j], 0.0);
}

// c_j = damping_j + damping_per_stiffness_j k_j: the damping torque of a joint grows with the
// stiffness the network gives it, and is Eq. (12)'s alone where the stiffness is zero.
TEST_F(MatsuokaCpgTest, StiffnessProportionalDampingScalesWithTheJointsStiffness) {
  ParameterSet p = *params_;
  const double per_stiffness[4] = {0.01, 0.0, 0.04, 0.02};  // s
  for (int j = 0; j < 4; ++j) p.set(std::string("damping_per_stiffness_") + cpg_joint_name(j), per_stiffness[j], "s");
  const MatsuokaCpg cpg = MatsuokaCpg::from_params(p);
  double s[N] = {};
  s[MatsuokaCpg::index(1, kCpgKnee, 0)] = 0.3;  // the knee's stiffness neuron active
  double ref[4], k[4];
  cpg.outputs(s, ref, k);
  const double theta[4] = {0.1, -0.2, 0.4, 0.05}, rate[4] = {1.5, -2.0, 4.0, -3.0};
  double tau[4];
  cpg.torques(s, theta, rate, tau);
  const double c_knee = params_->get("damping_knee", "N*m*s/rad");
  const double k_knee = params_->get("k_min_knee", "N*m/rad") + params_->get("k_gain_knee", "N*m/rad") * 0.3;
  EXPECT_NEAR(k[kCpgKnee], k_knee, 1e-12 * k_knee);
  EXPECT_NEAR(tau[kCpgKnee], -k_knee * (0.4 - ref[kCpgKnee]) - (c_knee + 0.04 * k_knee) * 4.0, 1e-9);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(cpg.damping(j, k[j]), c_of(*params_, j) + per_stiffness[j] * k[j], 1e-12);
    EXPECT_EQ(cpg.damping(j, 0.0), c_of(*params_, j));
  }
  // A negative value is refused, naming the parameter.
  p.set("damping_per_stiffness_knee", -0.01, "s");
  try {
    MatsuokaCpg::from_params(p);
    FAIL() << "a negative damping_per_stiffness was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("damping_per_stiffness_knee"), std::string::npos) << e.what();
  }
}

TEST_F(MatsuokaCpgTest, FeedbackEntersAsDocumented) {
  ParameterSet p = *params_;
  const double g_theta = 0.3, g_c = 0.2, g_cs = 0.4;
  p.set("fb_hip_angle", g_theta, "1/rad");
  p.set("fb_contact_hip", g_c, "1");
  p.set("fb_contact_stiffness", g_cs, "1");
  const MatsuokaCpg cpg = MatsuokaCpg::from_params(p);
  const double* s = trace_->state[trace_->state.size() / 2].data();
  CpgFeedback fb;
  const double th[4] = {0.3, -0.2, 0.7, 0.1};
  for (int j = 0; j < 4; ++j) fb.theta[j] = th[j], fb.theta_rate[j] = 2.0;
  fb.contact[0] = 1.0, fb.contact[1] = 0.25;
  double d0[N], d1[N];
  cpg.derivatives(0, s, CpgFeedback{}, d0);
  cpg.derivatives(0, s, fb, d1);
  const double tau = p.get("tau_hip1", "s"), tau_s = p.get("tau_s_hip1", "s");
  std::vector<double> expected(N, 0.0);
  for (int h = 0; h < 2; ++h) {
    const double f = -g_theta * th[h] - g_c * fb.contact[h];
    expected[MatsuokaCpg::index(0, h, 0)] = f / tau;   // flexor
    expected[MatsuokaCpg::index(0, h, 1)] = -f / tau;  // extensor
    expected[MatsuokaCpg::index(1, h, 0)] = g_cs * fb.contact[h] / tau_s;
    expected[MatsuokaCpg::index(1, h, 1)] = -g_cs * fb.contact[h] / tau_s;
  }
  for (int j : {kCpgKnee, kCpgAnkle}) {
    expected[MatsuokaCpg::index(1, j, 0)] = g_cs * fb.contact[0] / p.get(std::string("tau_s_") + cpg_joint_name(j), "s");
    expected[MatsuokaCpg::index(1, j, 1)] = -expected[MatsuokaCpg::index(1, j, 0)];
  }
  for (int i = 0; i < N; ++i) EXPECT_NEAR(d1[i] - d0[i], expected[i], 1e-12) << "state index " << i;
  // With the default gains, zero feedback and an all-zero CpgFeedback are the same thing.
  double d2[N];
  cpg_->derivatives(0, s, CpgFeedback{}, d2);
  const CpgFeedback zero{};
  cpg_->derivatives(1.0, s, zero, d0);
  for (int i = 0; i < N; ++i) EXPECT_EQ(d0[i], d2[i]);
}

TEST_F(MatsuokaCpgTest, KeepsOscillatingWithFeedbackSwitchedOn) {
  ParameterSet p = *params_;
  p.set("fb_hip_angle", 0.1, "1/rad");
  p.set("fb_contact_hip", 0.1, "1");
  p.set("fb_contact_stiffness", 0.2, "1");
  const MatsuokaCpg cpg = MatsuokaCpg::from_params(p);
  // (a) Ideal mechanics: the joints follow theta_ref; a foot is loaded while its hip extends.
  double prev[4] = {0, 0, 0, 0};
  bool first = true;
  FeedbackLaw tracking = [&](const double* s) {
    CpgFeedback fb;
    double r[4], k[4];
    cpg.outputs(s, r, k);
    for (int j = 0; j < 4; ++j) fb.theta[j] = r[j];
    for (int h = 0; h < 2; ++h) fb.contact[h] = (!first && r[h] < prev[h]) ? 1.0 : 0.0;
    std::copy(r, r + 4, prev);
    first = false;
    return fb;
  };
  // (b) Standing load on the healthy foot only.
  FeedbackLaw standing = [](const double*) {
    CpgFeedback fb;
    fb.contact[0] = 1.0;
    return fb;
  };
  for (int n = 0; n < 2; ++n) {
    SCOPED_TRACE(n == 0 ? "ideal tracking" : "standing on the healthy foot");
    double s[N];
    cpg.initial_state(s);
    const Trace tr = simulate(cpg, s, 40.0, n == 0 ? tracking : standing);
    const CycleStats c = analyse(tr, 28.0);
    ASSERT_GE(c.periods.size(), 8u);
    for (size_t k = 1; k < c.periods.size(); ++k) EXPECT_NEAR(c.periods[k], c.periods[k - 1], 1e-3 * c.periods[k]);
    EXPECT_GT(c.amplitude[kCpgHip1], 0.5 * stats_->amplitude[kCpgHip1]);
    EXPECT_GT(c.amplitude[kCpgHip2], 0.5 * stats_->amplitude[kCpgHip2]);
    // Symmetric feedback keeps the hips in antiphase; one-sided load may shift them.
    if (n == 0) {
      EXPECT_LT(std::fabs(wrap(c.phase[kCpgHip2] - kPi)), 0.05);
    }
  }
}

#ifdef GAIT_COUNT_ALLOCATIONS
TEST_F(MatsuokaCpgTest, RightHandSideDoesNotAllocate) {
  const double* s = trace_->state.back().data();
  double ds[N], r[4], k[4], tau[4];
  const double theta[4] = {0.1, -0.1, 0.5, 0.0}, rate_[4] = {1, -1, 2, 0};
  CpgFeedback fb;
  fb.contact[0] = 1;
  g_allocations = 0;
  g_counting = true;
  for (int n = 0; n < 100; ++n) {
    cpg_->derivatives(0.0, s, fb, ds);
    cpg_->outputs(s, r, k);
    cpg_->torques(s, theta, rate_, tau);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}
#endif

// ---- parameter errors ------------------------------------------------------------------------

class CpgParameterErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(cpg_yaml());
    std::stringstream ss;
    ss << in.rdbuf();
    text_ = ss.str();
    ASSERT_FALSE(text_.empty());
    dir_ = std::filesystem::temp_directory_path() /
           ("gait_cpg_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The file with the line defining `name` replaced by `line` (removed when empty).
  std::string variant(const std::string& name, const std::string& line) {
    std::istringstream in(text_);
    std::ostringstream out;
    std::string l;
    bool found = false;
    while (std::getline(in, l)) {
      if (l.rfind(name + ":", 0) == 0) {
        found = true;
        if (!line.empty()) out << line << "\n";
      } else {
        out << l << "\n";
      }
    }
    EXPECT_TRUE(found) << name;
    const auto path = dir_ / ("cpg_" + std::to_string(counter_++) + ".yaml");
    std::ofstream(path) << out.str();
    return path.string();
  }
  // Loading `path` throws ParameterError whose message names `name`.
  static void expect_error_naming(const std::string& path, const std::string& name) {
    try {
      MatsuokaCpg::from_file(path);
      ADD_FAILURE() << "no ParameterError for " << name;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }

  std::string text_;
  std::filesystem::path dir_;
  int counter_ = 0;
};

TEST_F(CpgParameterErrors, UnchangedFileLoads) {
  EXPECT_NO_THROW(MatsuokaCpg::from_file(variant("beta", "beta: {value: 2.5, unit: \"1\"}")));
}

TEST_F(CpgParameterErrors, MissingParameterIsNamed) {
  for (const char* name : {"tau_knee", "w_knee_hip1", "wv_ankle_knee", "k_gain_ankle", "damping_hip2",
                           "fb_hip_angle", "claimed_period", "claimed_phase_ankle", "tau_s_hip1", "w_s_hip2_hip1"})
    expect_error_naming(variant(name, ""), name);
}

TEST_F(CpgParameterErrors, MalformedParameterIsNamed) {
  expect_error_naming(variant("tau_knee", "tau_knee: {value: 0.18, unit: ms}"), "tau_knee");
  expect_error_naming(variant("tau_knee", "tau_knee: {value: fast, unit: s}"), "tau_knee");
  expect_error_naming(variant("tau_knee", "tau_knee: {value: -0.18, unit: s}"), "tau_knee");
  expect_error_naming(variant("tau_knee", "tau_knee: 0.18"), "tau_knee");
  expect_error_naming(variant("k_min_knee", "k_min_knee: {value: -5, unit: N*m/rad}"), "k_min_knee");
  expect_error_naming(variant("offset_knee", "offset_knee: {value: 2.0, unit: rad}"), "offset_knee");
  expect_error_naming(variant("damping_ankle", "damping_ankle: {value: 1.5, unit: N*m/rad}"), "damping_ankle");
  // Outside the oscillation window 1 + 1/ratio < a < 1 + beta of the half-centre pair.
  expect_error_naming(variant("mutual_inhibition", "mutual_inhibition: {value: 3.6, unit: \"1\"}"),
                      "mutual_inhibition");
  expect_error_naming(variant("mutual_inhibition_s", "mutual_inhibition_s: {value: 1.5, unit: \"1\"}"),
                      "mutual_inhibition_s");
}

TEST_F(CpgParameterErrors, MissingFile) {
  EXPECT_THROW(MatsuokaCpg::from_file((dir_ / "nonexistent.yaml").string()), ParameterError);
}

// The networks tuned for the coupled walker state their own cycle at the end of their files
// (claimed_*): the same measurement as for cpg.yaml, so the claims stay true when constants change.
class WalkingNetworkClaims : public ::testing::TestWithParam<const char*> {};

TEST_P(WalkingNetworkClaims, SettleOnTheCycleTheirFilesClaim) {
  const MatsuokaCpg cpg = MatsuokaCpg::from_file(default_params_dir() + "/" + GetParam());
  double s[N];
  cpg.initial_state(s);
  const CycleStats c = analyse(simulate(cpg, s, 40.0), 28.0);
  const CpgClaims& claim = cpg.claims();
  ASSERT_GE(c.periods.size(), 8u) << "no sustained oscillation";
  std::printf("%s: period %.4f; lags %.3f %.3f %.3f; amplitudes %.4f %.4f %.4f %.4f; midranges %.3f %.3f %.3f %.3f; "
              "stiffness phases %.3f %.3f %.3f %.3f; stiffness peaks %.1f %.1f %.1f %.1f\n",
              GetParam(), c.period, c.phase[1], c.phase[2], c.phase[3], c.amplitude[0], c.amplitude[1], c.amplitude[2],
              c.amplitude[3], c.midrange[0], c.midrange[1], c.midrange[2], c.midrange[3], c.stiffness_phase[0],
              c.stiffness_phase[1], c.stiffness_phase[2], c.stiffness_phase[3], c.k_max[0], c.k_max[1], c.k_max[2],
              c.k_max[3]);
  EXPECT_NEAR(c.period, claim.period, 0.02 * claim.period);
  for (int j = 1; j < 4; ++j)
    EXPECT_LT(std::fabs(wrap(c.phase[j] - claim.phase[j])), 0.05) << cpg_joint_name(j);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(c.amplitude[j], claim.amplitude[j], 0.02 * claim.amplitude[j]) << cpg_joint_name(j);
    EXPECT_NEAR(c.midrange[j], claim.midrange[j], 0.01) << cpg_joint_name(j);
    EXPECT_LT(std::fabs(wrap(c.stiffness_phase[j] - claim.stiffness_phase[j])), 0.05) << cpg_joint_name(j);
    EXPECT_NEAR(c.k_max[j], claim.stiffness_peak[j], 0.02 * claim.stiffness_peak[j]) << cpg_joint_name(j);
  }
}

INSTANTIATE_TEST_SUITE_P(CoupledModel, WalkingNetworkClaims, ::testing::Values("cpg_walk.yaml", "cpg_human.yaml"));

}  // namespace
}  // namespace gait
