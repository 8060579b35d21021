// CVODE's state vectors: SUNDIALS serial N_Vectors whose arithmetic runs in this project's
// optimised code instead of the system library's.
//
// Why: Debian's SUNDIALS 6.4.1 (libsundials-cvode6) is compiled without optimisation: its
// N_Vector loops spill every index and pointer to the stack (objdump of N_VWSqrSumLocal_Serial),
// and with it CVODE's vector arithmetic is the largest single cost of a prosthesis step
// (perf: libsundials_cvode 48 % of the ten-cycle simulation, most of it in nvector_serial).
//
// The vectors are ordinary serial vectors (same content, same N_VGetArrayPointer, N_VClone
// copies the operations), with the arithmetic operations replaced by loops that compute exactly
// what the serial ones compute, element by element and in the same floating-point order, so a
// simulation gives the same numbers to the last bit (test FastNVector.*). The fused operations
// (linear combination, scale-add-multi) follow SUNDIALS' generic definition in terms of
// N_VScale and N_VLinearSum, which is what CVODE uses with the serial vector's defaults.
#pragma once
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>

namespace gait {

// A new serial vector of `length` elements with the optimised operations; free with N_VDestroy.
// nullptr on failure.
N_Vector make_state_vector(sunindextype length, SUNContext context);

}  // namespace gait
