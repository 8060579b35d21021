# CVODE settings (BDF, Newton, dense direct linear solver) and constraint stabilisation.
relative_tolerance:  {value: 1.0e-7, unit: "1", note: "CVodeSStolerances reltol"}
absolute_tolerance:  {value: 1.0e-9, unit: "1", note: "CVodeSStolerances abstol (m, rad, m/s, rad/s alike)"}
max_step:            {value: 0.005,  unit: s,   note: "CVodeSetMaxStep: resolves contact transients (K_N = 1e5 N/m)"}
max_steps:           {value: 200000, unit: "1", note: "CVodeSetMaxNumSteps per output interval"}
baumgarte_alpha:     {value: 20.0,   unit: 1/s, note: "xi'' + 2 alpha xi' + beta^2 xi = 0 stabilisation"}
baumgarte_beta:      {value: 20.0,   unit: 1/s, note: "see baumgarte_alpha"}
project_constraints: {value: 1,      unit: "1", note: "1: CVodeSetProjFn projects q and qd onto xi = 0, Phi qd = 0 after each step"}
projection_tolerance: {value: 1.0e-12, unit: m, note: "Newton tolerance of the position projection"}
fall_hip_height:     {value: 0.5,    unit: m,   note: "a fall is the hip below this height"}
analytic_jacobian:   {value: 1,      unit: "1", note: "1: CVodeSetJacFn with the analytic Jacobian (ConstrainedDynamics::jacobian); 0: CVODE difference quotients"}
eigen_linear_solver: {value: 1,      unit: "1", note: "1: CVODE's Newton systems solved by Eigen's partial-pivoting LU (runtime/eigen_linear_solver.hpp); 0: SUNLinSol_Dense (same algorithm, unblocked)"}
own_vector_arithmetic: {value: 1,     unit: "1", note: "1: CVODE's state vectors and Newton matrix do their arithmetic in this project's optimised code (runtime/fast_nvector.hpp; Debian's libsundials is built without optimisation), bit-identical results; 0: SUNDIALS' serial vector and dense matrix as installed"}
jacobian_max_age:    {value: 10,     unit: "1", note: "CVodeSetJacEvalFrequency: a fresh Jacobian at least every 10 steps (CVODE's default 51). A staler Jacobian costs Newton failures and step cuts: coupled stride at 5 / 10 / 20 steps 50.4 / 47.7 / 48.8 ms, 612 / 428 / 319 Jacobians, 5.34k / 5.42k / 5.55k steps (bench_walk --benchmark_filter=CoupledStride/1/1/1, one run each, alternated)"}
newton_convergence_coefficient: {value: 0.02, unit: "1", note: "CVodeSetNonlinConvCoef: the Newton iteration stops when its estimated error is below this fraction of the local error test (CVODE's default 0.1). A looser Newton leaves iteration error in the local error estimate and fails the error test: 0.1 -> 0.02: ten prosthesis cycles 19.9k -> 15.7k steps, coupled stride 6.64k -> 5.32k steps (bench_runtime, bench_walk)"}
fixed_point_relative_tolerance: {value: 1.0e-10, unit: "1", note: "reltol of the stride map in find_gait's refinement and Jacobian: with 1e-7 the map's own noise (~6e-7 in the scaled residual, measured) stops Ceres above the 1e-8 goal, and over a 1e-5 perturbation it is up to ~0.06 in a finite-difference Jacobian entry (estimate; measured largest modulus 0.61 vs 0.548 at 1e-10)"}
fixed_point_absolute_tolerance: {value: 1.0e-12, unit: "1", note: "abstol to go with fixed_point_relative_tolerance"}
swarm_relative_tolerance: {value: 1.0e-5, unit: "1", note: "reltol of the paper's map inside find_gait's particle swarm, which ranks particles and resolves no fixed point: the 30 x 30 swarm from the paper's box ran 1.63x faster than at 1e-7, best cost 0.737666 vs 0.737793, its best particle at the same corner of the box (bench_walk --benchmark_filter=Swarm/30)"}
swarm_absolute_tolerance: {value: 1.0e-7, unit: "1", note: "abstol to go with swarm_relative_tolerance"}
