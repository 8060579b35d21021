#pragma once
// GAIT_ISA_CLONES: a function compiled three times, for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and
// the baseline x86-64 (SSE2), the dynamic loader picking the best clone the CPU runs (GCC's
// target_clones, an ifunc), as the generated kernels are (generated/trig_batch.hpp). For the
// runtime's long element-wise loops: CVODE's vector arithmetic and the Newton systems'
// substitutions. Only for loops whose elements are independent of each other (no reduction, whose
// vectorisation would reorder a sum), in files compiled with -ffp-contract=off (runtime/CMakeLists.txt):
// then every clone rounds every operation alike and all give the same bits on every machine
// (test FastNVector.*, and the walker's trajectories, which equal the baseline build's).
// GAIT_NO_KERNEL_CLONES, or a compiler without the attribute, compiles the baseline alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GAIT_NO_KERNEL_CLONES)
#define GAIT_ISA_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAIT_ISA_CLONES
#endif
