// Links the installed runtime: evaluates a generated kernel (the double pendulum's mass matrix
// at rest, against its closed form) and reads a file of the installed parameter folder.
#include <cmath>
#include <cstdio>
#include <vector>

#include "model_descriptor.hpp"
#include "runtime/support/parameters.hpp"

int main() {
  const gait_generated::ModelDescriptor* model = gait_generated::find_model("double_pendulum");
  if (!model) return std::puts("no double_pendulum among the generated models"), 1;
  const std::vector<double> q(model->n_coords, 0.0);
  std::vector<double> M(model->n_coords * model->n_coords);
  model->mass_matrix(q.data(), model->param_defaults, M.data());
  // Two uniform rods hanging straight down (models/double_pendulum.yaml's defaults):
  // M11 = I1 + m1 (l1/2)^2 + m2 l1^2, M12 = m2 l1 l2/2, M22 = I2 + m2 (l2/2)^2.
  const double expected[4] = {0.125 + 1.5 * 0.25 + 0.7, 0.7 * 0.4, 0.7 * 0.4, 0.0373333333333333 + 0.7 * 0.16};
  for (int i = 0; i < 4; ++i)
    if (std::abs(M[i] - expected[i]) > 1e-12) return std::printf("M[%d] = %.15g, expected %.15g\n", i, M[i], expected[i]), 1;
  const gait::ParameterSet solver = gait::load_params(gait::default_params_dir(), "solver.yaml");
  std::printf("mass matrix of %s: %.6g %.6g / %.6g %.6g; relative_tolerance %g from %s\n", model->name, M[0], M[1], M[2],
              M[3], solver.get("relative_tolerance", "1"), solver.source().c_str());
  return 0;
}
