// A SUNDIALS context for one test, freed at the end of the scope. Shared by the suites that
// build SUNDIALS objects (vectors, matrices, linear solvers) directly.
#pragma once
#include <sundials/sundials_context.h>

namespace gait_test {

struct SundialsContext {
  SUNContext ctx = nullptr;
  SundialsContext() { SUNContext_Create(nullptr, &ctx); }
  ~SundialsContext() { SUNContext_Free(&ctx); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
};

}  // namespace gait_test
