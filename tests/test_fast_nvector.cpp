// The project's state vectors (runtime/integration/fast_nvector.hpp) compute what SUNDIALS' serial vectors
// compute, to the last bit: every operation CVODE may call, on the coefficient special cases
// the serial vector treats separately (+-1, a == b, a == -b, 0) and with the output aliasing
// an input, is compared bit for bit with the same operation on plain serial vectors.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "runtime/integration/fast_nvector.hpp"
#include "sundials_context.hpp"

using namespace gait;

namespace {

using Sundials = gait_test::SundialsContext;

constexpr int kLength = 13;  // odd: vectorised loops have a remainder

// Three vectors of each kind with the same random contents (zeros and negatives included).
struct Operands {
  std::vector<N_Vector> fast, serial;
  Operands(SUNContext ctx, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int k = 0; k < 4; ++k) {
      fast.push_back(make_state_vector(kLength, ctx));
      serial.push_back(N_VNew_Serial(kLength, ctx));
      for (int i = 0; i < kLength; ++i) {
        const double value = (i % 5 == 3) ? 0.0 : u(rng);
        NV_Ith_S(fast[k], i) = value;
        NV_Ith_S(serial[k], i) = value;
      }
    }
  }
  ~Operands() {
    for (auto v : fast) N_VDestroy(v);
    for (auto v : serial) N_VDestroy(v);
  }
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_vectors(const Operands& o, const std::string& what) {
  for (std::size_t k = 0; k < o.fast.size(); ++k)
    for (int i = 0; i < kLength; ++i)
      ASSERT_TRUE(same_bits(NV_Ith_S(o.fast[k], i), NV_Ith_S(o.serial[k], i)))
          << what << ": vector " << k << " element " << i << ": " << NV_Ith_S(o.fast[k], i) << " vs "
          << NV_Ith_S(o.serial[k], i);
}

// Runs `op` on both kinds (v[0..3]) and compares every vector and the returned scalar.
void check(Sundials& s, const std::string& what, const std::function<double(std::vector<N_Vector>&)>& op) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Operands o(s.ctx, seed);
    const double fast = op(o.fast), serial = op(o.serial);
    EXPECT_TRUE(same_bits(fast, serial) || (std::isnan(fast) && std::isnan(serial)))
        << what << ": " << fast << " vs " << serial;
    expect_same_vectors(o, what);
  }
}

TEST(FastNVector, LinearSumMatchesTheSerialVectorInEveryCaseAndAliasing) {
  Sundials s;
  const double coefficients[] = {1.0, -1.0, 0.0, 0.3, -0.3, 2.5, 1e-17};
  for (double a : coefficients)
    for (double b : coefficients) {
      const std::string tag = "linear sum a=" + std::to_string(a) + " b=" + std::to_string(b);
      check(s, tag + " z fresh", [&](std::vector<N_Vector>& v) { return N_VLinearSum(a, v[0], b, v[1], v[2]), 0.0; });
      check(s, tag + " z=y", [&](std::vector<N_Vector>& v) { return N_VLinearSum(a, v[0], b, v[1], v[1]), 0.0; });
      check(s, tag + " z=x", [&](std::vector<N_Vector>& v) { return N_VLinearSum(a, v[0], b, v[1], v[0]), 0.0; });
      check(s, tag + " x=y", [&](std::vector<N_Vector>& v) { return N_VLinearSum(a, v[0], b, v[0], v[2]), 0.0; });
    }
}

TEST(FastNVector, ElementwiseOperationsAndReductionsMatchTheSerialVector) {
  Sundials s;
  for (double c : {1.0, -1.0, 0.0, 0.7}) {
    const std::string tag = " c=" + std::to_string(c);
    check(s, "scale" + tag, [&](std::vector<N_Vector>& v) { return N_VScale(c, v[0], v[1]), 0.0; });
    check(s, "scale in place" + tag, [&](std::vector<N_Vector>& v) { return N_VScale(c, v[0], v[0]), 0.0; });
    check(s, "const" + tag, [&](std::vector<N_Vector>& v) { return N_VConst(c, v[0]), 0.0; });
    check(s, "add const" + tag, [&](std::vector<N_Vector>& v) { return N_VAddConst(v[0], c, v[1]), 0.0; });
    check(s, "compare" + tag, [&](std::vector<N_Vector>& v) { return N_VCompare(c, v[0], v[1]), 0.0; });
  }
  check(s, "prod", [](std::vector<N_Vector>& v) { return N_VProd(v[0], v[1], v[2]), 0.0; });
  check(s, "div", [](std::vector<N_Vector>& v) { return N_VDiv(v[0], v[1], v[2]), 0.0; });
  check(s, "abs", [](std::vector<N_Vector>& v) { return N_VAbs(v[0], v[1]), 0.0; });
  check(s, "inv", [](std::vector<N_Vector>& v) { return N_VInv(v[0], v[1]), 0.0; });
  check(s, "dot", [](std::vector<N_Vector>& v) { return N_VDotProd(v[0], v[1]); });
  check(s, "max norm", [](std::vector<N_Vector>& v) { return N_VMaxNorm(v[0]); });
  check(s, "wrms", [](std::vector<N_Vector>& v) { return N_VWrmsNorm(v[0], v[1]); });
  check(s, "wrms mask", [](std::vector<N_Vector>& v) { return N_VWrmsNormMask(v[0], v[1], v[2]); });
  check(s, "min", [](std::vector<N_Vector>& v) { return N_VMin(v[0]); });
  check(s, "wl2", [](std::vector<N_Vector>& v) { return N_VWL2Norm(v[0], v[1]); });
  check(s, "l1", [](std::vector<N_Vector>& v) { return N_VL1Norm(v[0]); });
  check(s, "inv test", [](std::vector<N_Vector>& v) { return static_cast<double>(N_VInvTest(v[0], v[1])); });
  check(s, "min quotient", [](std::vector<N_Vector>& v) { return N_VMinQuotient(v[0], v[1]); });
  check(s, "wsqrsum local", [](std::vector<N_Vector>& v) { return N_VWSqrSumLocal(v[0], v[1]); });
  check(s, "wsqrsum mask local", [](std::vector<N_Vector>& v) { return N_VWSqrSumMaskLocal(v[0], v[1], v[2]); });
  check(s, "constraint mask", [](std::vector<N_Vector>& v) {
    for (int i = 0; i < kLength; ++i) NV_Ith_S(v[0], i) = static_cast<double>(i % 5) - 2.0;  // -2 .. 2
    return static_cast<double>(N_VConstrMask(v[0], v[1], v[2]));
  });
}

TEST(FastNVector, FusedOperationsMatchSundialsGenericDefinitions) {
  Sundials s;
  for (double c0 : {1.0, -1.0, 0.4})
    for (double c1 : {1.0, -1.0, 0.4, -0.4}) {
      const std::string tag = " c0=" + std::to_string(c0) + " c1=" + std::to_string(c1);
      double c[3] = {c0, c1, 0.25};
      check(s, "linear combination" + tag, [&](std::vector<N_Vector>& v) {
        N_Vector X[3] = {v[0], v[1], v[2]};
        return static_cast<double>(N_VLinearCombination(3, c, X, v[3]));
      });
      check(s, "linear combination in place" + tag, [&](std::vector<N_Vector>& v) {
        N_Vector X[3] = {v[3], v[1], v[2]};
        return static_cast<double>(N_VLinearCombination(3, c, X, v[3]));
      });
      check(s, "linear combination of two" + tag, [&](std::vector<N_Vector>& v) {
        N_Vector X[2] = {v[0], v[1]};
        return static_cast<double>(N_VLinearCombination(2, c, X, v[3]));
      });
      check(s, "scale add multi" + tag, [&](std::vector<N_Vector>& v) {
        N_Vector Y[2] = {v[1], v[2]}, Z[2] = {v[3], v[2]};
        return static_cast<double>(N_VScaleAddMulti(2, c, v[0], Y, Z));
      });
    }
  check(s, "dot multi", [](std::vector<N_Vector>& v) {
    N_Vector Y[2] = {v[1], v[2]};
    double dots[2];
    N_VDotProdMulti(2, v[0], Y, dots);
    return dots[0] + 2 * dots[1];
  });
}

TEST(FastNVector, ClonesKeepTheOperationsAndTheLength) {
  Sundials s;
  N_Vector v = make_state_vector(kLength, s.ctx);
  ASSERT_NE(v, nullptr);
  N_Vector w = N_VClone(v);
  EXPECT_EQ(N_VGetLength(w), kLength);
  EXPECT_EQ(w->ops->nvlinearsum, v->ops->nvlinearsum);
  EXPECT_NE(w->ops->nvlinearsum, N_VLinearSum_Serial);
  EXPECT_EQ(N_VGetVectorID(w), SUNDIALS_NVEC_SERIAL);
  N_VDestroy(w);
  N_VDestroy(v);
}

}  // namespace
