// Physics checks of the generated kernels (build/generated, library gait_generated):
//   (a) the double pendulum against its closed-form textbook M, h, N;
//   (b) for every generated model: M symmetric positive definite, h against the Christoffel form
//       computed from finite differences of M, N against the gradient of the potential energy,
//       T = qd' M qd / 2, Phi against finite differences of xi, dPhi/dt qd against the directional
//       derivative of Phi qd, point velocities against J qd and finite differences of positions,
//       force and joint gradients against finite differences, and the fused dynamics_terms kernel
//       bit-for-bit against the separate kernels;
//   (c) the four-bar checks of MODEL.md ("Prosthetic knee geometry"): closure at a2 = a22 = 0,
//       |B - D|, TABLE 1 link lengths, and the hyperextension limit of the knee;
//   (d) the parameter-folded kernels (gait_generated_folded) against the parametrised ones.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "coupled.hpp"
#include "coupled_folded.hpp"
#include "double_pendulum.hpp"
#include "model_descriptor.hpp"
#include "prosthesis.hpp"
#include "prosthesis_folded.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "trig_batch.hpp"

namespace {

using gait_generated::ModelDescriptor;
using Vec = std::vector<double>;

double max_abs(const Vec& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// Norm-wise relative comparison: max |a - b| <= rtol * max(max |b|, floor).
::testing::AssertionResult close(const Vec& a, const Vec& b, double rtol, double floor = 0) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "size " << a.size() << " vs " << b.size();
  const double scale = std::max(max_abs(b), floor);
  double worst = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::abs(a[i] - b[i]) > worst) worst = std::abs(a[i] - b[i]), at = i;
  if (worst <= rtol * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "entry " << at << ": " << a[at] << " vs " << b[at] << ", |diff| " << worst
                                       << " > " << rtol << " * " << scale;
}

// Every kernel's output at one state.
struct Eval {
  Vec M, h, N, xi, Phi, cbias, r, v, J, l, dl, theta, G;
  double T = 0, V = 0;
};

Vec buffer(int size) { return Vec(static_cast<std::size_t>(std::max(size, 1)), 0.0); }
void trim(Vec& v, int size) { v.resize(static_cast<std::size_t>(size)); }

Eval evaluate(const ModelDescriptor& d, const Vec& q, const Vec& qd, const Vec& p) {
  const int n = d.n_coords, nc = d.n_constraints, np = d.n_points, nf = d.n_forces, nj = d.n_joints;
  Eval e;
  e.M = buffer(n * n), e.h = buffer(n), e.N = buffer(n), e.xi = buffer(nc), e.Phi = buffer(nc * n);
  e.cbias = buffer(nc), e.r = buffer(2 * np), e.v = buffer(2 * np), e.J = buffer(2 * np * n);
  e.l = buffer(nf), e.dl = buffer(nf * n), e.theta = buffer(nj), e.G = buffer(nj * n);
  d.mass_matrix(q.data(), p.data(), e.M.data());
  d.bias_forces(q.data(), qd.data(), p.data(), e.h.data());
  d.gravity_forces(q.data(), p.data(), e.N.data());
  d.constraint_residual(q.data(), p.data(), e.xi.data());
  d.constraint_jacobian(q.data(), p.data(), e.Phi.data());
  d.constraint_bias(q.data(), qd.data(), p.data(), e.cbias.data());
  d.point_positions(q.data(), p.data(), e.r.data());
  d.point_velocities(q.data(), qd.data(), p.data(), e.v.data());
  d.point_jacobians(q.data(), p.data(), e.J.data());
  d.force_lengths(q.data(), p.data(), e.l.data());
  d.force_gradients(q.data(), p.data(), e.dl.data());
  d.joint_angles(q.data(), p.data(), e.theta.data());
  d.joint_gradients(q.data(), p.data(), e.G.data());
  d.energies(q.data(), qd.data(), p.data(), &e.T, &e.V);
  trim(e.M, n * n), trim(e.h, n), trim(e.N, n), trim(e.xi, nc), trim(e.Phi, nc * n), trim(e.cbias, nc);
  trim(e.r, 2 * np), trim(e.v, 2 * np), trim(e.J, 2 * np * n), trim(e.l, nf), trim(e.dl, nf * n);
  trim(e.theta, nj), trim(e.G, nj * n);
  return e;
}

Vec defaults(const ModelDescriptor& d) { return Vec(d.param_defaults, d.param_defaults + d.n_params); }

bool is_position(const char* name) { return std::string(name) == "x" || std::string(name) == "y"; }

// Random state: angles uniform in [-pi, pi], positions in [-1, 1] m, rates in [-2, 2].
struct StateSampler {
  std::mt19937_64 rng{20240611};
  void sample(const ModelDescriptor& d, Vec& q, Vec& qd) {
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), pos(-1.0, 1.0), rate(-2.0, 2.0);
    q.resize(d.n_coords), qd.resize(d.n_coords);
    for (int i = 0; i < d.n_coords; ++i) {
      q[i] = is_position(d.coord_names[i]) ? pos(rng) : angle(rng);
      qd[i] = rate(rng);
    }
  }
};

// Central finite-difference derivative of a vector-valued function of q along direction dir.
template <class F>
Vec directional(F&& f, const Vec& q, const Vec& dir, double step = 1e-5) {
  Vec qp = q, qm = q;
  for (std::size_t i = 0; i < q.size(); ++i) qp[i] += step * dir[i], qm[i] -= step * dir[i];
  const Vec fp = f(qp), fm = f(qm);
  Vec out(fp.size());
  for (std::size_t i = 0; i < fp.size(); ++i) out[i] = (fp[i] - fm[i]) / (2 * step);
  return out;
}

Vec unit(int n, int k) {
  Vec e(n, 0.0);
  e[k] = 1;
  return e;
}

// Finite-difference Jacobian (rows m, columns n, row-major) of f at q.
template <class F>
Vec fd_jacobian(F&& f, const Vec& q) {
  const int n = static_cast<int>(q.size());
  std::vector<Vec> cols;
  for (int k = 0; k < n; ++k) cols.push_back(directional(f, q, unit(n, k)));
  const std::size_t m = cols.empty() ? 0 : cols[0].size();
  Vec out(m * n);
  for (std::size_t i = 0; i < m; ++i)
    for (int k = 0; k < n; ++k) out[i * n + k] = cols[k][i];
  return out;
}

// ------------------------------------------------------------------------------------------------
// (a) double pendulum against the closed form: uniform rods, centres at l/2, inertias I1, I2 about
// the centres, angles from the downward vertical.
// The kernels' batched sine and cosine (trig_batch.hpp) against libm: random angles in the
// range of a gait and far beyond, the exact quadrant boundaries, and the arguments that must take
// libm's path (huge, infinite, NaN).
TEST(TrigBatch, AgreesWithLibmToTheLastBitsOverAnyAngle) {
  std::mt19937 rng(11);
  double worst = 0;
  for (const double range : {4.0, 50.0, 1000.0, 9e4}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int trial = 0; trial < 20000; ++trial) {
      double x[7], s[7], c[7];
      for (double& v : x) v = u(rng);
      gait_generated::sincos_batch<7>(x, s, c);
      for (int i = 0; i < 7; ++i) {
        // Cody-Waite with a 3-part pi/2 keeps the reduction error near ulp(k pi/2) * 2^-33.
        const double tol = 2.3e-16 + 1e-20 * std::abs(x[i]);
        worst = std::max({worst, std::abs(s[i] - std::sin(x[i])), std::abs(c[i] - std::cos(x[i]))});
        ASSERT_NEAR(s[i], std::sin(x[i]), tol) << "sin " << x[i];
        ASSERT_NEAR(c[i], std::cos(x[i]), tol) << "cos " << x[i];
      }
    }
  }
  std::printf("largest difference from libm: %.3g\n", worst);
  // Multiples of pi/4 sit on the boundaries between the quadrant branches.
  for (int k = -16; k <= 16; ++k) {
    double x[1] = {k * M_PI / 4}, s[1], c[1];
    gait_generated::sincos_batch<1>(x, s, c);
    EXPECT_NEAR(s[0], std::sin(x[0]), 2.3e-16) << k;
    EXPECT_NEAR(c[0], std::cos(x[0]), 2.3e-16) << k;
  }
  // One argument outside the polynomial's range sends the whole batch to libm, exactly.
  double x[3] = {0.3, 1e7, -2.0}, s[3], c[3];
  gait_generated::sincos_batch<3>(x, s, c);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s[i], std::sin(x[i])) << x[i];
    EXPECT_EQ(c[i], std::cos(x[i])) << x[i];
  }
  double bad[2] = {std::nan(""), INFINITY}, sb[2], cb[2];
  gait_generated::sincos_batch<2>(bad, sb, cb);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(std::isnan(sb[i]) && std::isnan(cb[i])) << i;
}

TEST(DoublePendulum, MatchesClosedFormMassMatrixBiasAndGravity) {
  namespace dp = gait_generated::double_pendulum;
  ASSERT_EQ(dp::n_coords, 2);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3.0, 3.0), scale(0.5, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    Vec p(dp::descriptor.param_defaults, dp::descriptor.param_defaults + dp::n_params);
    for (double& v : p) v *= scale(rng);  // the parameters are runtime inputs: vary them too
    const double g = p[dp::param::g], l1 = p[dp::param::l1], l2 = p[dp::param::l2], m1 = p[dp::param::m1],
                 m2 = p[dp::param::m2], I1 = p[dp::param::I1], I2 = p[dp::param::I2];
    const Vec q = {angle(rng), angle(rng)}, qd = {rate(rng), rate(rng)};
    const double t1 = q[dp::coord::th1], t2 = q[dp::coord::th2];
    const double w1 = qd[dp::coord::th1], w2 = qd[dp::coord::th2];
    const double k = m2 * l1 * l2 / 2;
    Vec M_ref(4), h_ref(2), N_ref(2);
    M_ref[0] = m1 * l1 * l1 / 4 + I1 + m2 * l1 * l1;
    M_ref[1] = M_ref[2] = k * std::cos(t1 - t2);
    M_ref[3] = m2 * l2 * l2 / 4 + I2;
    h_ref[0] = k * std::sin(t1 - t2) * w2 * w2;
    h_ref[1] = -k * std::sin(t1 - t2) * w1 * w1;
    N_ref[0] = (m1 * l1 / 2 + m2 * l1) * g * std::sin(t1);
    N_ref[1] = m2 * g * l2 / 2 * std::sin(t2);
    Vec M(4), h(2), N(2);
    dp::mass_matrix(q.data(), p.data(), M.data());
    dp::bias_forces(q.data(), qd.data(), p.data(), h.data());
    dp::gravity_forces(q.data(), p.data(), N.data());
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(M[i], M_ref[i], 1e-12 * std::max(std::abs(M_ref[i]), max_abs(M_ref))) << i;
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(h[i], h_ref[i], 1e-12 * std::max(std::abs(h_ref[i]), max_abs(h_ref))) << i;
      EXPECT_NEAR(N[i], N_ref[i], 1e-12 * std::max(std::abs(N_ref[i]), max_abs(N_ref))) << i;
    }
    // Energies and the tip position, for good measure.
    double T = 0, V = 0;
    dp::energies(q.data(), qd.data(), p.data(), &T, &V);
    const double T_ref = 0.5 * (M_ref[0] * w1 * w1 + 2 * M_ref[1] * w1 * w2 + M_ref[3] * w2 * w2);
    const double V_ref = -g * (m1 * l1 / 2 * std::cos(t1) + m2 * (l1 * std::cos(t1) + l2 / 2 * std::cos(t2)));
    EXPECT_NEAR(T, T_ref, 1e-12 * std::abs(T_ref));
    EXPECT_NEAR(V, V_ref, 1e-12 * std::max(std::abs(V_ref), g * (m1 + m2) * (l1 + l2)));
    Vec r(2 * dp::n_points);
    dp::point_positions(q.data(), p.data(), r.data());
    EXPECT_NEAR(r[2 * dp::point::tip], l1 * std::sin(t1) + l2 * std::sin(t2), 1e-13);
    EXPECT_NEAR(r[2 * dp::point::tip + 1], -l1 * std::cos(t1) - l2 * std::cos(t2), 1e-13);
  }
}

// ------------------------------------------------------------------------------------------------
// (b) every model: the built-in ones, then a description compiled and loaded at run time
// (tests/models/single_axis_with_strap.yaml: a new point pair and force element; its cache is the
// build tree's, shared with test_model_loading).
const char* const kLoadedModels[] = {"single_axis_with_strap"};
constexpr int kNumberLoaded = 1;

const ModelDescriptor& model_at(int i) {
  if (i < gait_generated::n_models) return *gait_generated::all_models[i];
  gait::set_model_cache_dir(std::string(GAIT_BINARY_DIR) + "/model_cache");
  return gait::load_model_description(std::string(GAIT_SOURCE_DIR) + "/tests/models/" + kLoadedModels[i - gait_generated::n_models] + ".yaml");
}

class EveryModel : public ::testing::TestWithParam<int> {
 protected:
  const ModelDescriptor& d() const { return model_at(GetParam()); }
};

// (Named without loading: the names are listed when the tests are discovered, at build time.)
std::string model_name(const ::testing::TestParamInfo<int>& info) {
  return info.param < gait_generated::n_models ? std::string(gait_generated::all_models[info.param]->name)
                                               : std::string("loaded_") + kLoadedModels[info.param - gait_generated::n_models];
}

TEST_P(EveryModel, MassMatrixIsSymmetricPositiveDefinite) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords;
  const Vec p = defaults(m);
  StateSampler s;
  Vec q, qd, M(n * n);
  for (int trial = 0; trial < 1000; ++trial) {
    s.sample(m, q, qd);
    m.mass_matrix(q.data(), p.data(), M.data());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j) ASSERT_EQ(M[i * n + j], M[j * n + i]) << "M(" << i << "," << j << ") trial " << trial;
    const Eigen::Map<const Eigen::MatrixXd> Mm(M.data(), n, n);
    const Eigen::LLT<Eigen::MatrixXd> llt(Mm);
    ASSERT_EQ(llt.info(), Eigen::Success) << "not positive definite at trial " << trial;
    // And not just barely: every diagonal entry of the Cholesky factor is clearly positive.
    ASSERT_GT(llt.matrixLLT().diagonal().minCoeff(), 1e-6) << "trial " << trial;
  }
}

TEST_P(EveryModel, BiasForcesEqualChristoffelFormFromFiniteDifferencesOfM) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords;
  const Vec p = defaults(m);
  auto mass = [&](const Vec& q) {
    Vec M(n * n);
    m.mass_matrix(q.data(), p.data(), M.data());
    return M;
  };
  StateSampler s;
  Vec q, qd, h(n);
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    m.bias_forces(q.data(), qd.data(), p.data(), h.data());
    std::vector<Vec> dM;  // dM/dq_k
    for (int k = 0; k < n; ++k) dM.push_back(directional(mass, q, unit(n, k)));
    // h_i = sum_jk dM_ij/dq_k qd_k qd_j - 1/2 sum_jl dM_jl/dq_i qd_j qd_l
    Vec ref(n, 0.0);
    double scale = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) ref[i] += dM[k][i * n + j] * qd[k] * qd[j];
      for (int j = 0; j < n; ++j)
        for (int l = 0; l < n; ++l) ref[i] -= 0.5 * dM[i][j * n + l] * qd[j] * qd[l];
    }
    for (const Vec& dk : dM) scale = std::max(scale, max_abs(dk));
    double qd2 = 0;
    for (double w : qd) qd2 += w * w;
    // Relative to the size of the Christoffel terms, |dM/dq| |qd|^2 (h itself can cancel to ~0).
    ASSERT_TRUE(close(h, ref, 1e-6, scale * qd2)) << "trial " << trial;
  }
}

TEST_P(EveryModel, GravityForcesAreTheGradientOfThePotentialEnergy) {
  const ModelDescriptor& m = d();
  const Vec p = defaults(m);
  const Vec zero(m.n_coords, 0.0);
  auto potential = [&](const Vec& q) {
    double T = 0, V = 0;
    m.energies(q.data(), zero.data(), p.data(), &T, &V);
    return Vec{V};
  };
  StateSampler s;
  Vec q, qd, N(m.n_coords);
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    m.gravity_forces(q.data(), p.data(), N.data());
    ASSERT_TRUE(close(N, fd_jacobian(potential, q), 1e-6)) << "trial " << trial;
  }
}

TEST_P(EveryModel, KineticEnergyIsHalfQdMQd) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords;
  const Vec p = defaults(m);
  StateSampler s;
  Vec q, qd, M(n * n);
  for (int trial = 0; trial < 1000; ++trial) {
    s.sample(m, q, qd);
    m.mass_matrix(q.data(), p.data(), M.data());
    double T = 0, V = 0, ref = 0;
    m.energies(q.data(), qd.data(), p.data(), &T, &V);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) ref += 0.5 * qd[i] * M[i * n + j] * qd[j];
    ASSERT_NEAR(T, ref, 1e-12 * std::abs(ref)) << "trial " << trial;
  }
}

TEST_P(EveryModel, ConstraintJacobianAndBiasMatchFiniteDifferences) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords, nc = m.n_constraints;
  if (nc == 0) GTEST_SKIP() << m.name << " has no constraints";
  const Vec p = defaults(m);
  auto residual = [&](const Vec& q) {
    Vec xi(nc);
    m.constraint_residual(q.data(), p.data(), xi.data());
    return xi;
  };
  StateSampler s;
  Vec q, qd, Phi(nc * n), cbias(nc);
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    m.constraint_jacobian(q.data(), p.data(), Phi.data());
    m.constraint_bias(q.data(), qd.data(), p.data(), cbias.data());
    ASSERT_TRUE(close(Phi, fd_jacobian(residual, q), 1e-6)) << "Phi, trial " << trial;
    // dPhi/dt qd = d(Phi(q) qd)/dq . qd with qd held fixed.
    auto phi_qd = [&](const Vec& qq) {
      Vec P(nc * n), out(nc, 0.0);
      m.constraint_jacobian(qq.data(), p.data(), P.data());
      for (int i = 0; i < nc; ++i)
        for (int k = 0; k < n; ++k) out[i] += P[i * n + k] * qd[k];
      return out;
    };
    ASSERT_TRUE(close(cbias, directional(phi_qd, q, qd), 1e-6, max_abs(Phi) * max_abs(qd) * max_abs(qd)))
        << "dPhi/dt qd, trial " << trial;
  }
}

TEST_P(EveryModel, PointVelocitiesEqualJacobianTimesRatesAndFiniteDifferences) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords, np = m.n_points;
  const Vec p = defaults(m);
  auto positions = [&](const Vec& q) {
    Vec r(2 * np);
    m.point_positions(q.data(), p.data(), r.data());
    return r;
  };
  StateSampler s;
  Vec q, qd, v(2 * np), J(2 * np * n);
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    m.point_velocities(q.data(), qd.data(), p.data(), v.data());
    m.point_jacobians(q.data(), p.data(), J.data());
    Vec Jqd(2 * np, 0.0);
    for (int i = 0; i < 2 * np; ++i)
      for (int k = 0; k < n; ++k) Jqd[i] += J[i * n + k] * qd[k];
    ASSERT_TRUE(close(v, Jqd, 1e-12, 1.0)) << "v vs J qd, trial " << trial;
    ASSERT_TRUE(close(v, directional(positions, q, qd), 1e-6, 1.0)) << "v vs d r/dt, trial " << trial;
    ASSERT_TRUE(close(J, fd_jacobian(positions, q), 1e-6, 1.0)) << "J vs d r/dq, trial " << trial;
  }
}

TEST_P(EveryModel, ForceAndJointGradientsMatchFiniteDifferences) {
  const ModelDescriptor& m = d();
  const int n = m.n_coords, nf = m.n_forces, nj = m.n_joints;
  const Vec p = defaults(m);
  auto lengths = [&](const Vec& q) {
    Vec l(nf);
    m.force_lengths(q.data(), p.data(), l.data());
    return l;
  };
  auto angles = [&](const Vec& q) {
    Vec t(nj);
    m.joint_angles(q.data(), p.data(), t.data());
    return t;
  };
  StateSampler s;
  Vec q, qd, dl(nf * n), G(nj * n);
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    if (nf > 0) {
      m.force_gradients(q.data(), p.data(), dl.data());
      ASSERT_TRUE(close(dl, fd_jacobian(lengths, q), 1e-6, 0.01)) << "dl/dq, trial " << trial;
    }
    if (nj > 0) {
      m.joint_gradients(q.data(), p.data(), G.data());
      ASSERT_TRUE(close(G, fd_jacobian(angles, q), 1e-6, 1.0)) << "joint gradients, trial " << trial;
    }
  }
}

TEST_P(EveryModel, EquationsOfMotionKernelEqualsTheSeparateKernelsExactly) {
  const ModelDescriptor& m = d();
  const Vec p = defaults(m);
  StateSampler s;
  Vec q, qd;
  const int n = m.n_coords;
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    const Eval e = evaluate(m, q, qd, p);
    Vec M = buffer(n * n), h = buffer(n), N = buffer(n);
    m.equations_of_motion(q.data(), qd.data(), p.data(), M.data(), h.data(), N.data());
    trim(M, n * n), trim(h, n), trim(N, n);
    ASSERT_EQ(M, e.M) << "trial " << trial;
    ASSERT_EQ(h, e.h) << "trial " << trial;
    ASSERT_EQ(N, e.N) << "trial " << trial;
  }
}

TEST_P(EveryModel, FusedDynamicsTermsEqualTheSeparateKernelsExactly) {
  const ModelDescriptor& m = d();
  const Vec p = defaults(m);
  StateSampler s;
  Vec q, qd;
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    const Eval e = evaluate(m, q, qd, p);
    Eval f;
    const int n = m.n_coords, nc = m.n_constraints, np = m.n_points, nf = m.n_forces, nj = m.n_joints;
    f.M = buffer(n * n), f.h = buffer(n), f.N = buffer(n), f.xi = buffer(nc), f.Phi = buffer(nc * n);
    f.cbias = buffer(nc), f.r = buffer(2 * np), f.v = buffer(2 * np), f.J = buffer(2 * np * n);
    f.l = buffer(nf), f.dl = buffer(nf * n), f.theta = buffer(nj), f.G = buffer(nj * n);
    m.dynamics_terms(q.data(), qd.data(), p.data(), f.M.data(), f.h.data(), f.N.data(), f.xi.data(), f.Phi.data(),
                     f.cbias.data(), f.r.data(), f.v.data(), f.J.data(), f.l.data(), f.dl.data(), f.theta.data(),
                     f.G.data());
    trim(f.M, n * n), trim(f.h, n), trim(f.N, n), trim(f.xi, nc), trim(f.Phi, nc * n), trim(f.cbias, nc);
    trim(f.r, 2 * np), trim(f.v, 2 * np), trim(f.J, 2 * np * n), trim(f.l, nf), trim(f.dl, nf * n);
    trim(f.theta, nj), trim(f.G, nj * n);
    ASSERT_EQ(f.M, e.M) << "trial " << trial;
    ASSERT_EQ(f.h, e.h) << "trial " << trial;
    ASSERT_EQ(f.N, e.N) << "trial " << trial;
    ASSERT_EQ(f.Phi, e.Phi) << "trial " << trial;
    ASSERT_EQ(f.cbias, e.cbias) << "trial " << trial;
    ASSERT_EQ(f.r, e.r) << "trial " << trial;
    ASSERT_EQ(f.v, e.v) << "trial " << trial;
    ASSERT_EQ(f.l, e.l) << "trial " << trial;
    ASSERT_EQ(f.dl, e.dl) << "trial " << trial;
    ASSERT_EQ(f.xi, e.xi) << "trial " << trial;
    ASSERT_EQ(f.J, e.J) << "trial " << trial;
    ASSERT_EQ(f.theta, e.theta) << "trial " << trial;
    ASSERT_EQ(f.G, e.G) << "trial " << trial;
  }
}

// rhs_terms (what a right-hand side calls) is dynamics_terms with the points cut to the foot's
// ground-contact points: every output the same double, the points in foot_points order.
TEST_P(EveryModel, RhsTermsEqualDynamicsTermsAtTheFootPointsExactly) {
  const ModelDescriptor& m = d();
  const Vec p = defaults(m);
  StateSampler s;
  Vec q, qd;
  const int n = m.n_coords, nc = m.n_constraints, nfoot = m.n_foot_points, nf = m.n_forces, nj = m.n_joints;
  std::vector<int> foot;
  for (int c = 0; c < nfoot; ++c) {
    const char* const* end = m.point_names + m.n_points;
    const char* const* it = std::find_if(m.point_names, end, [&](const char* name) { return std::string(name) == m.foot_points[c]; });
    ASSERT_NE(it, end) << m.foot_points[c];
    foot.push_back(static_cast<int>(it - m.point_names));
  }
  for (int trial = 0; trial < 200; ++trial) {
    s.sample(m, q, qd);
    const Eval e = evaluate(m, q, qd, p);
    Eval f;
    f.M = buffer(n * n), f.h = buffer(n), f.N = buffer(n), f.xi = buffer(nc), f.Phi = buffer(nc * n);
    f.cbias = buffer(nc), f.r = buffer(2 * nfoot), f.v = buffer(2 * nfoot), f.J = buffer(2 * nfoot * n);
    f.l = buffer(nf), f.dl = buffer(nf * n), f.theta = buffer(nj), f.G = buffer(nj * n);
    m.rhs_terms(q.data(), qd.data(), p.data(), f.M.data(), f.h.data(), f.N.data(), f.xi.data(), f.Phi.data(),
                f.cbias.data(), f.r.data(), f.v.data(), f.J.data(), f.l.data(), f.dl.data(), f.theta.data(), f.G.data());
    trim(f.M, n * n), trim(f.h, n), trim(f.N, n), trim(f.xi, nc), trim(f.Phi, nc * n), trim(f.cbias, nc);
    trim(f.l, nf), trim(f.dl, nf * n), trim(f.theta, nj), trim(f.G, nj * n);
    ASSERT_EQ(f.M, e.M) << "trial " << trial;
    ASSERT_EQ(f.h, e.h) << "trial " << trial;
    ASSERT_EQ(f.N, e.N) << "trial " << trial;
    ASSERT_EQ(f.xi, e.xi) << "trial " << trial;
    ASSERT_EQ(f.Phi, e.Phi) << "trial " << trial;
    ASSERT_EQ(f.cbias, e.cbias) << "trial " << trial;
    ASSERT_EQ(f.l, e.l) << "trial " << trial;
    ASSERT_EQ(f.dl, e.dl) << "trial " << trial;
    ASSERT_EQ(f.theta, e.theta) << "trial " << trial;
    ASSERT_EQ(f.G, e.G) << "trial " << trial;
    for (int c = 0; c < nfoot; ++c)
      for (int dim = 0; dim < 2; ++dim) {
        const int row = 2 * foot[c] + dim, contact_row = 2 * c + dim;
        ASSERT_EQ(f.r[contact_row], e.r[row]) << m.foot_points[c] << " trial " << trial;
        ASSERT_EQ(f.v[contact_row], e.v[row]) << m.foot_points[c] << " trial " << trial;
        for (int i = 0; i < n; ++i) ASSERT_EQ(f.J[contact_row * n + i], e.J[row * n + i]) << m.foot_points[c];
      }
  }
}

TEST_P(EveryModel, DescriptorIsConsistentAndFindable) {
  const ModelDescriptor& m = d();
  if (GetParam() < gait_generated::n_models) {  // built in
    EXPECT_EQ(gait_generated::find_model(m.name), &m);
  }
  EXPECT_FALSE(m.parameters_folded);
  for (int i = 0; i < m.n_params; ++i) EXPECT_TRUE(std::isfinite(m.param_defaults[i])) << m.param_names[i];
}

INSTANTIATE_TEST_SUITE_P(Generated, EveryModel, ::testing::Range(0, gait_generated::n_models + kNumberLoaded), model_name);

TEST(Registry, HoldsTheModelsOfModelMdWithTheirCoordinates) {
  EXPECT_GE(gait_generated::n_models, 4);
  EXPECT_EQ(gait_generated::find_model("no_such_model"), nullptr);
  for (const char* name : {"double_pendulum", "healthy", "prosthesis", "coupled"})
    EXPECT_NE(gait_generated::find_model(name), nullptr) << name;
  const auto* c = gait_generated::find_model("coupled");
  ASSERT_NE(c, nullptr);
  const char* expected[] = {"x", "y", "a1", "a2", "a11", "b1", "a22", "thA", "thB", "b2"};
  ASSERT_EQ(c->n_coords, 10);
  for (int i = 0; i < 10; ++i) EXPECT_STREQ(c->coord_names[i], expected[i]);
}

// ------------------------------------------------------------------------------------------------
// (c) the four-bar knee (MODEL.md "Prosthetic knee geometry").
namespace pr = gait_generated::prosthesis;

struct FourBar {
  Vec p = Vec(pr::descriptor.param_defaults, pr::descriptor.param_defaults + pr::n_params);
  Vec q = Vec(pr::n_coords, 0.0);

  void residual(const Vec& qq, Eigen::Vector2d& xi, Eigen::Matrix2d& J) const {
    double r[pr::n_constraints], Phi[pr::n_constraints * pr::n_coords];
    pr::constraint_residual(qq.data(), p.data(), r);
    pr::constraint_jacobian(qq.data(), p.data(), Phi);
    xi << r[0], r[1];
    J << Phi[pr::coord::thA], Phi[pr::coord::thB], Phi[pr::n_coords + pr::coord::thA],
        Phi[pr::n_coords + pr::coord::thB];
  }
  double det(const Vec& qq) const {
    Eigen::Vector2d xi;
    Eigen::Matrix2d J;
    residual(qq, xi, J);
    return J.determinant();
  }
  // Newton on the closure xi(thA, thB) = 0 at the current a2, a22 (2x2, Phi columns thA, thB).
  bool close_loop(int max_iter = 50) {
    for (int it = 0; it < max_iter; ++it) {
      Eigen::Vector2d xi;
      Eigen::Matrix2d J;
      residual(q, xi, J);
      if (xi.norm() < 1e-15) return true;
      const Eigen::Vector2d step = J.fullPivLu().solve(-xi);
      if (!step.allFinite()) return false;
      q[pr::coord::thA] += step[0];
      q[pr::coord::thB] += step[1];
      if (step.norm() < 1e-15) break;
    }
    Eigen::Vector2d xi;
    Eigen::Matrix2d J;
    residual(q, xi, J);
    return xi.norm() < 1e-13;
  }
  Eigen::Vector2d point(int k) const {
    double r[2 * pr::n_points];
    pr::point_positions(q.data(), p.data(), r);
    return {r[2 * k], r[2 * k + 1]};
  }
};

TEST(FourBar, ClosesAtStraightKneeWithTheAnglesAndLengthsOfModelMd) {
  FourBar fb;
  fb.q[pr::coord::thA] = 0.0;
  fb.q[pr::coord::thB] = -0.2;
  ASSERT_TRUE(fb.close_loop());
  EXPECT_NEAR(fb.q[pr::coord::thA], 0.011740, 1e-5);
  EXPECT_NEAR(fb.q[pr::coord::thB], -0.205124, 1e-5);
  // The working branch: D below A.
  EXPECT_LT(fb.point(pr::point::D).y(), fb.point(pr::point::A).y());

  double l[pr::n_forces];
  pr::force_lengths(fb.q.data(), fb.p.data(), l);
  EXPECT_NEAR(l[pr::force::hydraulic_cylinder] * 1e3, 168.770, 1e-3);  // mm
  EXPECT_NEAR((fb.point(pr::point::B) - fb.point(pr::point::D)).norm(), l[pr::force::hydraulic_cylinder], 1e-15);
  EXPECT_LT(l[pr::force::hydraulic_cylinder], 0.16879);  // just under l0
  std::printf("four-bar at a2 = a22 = 0: thA = %.7f rad, thB = %.7f rad, |B - D| = %.4f mm\n", fb.q[pr::coord::thA],
              fb.q[pr::coord::thB], l[pr::force::hydraulic_cylinder] * 1e3);

  // TABLE 1 piece lengths from the point positions (mm).
  const auto A = fb.point(pr::point::A), B = fb.point(pr::point::B), D = fb.point(pr::point::D);
  const auto Cb = fb.point(pr::point::C_via_B), Cd = fb.point(pr::point::C_via_D);
  EXPECT_NEAR((Cb - Cd).norm(), 0.0, 1e-13);
  EXPECT_NEAR((B - A).norm() * 1e3, 22.5, 1e-9);
  EXPECT_NEAR((D - A).norm() * 1e3, 167.0, 1e-9);
  EXPECT_NEAR((Cb - B).norm() * 1e3, 78.0, 1e-9);
  EXPECT_NEAR((Cd - D).norm() * 1e3, 99.2, 1e-9);
  // B lies behind A with the thigh vertical (gamma1 = 90 deg), C behind and above D.
  EXPECT_LT(B.x(), A.x());
  EXPECT_LT(Cd.x(), D.x());
  EXPECT_GT(Cd.y(), D.y());
  // The angle at A between AB and AD is theta1 = pi/2 - a2 + thA (a2 = 0 here).
  const Eigen::Vector2d ab = B - A, ad = D - A;
  EXPECT_NEAR(std::acos(ab.dot(ad) / (ab.norm() * ad.norm())), M_PI / 2 + fb.q[pr::coord::thA], 1e-12);
}

TEST(FourBar, WithThetaAZeroTheDistanceBCIs78434Micrometres) {
  FourBar fb;  // a2 = a22 = thA = 0: D is fixed, so is C (via D); |B - C| is what link BC would need
  const Eigen::Vector2d B = fb.point(pr::point::B), C = fb.point(pr::point::C_via_D);
  EXPECT_NEAR((B - C).norm() * 1e3, 78.434, 1e-3);
}

// On the working branch the knee (a2 - a22) hyperextends at most 0.1556 rad: following the
// closure in a22 (knee angle negative), the 2x2 Jacobian wrt (thA, thB) becomes singular there.
TEST(FourBar, KneeHyperextendsAtMost0p1556RadBeforeTheLinkageLocks) {
  FourBar fb;
  fb.q[pr::coord::thB] = -0.2;
  ASSERT_TRUE(fb.close_loop());
  const double det0 = fb.det(fb.q);
  ASSERT_NE(det0, 0.0);
  // Continuation towards hyperextension until the closure stops solving or det changes sign.
  const double step = 1e-3;
  Vec last = fb.q;
  bool stopped = false;
  for (int k = 1; k <= 1000; ++k) {
    FourBar trial = fb;
    trial.q = last;
    trial.q[pr::coord::a22] = k * step;
    if (!trial.close_loop() || std::abs(trial.q[pr::coord::thA] - last[pr::coord::thA]) > 0.2 ||
        trial.det(trial.q) * det0 <= 0) {
      stopped = true;
      break;
    }
    last = trial.q;
  }
  ASSERT_TRUE(stopped) << "the linkage never locked up to a hyperextension of 1 rad";
  // Locate the fold exactly: Newton on (a22, thA, thB) with xi = 0 and det = 0.
  Vec z = last;
  for (int it = 0; it < 50; ++it) {
    double r[2], Phi[2 * pr::n_coords];
    pr::constraint_residual(z.data(), fb.p.data(), r);
    pr::constraint_jacobian(z.data(), fb.p.data(), Phi);
    const double dt = fb.det(z);
    const int vars[3] = {pr::coord::a22, pr::coord::thA, pr::coord::thB};
    Eigen::Matrix3d J;
    for (int c = 0; c < 3; ++c) {
      J(0, c) = Phi[vars[c]];
      J(1, c) = Phi[pr::n_coords + vars[c]];
      Vec zp = z, zm = z;
      zp[vars[c]] += 1e-6, zm[vars[c]] -= 1e-6;
      J(2, c) = (fb.det(zp) - fb.det(zm)) / 2e-6;
    }
    const Eigen::Vector3d dz = J.fullPivLu().solve(-Eigen::Vector3d(r[0], r[1], dt));
    for (int c = 0; c < 3; ++c) z[vars[c]] += dz[c];
    if (dz.norm() < 1e-14) break;
  }
  double r[2];
  pr::constraint_residual(z.data(), fb.p.data(), r);
  EXPECT_LT(std::hypot(r[0], r[1]), 1e-12);
  EXPECT_NEAR(fb.det(z), 0.0, 1e-12);
  const double knee = z[pr::coord::a2] - z[pr::coord::a22];
  EXPECT_NEAR(-knee, 0.1556, 1e-3) << "lock at knee angle " << knee;
  std::printf("four-bar locks at knee angle %.5f rad (thA = %.5f, thB = %.5f)\n", knee, z[pr::coord::thA],
              z[pr::coord::thB]);
  // The continuation stopped within one step of the fold.
  EXPECT_NEAR(last[pr::coord::a22], z[pr::coord::a22], 2 * step);
}

// ... and it flexes freely: the closure follows the knee far into flexion without a singularity.
TEST(FourBar, KneeFlexesFarWithoutLocking) {
  FourBar fb;
  fb.q[pr::coord::thB] = -0.2;
  ASSERT_TRUE(fb.close_loop());
  const double det0 = fb.det(fb.q);
  for (int k = 1; k <= 2000; ++k) {  // knee angle up to 2 rad
    const Vec last = fb.q;
    fb.q[pr::coord::a22] = -k * 1e-3;
    ASSERT_TRUE(fb.close_loop()) << "closure lost at knee angle " << k * 1e-3;
    ASSERT_LT(std::abs(fb.q[pr::coord::thA] - last[pr::coord::thA]), 0.05) << "branch jump at " << k * 1e-3;
    ASSERT_GT(fb.det(fb.q) * det0, 0) << "singular at knee angle " << k * 1e-3;
  }
}

// ------------------------------------------------------------------------------------------------
// (d) folded parameters: the same kernels with every parameter replaced by its default value.
void expect_folded_agrees(const ModelDescriptor& param, const ModelDescriptor& folded) {
  ASSERT_TRUE(folded.parameters_folded);
  ASSERT_FALSE(param.parameters_folded);
  ASSERT_EQ(param.n_coords, folded.n_coords);
  ASSERT_EQ(param.n_params, folded.n_params);
  ASSERT_EQ(param.n_points, folded.n_points);
  const Vec p = defaults(param);
  StateSampler s;
  Vec q, qd;
  for (int trial = 0; trial < 1000; ++trial) {
    s.sample(param, q, qd);
    const Eval a = evaluate(param, q, qd, p), b = evaluate(folded, q, qd, p);
    // Relative 1e-13, against each quantity's size or, where it cancels to nearly zero, its
    // natural scale (1 for positions in m, forces in N, angles; 0.1 for link-sized quantities).
    const double tol = 1e-13;
    ASSERT_TRUE(close(b.M, a.M, tol)) << "M, trial " << trial;
    ASSERT_TRUE(close(b.h, a.h, tol, 1.0)) << "h, trial " << trial;
    ASSERT_TRUE(close(b.N, a.N, tol, 1.0)) << "N, trial " << trial;
    ASSERT_TRUE(close(b.xi, a.xi, tol, 0.1)) << "xi, trial " << trial;
    ASSERT_TRUE(close(b.Phi, a.Phi, tol, 0.1)) << "Phi, trial " << trial;
    ASSERT_TRUE(close(b.cbias, a.cbias, tol, 0.1)) << "cbias, trial " << trial;
    ASSERT_TRUE(close(b.r, a.r, tol, 1.0)) << "r, trial " << trial;
    ASSERT_TRUE(close(b.v, a.v, tol, 1.0)) << "v, trial " << trial;
    ASSERT_TRUE(close(b.J, a.J, tol, 1.0)) << "J, trial " << trial;
    ASSERT_TRUE(close(b.l, a.l, tol, 0.1)) << "l, trial " << trial;
    ASSERT_TRUE(close(b.dl, a.dl, tol, 0.1)) << "dl, trial " << trial;
    ASSERT_TRUE(close(b.theta, a.theta, tol, 1.0)) << "theta, trial " << trial;
    ASSERT_TRUE(close(b.G, a.G, tol, 1.0)) << "G, trial " << trial;
    ASSERT_NEAR(b.T, a.T, tol * std::abs(a.T)) << "T, trial " << trial;
    ASSERT_NEAR(b.V, a.V, tol * std::max(std::abs(a.V), 1.0)) << "V, trial " << trial;
  }
}

TEST(FoldedParameters, ProsthesisAgreesWithParametrised) {
  expect_folded_agrees(gait_generated::prosthesis::descriptor, gait_generated::prosthesis_folded::descriptor);
}

TEST(FoldedParameters, CoupledAgreesWithParametrised) {
  expect_folded_agrees(gait_generated::coupled::descriptor, gait_generated::coupled_folded::descriptor);
}

TEST(FoldedParameters, FoldedKernelsIgnoreTheParameterArray) {
  // Folded kernels read no parameters: a garbage p must not change anything.
  const ModelDescriptor& f = gait_generated::coupled_folded::descriptor;
  StateSampler s;
  Vec q, qd;
  s.sample(f, q, qd);
  const Vec p = defaults(f);
  Vec garbage(p.size(), std::nan(""));
  const Eval a = evaluate(f, q, qd, p), b = evaluate(f, q, qd, garbage);
  EXPECT_EQ(a.M, b.M);
  EXPECT_EQ(a.h, b.h);
  EXPECT_EQ(a.r, b.r);
}

}  // namespace
