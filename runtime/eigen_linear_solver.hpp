// A SUNDIALS direct linear solver backed by Eigen's partial-pivoting LU, for CVODE's Newton
// matrix I - gamma J (stored as a SUNDenseMatrix). It replaces SUNLinSol_Dense, whose
// unblocked, unvectorised LU and triangular solves were 47 % of the coupled model's stride
// time at its 52 states (perf, session 3). Same algorithm (Gaussian elimination with partial
// pivoting), so the same failure semantics: an exactly zero pivot is a recoverable set-up
// failure (CVODE retries with a smaller step), as in SUNLinSol_Dense.
#pragma once
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_nvector.h>

namespace gait {

// A new solver for `size` x `size` systems; free it with SUNLinSolFree. nullptr on failure.
SUNLinearSolver make_eigen_dense_solver(int size, SUNContext context);

}  // namespace gait
