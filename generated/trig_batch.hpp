// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from generator/emit_cpp.cpp (the same for every model).
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// sin and cos of N angles at once, for the generated kernels: one branch-free loop the compiler
// vectorises (SSE2 at -O3): 4.5 ns per angle against 13.4 ns for libm's sincos in one
// bench/bench_kernels run (BM_TrigBatch, BM_TrigLibm; 10 angles). Cody-Waite reduction by pi/2 in three parts (exact for
// |k| < 2^20), fdlibm's minimax polynomials on [-pi/4, pi/4], the quadrant applied by arithmetic
// selects. Within 2.3e-16 of libm over |x| <= 1000 (tests/test_generator_models.cpp, TrigBatch). Arguments
// beyond 1e5 rad (never an angle of a walking model, but a diverging simulation can produce
// them) take libm's exact reduction instead. Must not be compiled with -ffast-math: the
// rounding constant 1.5 * 2^52 relies on IEEE round-to-nearest of every operation.
#pragma once
#include <cmath>

#ifdef __FAST_MATH__
#error "trig_batch.hpp needs IEEE arithmetic: compile the generated kernels without -ffast-math"
#endif

// Every kernel is compiled three times, for x86-64-v4 (AVX-512: the batched sines and cosines
// eight angles at a time), x86-64-v3 (AVX2: four) and the baseline x86-64 (SSE2: two), and the
// dynamic loader picks the best clone the CPU can run (GCC's target_clones, an ifunc): the
// portable build gets the wider vectors where they exist. The
// kernels are compiled with -ffp-contract=off (generator/CMakeLists.txt), so neither clone fuses
// a multiply and an add and both give the same bits on every machine. GAIT_NO_KERNEL_CLONES, or
// a compiler without the attribute, compiles the baseline alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GAIT_NO_KERNEL_CLONES)
#define GAIT_KERNEL __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAIT_KERNEL
#endif

namespace gait_generated {

template <int N>
inline void sincos_batch(const double* x, double* s, double* c) {
  bool large = false;
  for (int i = 0; i < N; ++i) large = large || !(std::fabs(x[i]) <= 1e5);
  if (large) {  // rare: libm, which reduces any argument exactly (and passes NaN through)
    for (int i = 0; i < N; ++i) s[i] = std::sin(x[i]), c[i] = std::cos(x[i]);
    return;
  }
  constexpr double two_over_pi = 0.63661977236758134308;
  constexpr double pio2_1 = 1.57079632673412561417e+00;   // first 33 bits of pi/2
  constexpr double pio2_2 = 6.07710050650619224932e-11;   // next 33 bits
  constexpr double pio2_3 = 2.02226624879595063154e-21;   // the rest
  constexpr double round_constant = 6755399441055744.0;   // 1.5 * 2^52: x + it - it rounds x to an integer
  for (int i = 0; i < N; ++i) {
    const double k = (x[i] * two_over_pi + round_constant) - round_constant;  // nearest multiple of pi/2
    const double r = ((x[i] - k * pio2_1) - k * pio2_2) - k * pio2_3;        // |r| <= pi/4
    const double z = r * r;
    const double sin_r =
        r + r * z * (-1.66666666666666324348e-01 +
                     z * (8.33333333332248946124e-03 +
                          z * (-1.98412698298579493134e-04 +
                               z * (2.75573137070700676789e-06 +
                                    z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
    const double cos_r =
        1.0 - 0.5 * z +
        z * z * (4.16666666666666019037e-02 +
                 z * (-1.38888888888741095749e-03 +
                      z * (2.48015872894767294178e-05 +
                           z * (-2.75573143513906633035e-07 +
                                z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
    const double k_div_4 = ((k * 0.25 - 0.375) + round_constant) - round_constant;  // floor(k / 4)
    const double quadrant = k - 4.0 * k_div_4;                                      // k mod 4: 0..3
    const double upper = ((quadrant * 0.5 - 0.25) + round_constant) - round_constant;  // quadrant 2 or 3
    const double odd = quadrant - 2.0 * upper;                                      // quadrant 1 or 3
    // Exact selects (one product is 0, the other 1 * value): quadrants 1, 3 swap sin and cos;
    // sin is negative in 2, 3 and cos in 1, 2.
    const double sin_value = odd * cos_r + (1.0 - odd) * sin_r;
    const double cos_value = odd * sin_r + (1.0 - odd) * cos_r;
    s[i] = (1.0 - 2.0 * upper) * sin_value;
    c[i] = (1.0 - 2.0 * (upper + odd - 2.0 * upper * odd)) * cos_value;
  }
}

}  // namespace gait_generated
