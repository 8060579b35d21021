// Numerical result checks (a headline figure, an agreement between two routes) whose code paths
// cheaper tests already run under the sanitizers: in the sanitizer build they skip, as
// .ci/skips_asan.txt allows, because there they would compute the same numbers three times
// slower, about a sixth of that build's test time.
#pragma once
#include <gtest/gtest.h>

#ifdef GAIT_SANITIZER_BUILD
#define GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY() \
  GTEST_SKIP() << "a numerical check, run in the main build; its code paths run here in cheaper tests"
#else
#define GAIT_NUMERICS_IN_THE_MAIN_BUILD_ONLY() static_cast<void>(0)
#endif
