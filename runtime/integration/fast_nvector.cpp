#include "runtime/integration/fast_nvector.hpp"

#include <nvector/nvector_serial.h>

#include "runtime/support/isa_clones.hpp"

#include <algorithm>
#include <cmath>

namespace gait {
namespace {

// Every operation below states, per element, the arithmetic of the serial vector's operation it
// replaces (SUNDIALS 6.4 nvector_serial: special cases of N_VLinearSum and N_VScale pick
// different but exact-equivalent forms; where a form is not equivalent, e.g. c (x + y) against
// c x + c y, it is reproduced). The long element-wise loops are compiled for every instruction
// set (GAIT_ISA_CLONES: no reduction, no contraction, so every clone gives the same bits).

sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }
double* data(N_Vector v) { return NV_DATA_S(v); }

GAIT_ISA_CLONES void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {  // z = a x + b y
  const sunindextype n = length(x);
  double *xd = data(x), *yd = data(y), *zd = data(z);
  // Forms that differ in rounding from a x + b y: c (x + y) for a == b, c (x - y) for a == -b
  // (unless one coefficient is +-1, where the serial vector uses sums and axpys).
  const bool a_unit = a == 1.0 || a == -1.0, b_unit = b == 1.0 || b == -1.0;
  if (!a_unit && !b_unit && a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (!a_unit && !b_unit && a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  // Otherwise every serial form (axpy, sum, difference, a x + y, a x - y) equals a x + b y
  // exactly: a multiplication by +-1 is exact and addition commutes.
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void set_constant(double c, N_Vector z) { std::fill_n(data(z), length(z), c); }

GAIT_ISA_CLONES void product(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *yd = data(y), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

GAIT_ISA_CLONES void quotient(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *yd = data(y), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

GAIT_ISA_CLONES void scale(double c, N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void reciprocal(N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, double b, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

double dot(N_Vector x, N_Vector y) {
  const sunindextype n = length(x);
  const double *xd = data(x), *yd = data(y);
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm(N_Vector x) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double largest = 0;
  for (sunindextype i = 0; i < n; ++i)
    if (std::fabs(xd[i]) > largest) largest = std::fabs(xd[i]);
  return largest;
}

double weighted_square_sum(N_Vector x, N_Vector w) {  // sum (x w)^2, in index order
  const sunindextype n = length(x);
  const double *xd = data(x), *wd = data(w);
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double weighted_square_sum_masked(N_Vector x, N_Vector w, N_Vector id) {
  const sunindextype n = length(x);
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i)
    if (idd[i] > 0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  return sum;
}

double wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w) / length(x)); }
double wrms_norm_masked(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_masked(x, w, id) / length(x));
}
double weighted_l2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_square_sum(x, w)); }

double minimum(N_Vector x) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double smallest = xd[0];
  for (sunindextype i = 1; i < n; ++i)
    if (xd[i] < smallest) smallest = xd[i];
  return smallest;
}

double l1_norm(N_Vector x) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i) sum += std::fabs(xd[i]);
  return sum;
}

void compare(double c, N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype reciprocal_test(N_Vector x, N_Vector z) {  // z = 1/x where x != 0; false if some x == 0
  const sunindextype n = length(x);
  double *xd = data(x), *zd = data(z);
  bool no_zero = true;
  for (sunindextype i = 0; i < n; ++i) {
    if (xd[i] == 0.0) no_zero = false;
    else zd[i] = 1.0 / xd[i];
  }
  return no_zero ? SUNTRUE : SUNFALSE;
}

booleantype constraint_mask(N_Vector c, N_Vector x, N_Vector m) {
  const sunindextype n = length(x);
  double *cd = data(c), *xd = data(x), *md = data(m);
  bool violated = false;
  for (sunindextype i = 0; i < n; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    const bool fails = (std::fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (std::fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0);
    if (fails) md[i] = 1.0, violated = true;
  }
  return violated ? SUNFALSE : SUNTRUE;
}

double min_quotient(N_Vector num, N_Vector denom) {
  const sunindextype n = length(num);
  const double *nd = data(num), *dd = data(denom);
  bool first = true;
  double smallest = BIG_REAL;
  for (sunindextype i = 0; i < n; ++i) {
    if (dd[i] == 0.0) continue;
    const double q = nd[i] / dd[i];
    smallest = first ? q : (smallest < q ? smallest : q);  // as SUNMIN, NaN included
    first = false;
  }
  return smallest;
}

// Fused operations, per element as SUNDIALS' generic definitions: z = c0 X0, then z += ci Xi in
// order (N_VScale then N_VLinearSum(ci, Xi, 1, z, z)).
GAIT_ISA_CLONES int linear_combination(int count, realtype* c, N_Vector* X, N_Vector z) {
  if (count < 1) return -1;
  const sunindextype n = length(z);
  double* zd = data(z);
  const double* x0 = data(X[0]);
  for (sunindextype j = 0; j < n; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < count; ++i) {
    const double* xi = data(X[i]);
    const double ci = c[i];
    for (sunindextype j = 0; j < n; ++j) zd[j] = ci * xi[j] + zd[j];
  }
  return 0;
}

// Zi = ai x + Yi (N_VLinearSum(ai, x, 1, Yi, Zi) each).
int scale_add_multi(int count, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) linear_sum(a[i], x, 1.0, Y[i], Z[i]);
  return 0;
}

int dot_multi(int count, N_Vector x, N_Vector* Y, realtype* dots) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) dots[i] = dot(x, Y[i]);
  return 0;
}

}  // namespace

N_Vector make_state_vector(sunindextype size, SUNContext context) {
  N_Vector v = N_VNew_Serial(size, context);
  if (v == nullptr) return nullptr;
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = set_constant;
  ops->nvprod = product;
  ops->nvdiv = quotient;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = reciprocal;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot;
  ops->nvmaxnorm = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_masked;
  ops->nvmin = minimum;
  ops->nvwl2norm = weighted_l2_norm;
  ops->nvl1norm = l1_norm;
  ops->nvcompare = compare;
  ops->nvinvtest = reciprocal_test;
  ops->nvconstrmask = constraint_mask;
  ops->nvminquotient = min_quotient;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvdotprodmulti = dot_multi;
  ops->nvdotprodlocal = dot;
  ops->nvmaxnormlocal = max_norm;
  ops->nvminlocal = minimum;
  ops->nvl1normlocal = l1_norm;
  ops->nvinvtestlocal = reciprocal_test;
  ops->nvconstrmasklocal = constraint_mask;
  ops->nvminquotientlocal = min_quotient;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_masked;
  return v;
}

}  // namespace gait
