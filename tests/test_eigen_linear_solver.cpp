// The Eigen-backed CVODE linear solver (runtime/eigen_linear_solver.hpp): it solves what
// SUNLinSol_Dense solves, reports a zero pivot as SUNDIALS' recoverable set-up failure, and a
// simulation through it follows the same trajectory as through SUNLinSol_Dense.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "runtime/eigen_linear_solver.hpp"
#include "runtime/prosthesis_experiment.hpp"
#include "temp_dir.hpp"

using namespace gait;

namespace {

struct Sundials {
  SUNContext ctx = nullptr;
  Sundials() { SUNContext_Create(nullptr, &ctx); }
  ~Sundials() { SUNContext_Free(&ctx); }
};

TEST(EigenLinearSolver, SolvesRandomSystemsLikeSunLinSolDense) {
  Sundials s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n : {1, 3, 8, 52}) {
    SUNMatrix A = SUNDenseMatrix(n, n, s.ctx), A2 = SUNDenseMatrix(n, n, s.ctx);
    N_Vector x = N_VNew_Serial(n, s.ctx), x2 = N_VNew_Serial(n, s.ctx), b = N_VNew_Serial(n, s.ctx);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) SM_ELEMENT_D(A, i, j) = u(rng) + (i == j ? 2.0 : 0.0);
    for (int i = 0; i < n; ++i) NV_Ith_S(b, i) = u(rng);
    SUNMatCopy(A, A2);
    SUNLinearSolver eigen = make_eigen_dense_solver(n, s.ctx), dense = SUNLinSol_Dense(x2, A2, s.ctx);
    ASSERT_NE(eigen, nullptr);
    EXPECT_EQ(SUNLinSolGetType(eigen), SUNLINEARSOLVER_DIRECT);
    ASSERT_EQ(SUNLinSolInitialize(eigen), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSetup(eigen, A), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(eigen, A, x, b, 0.0), SUNLS_SUCCESS);
    SUNLinSolInitialize(dense);
    ASSERT_EQ(SUNLinSolSetup(dense, A2), SUNLS_SUCCESS);
    ASSERT_EQ(SUNLinSolSolve(dense, A2, x2, b, 0.0), SUNLS_SUCCESS);
    // The residual of A x = b with the original A (the Eigen solver leaves A untouched).
    double worst = 0;
    for (int i = 0; i < n; ++i) {
      double r = -NV_Ith_S(b, i);
      for (int j = 0; j < n; ++j) r += SM_ELEMENT_D(A, i, j) * NV_Ith_S(x, j);
      worst = std::max(worst, std::abs(r));
      EXPECT_NEAR(NV_Ith_S(x, i), NV_Ith_S(x2, i), 1e-12 * (1 + std::abs(NV_Ith_S(x2, i)))) << "n " << n << ", row " << i;
    }
    EXPECT_LT(worst, 1e-12) << "n " << n;
    SUNLinSolFree(eigen);
    SUNLinSolFree(dense);
    SUNMatDestroy(A);
    SUNMatDestroy(A2);
    N_VDestroy(x);
    N_VDestroy(x2);
    N_VDestroy(b);
  }
}

TEST(EigenLinearSolver, ZeroPivotIsARecoverableSetupFailure) {
  Sundials s;
  const int n = 3;
  SUNMatrix A = SUNDenseMatrix(n, n, s.ctx);
  SUNMatZero(A);
  SM_ELEMENT_D(A, 0, 0) = 1;
  SM_ELEMENT_D(A, 1, 1) = 1;  // column 3 is zero: singular
  SUNLinearSolver eigen = make_eigen_dense_solver(n, s.ctx);
  SUNLinSolInitialize(eigen);
  const int flag = SUNLinSolSetup(eigen, A);
  EXPECT_GT(flag, 0) << "a positive flag tells CVODE to retry with a smaller step";
  EXPECT_EQ(flag, SUNLS_LUFACT_FAIL);
  EXPECT_EQ(SUNLinSolLastFlag(eigen), 3);
  SUNLinSolFree(eigen);
  SUNMatDestroy(A);
}

TEST(EigenLinearSolver, DrivenProsthesisFollowsTheSameKneeAngleAsSunLinSolDense) {
  // ProsthesisExperiment reads the solver options from a parameter folder: two folders that
  // differ only in eigen_linear_solver.
  const ProsthesisExperiment experiment{ProsthesisExperimentOptions{}};
  const ProsthesisRun eigen = experiment.simulate(20400, 1020, 3, 100);
  ASSERT_TRUE(eigen.ok()) << eigen.sim.message;
  ProsthesisExperimentOptions o;
  const gait_test::TempDir dir("eigen_lu");
  for (const auto& f : std::filesystem::directory_iterator(default_params_dir()))
    std::filesystem::copy_file(f.path(), dir / f.path().filename().string());
  {
    std::ifstream in(dir.file("solver.yaml"));
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const std::string on = "eigen_linear_solver: {value: 1,";
    const std::size_t at = yaml.find(on);
    ASSERT_NE(at, std::string::npos) << "params/solver.yaml has no '" << on << "'";
    yaml.replace(at, on.size(), "eigen_linear_solver: {value: 0,");
    std::ofstream(dir.file("solver.yaml")) << yaml;
  }
  o.params_dir = dir.str();
  const ProsthesisExperiment dense_experiment{o};
  const ProsthesisRun dense = dense_experiment.simulate(20400, 1020, 3, 100);
  ASSERT_TRUE(dense.ok()) << dense.sim.message;
  // Different LU round-off moves the step sequence: proof that the second run used the other solver.
  EXPECT_NE(eigen.sim.stats.steps, dense.sim.stats.steps);
  ASSERT_EQ(eigen.knee_model.size(), dense.knee_model.size());
  double worst = 0;
  for (std::size_t i = 0; i < eigen.knee_model.size(); ++i)
    worst = std::max(worst, std::abs(eigen.knee_model[i] - dense.knee_model[i]));
  // Both integrate to rtol 1e-7; the LU round-off only moves the step sequence.
  EXPECT_LT(worst * 180 / M_PI, 1e-3) << "largest knee-angle difference " << worst * 180 / M_PI << " deg";
}

}  // namespace
