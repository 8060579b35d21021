// Every generated kernel of a model evaluated at one state, as JSON (apps/gait_eval and the
// Python module's evaluate): the inputs used (q, qd, params, by name) and
//   M (nested rows), h, N, xi, Phi (nested rows), dPhi_dt_qd, kinetic_energy, potential_energy,
//   points {name: {position [x, y], velocity [vx, vy], jacobian [[dx/dq], [dy/dq]]}},
//   force_elements {name: {length, gradient (dl/dq), rate (dl/dt)}},
//   joints {name: {angle, gradient, rate}};
// vectors over coordinates are in the model's coordinate order.
#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "model_descriptor.hpp"

namespace gait {

struct KernelState {
  std::vector<double> q, qd, p;  // coordinates, rates (model order), parameters (descriptor order)
};

// The generated model of that name; DataError listing the known ones otherwise.
const gait_generated::ModelDescriptor& model_by_name(const std::string& name);
// The index of `name` in one of a descriptor's name arrays (coord_names, point_names, ...), -1 if
// it is not there.
int descriptor_index(const char* const* names, int n, const std::string& name);

// A state {"q": {name: value}, "qd": {...}, "params": {...}}: missing coordinates and rates are 0,
// missing parameters take the model's defaults. An unknown field or name, a non-number or a
// non-finite value is a DataError that starts with `where` and names it.
KernelState read_kernel_state(const nlohmann::json& state, const std::string& where,
                              const gait_generated::ModelDescriptor& model);

nlohmann::json evaluate_kernels(const gait_generated::ModelDescriptor& model, const KernelState& state);

// The model's names: coordinates, parameters (with units), points, force elements, joints,
// constraints, as gait_eval's header fields.
nlohmann::json model_names(const gait_generated::ModelDescriptor& model);

}  // namespace gait
