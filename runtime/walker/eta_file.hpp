// Reading an Eq. (18) initial state or a full state of the coupled model from a JSON file (the
// walk's start, the gait finder's candidates, the continuation's seeds):
//   eta file    {"eta": [10 numbers], "cpg_phase": p} (cpg_phase optional) or a bare array of 10 numbers
//   state file  {"names": [...], "y": [...]} (find_gait's fixed_point_state.json)
// Each refusal is a ParameterError naming the file and the entry.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/eq18_completion.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

// The JSON document in `path`; `what` ("eta file", "state file") names it in the errors.
nlohmann::json read_json_file(const std::string& path, const std::string& what);

// *cpg_phase is set only when the file has one.
Eq18Vector read_eta_file(const std::string& path, double* cpg_phase);

// The names must be the model's state_names(), in order, and every value finite.
std::vector<double> read_state_file(const std::string& path, const CoupledGaitModel& model);

}  // namespace gait
