// CVODE's Newton linear algebra for the gait models: a SUNDIALS direct linear solver backed by
// Eigen's partial-pivoting LU for the Newton matrix A = I - gamma J (stored as a SUNDenseMatrix),
// and a dense matrix whose copy / scale-add-identity / zero operations are flat loops.
//
// Why: at the coupled model's 52 states, SUNLinSol_Dense's unblocked LU and triangular solves
// were 47 % of a stride (perf), and after that CVODE's own SUNMatCopy_Dense and
// SUNMatScaleAddI_Dense (element-by-element through column pointers, once per linear set-up)
// were 14 % (perf). The solves themselves are plain substitutions on Eigen's factors (lu_solve in
// the .cpp).
//
// Kinematic rows. In a mechanical state y = (q, qd, s) the first `kinematic_rows` derivatives are
// q' = qd exactly, so those rows of A are [I, -gamma I, 0]. The solver then eliminates dq = b_q +
// gamma dqd and factors only the remaining (n - k) x (n - k) block (for the coupled model 42
// instead of 52: about half the LU flops), and that block in two parts when it is block upper
// triangular (eigen_solver_factorization), or the rates' block alone when the internal states'
// rows are the identity (the CPG off the Newton matrix). It checks that structure exactly at every set-up and
// falls back to the full LU when it does not hold (CVODE's difference-quotient Jacobian, say),
// so the answer never depends on the assumption.
//
// Same algorithm as SUNLinSol_Dense (Gaussian elimination with partial pivoting), so the same
// failure semantics: an exactly zero pivot is a recoverable set-up failure (CVODE retries with
// a smaller step).
#pragma once
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

namespace gait {

// A new solver for `size` x `size` systems whose first `kinematic_rows` rows may have the
// kinematic structure above (0: always the full LU); free it with SUNLinSolFree. nullptr on
// failure.
SUNLinearSolver make_eigen_dense_solver(int size, SUNContext context, int kinematic_rows = 0);

// What the last set-up of a solver from make_eigen_dense_solver factored: the whole matrix, the
// reduced (n - k) block, or, when some internal states depend only on each other (exact zeros
// elsewhere in their rows: the CPG's rhythm network, which has no sensory feedback by default),
// the reduced block in two diagonal blocks, those states first; or, when those states' rows are
// exactly the identity (SolverOptions::internal_states_in_newton_matrix = false), the other
// block alone.
enum class Factorization { full, reduced, block_triangular, identity_block };
Factorization eigen_solver_factorization(SUNLinearSolver solver);

// A SUNDenseMatrix (same layout, usable by any SUNDIALS dense code) whose copy, scale-add-identity,
// zero and clone operations are contiguous loops; clones keep them. Free with SUNMatDestroy.
SUNMatrix make_newton_matrix(int size, SUNContext context);

}  // namespace gait
