#include "runtime/mechanics/assembly.hpp"

#include <algorithm>
#include <stdexcept>

namespace gait {

std::vector<int> assembly_coordinates(const MultibodySystem& system) {
  std::vector<int> out;
  for (const Subsystem& s : system.subsystems())
    for (int u = 0; u < s.model->n_assembly_unknowns; ++u) out.push_back(system.coord(s.model->assembly_unknowns[u]));
  return out;
}

void assembly_guess(const MultibodySystem& system, double* q) {
  double local_q[kMaxCoords], guess[kMaxCoords];
  for (const Subsystem& s : system.subsystems()) {
    const ModelDescriptor& m = *s.model;
    if (m.n_assembly_unknowns == 0) continue;
    for (int i = 0; i < m.n_coords; ++i) local_q[i] = q[s.z_index[i]];
    m.assembly_guess(local_q, s.params.data(), guess);
    for (int u = 0; u < m.n_assembly_unknowns; ++u) q[system.coord(m.assembly_unknowns[u])] = guess[u];
  }
}

bool on_assembly_branch(const MultibodySystem& system, const double* q) {
  double local_q[kMaxCoords];
  for (const Subsystem& s : system.subsystems()) {
    const ModelDescriptor& m = *s.model;
    if (m.n_assembly_unknowns == 0) continue;
    for (int i = 0; i < m.n_coords; ++i) local_q[i] = q[s.z_index[i]];
    double branch = 0;
    m.assembly_branch(local_q, s.params.data(), &branch);
    if (!(branch > 0)) return false;
  }
  return true;
}

bool assemble(const ConstrainedDynamics& dynamics, double t, double* y, double tolerance) {
  const MultibodySystem& system = dynamics.system();
  const std::vector<int> unknowns = assembly_coordinates(system);
  DynamicsWorkspace work(dynamics);
  if (unknowns.empty()) return dynamics.project(work, t, y, tolerance);
  const int n = system.n_coords();
  std::vector<double> q(n), qd(n);
  dynamics.full_state(t, y, q.data(), qd.data());
  assembly_guess(system, q.data());
  const std::vector<int>& free = dynamics.free_coords();
  for (int z : unknowns) {
    const auto slot = std::find(free.begin(), free.end(), z);
    if (slot == free.end())
      throw std::logic_error("assembly unknown '" + system.coord_names()[z] + "' is a prescribed coordinate");
    y[slot - free.begin()] = q[z];
  }
  return dynamics.project(work, t, y, tolerance, unknowns);
}

}  // namespace gait
