// gait_eval: evaluates every generated kernel of a model at given states and prints the results as
// JSON, so users can cross-check their own derivations against the generated code.
//
//   gait_eval --model prosthesis --states states.json [--out result.json]
//
// The states file holds one state or a list of states:
//   {"q": {"x": 0.1, "a2": 0.3}, "qd": {"a2": 1.0}, "params": {"l_t2": 0.40}}
// with coordinates named as in MODEL.md (x, y, a1, a2, a11, b1, a22, thA, thB, b2, as the model
// has them). Missing coordinates and rates are 0, missing parameters take the model's defaults; an
// unknown name is an error that names it. The output (stdout, or --out written atomically) is
//   {"model", "source", "coordinates", "parameters" (names), "parameter_units", "points",
//    "force_elements", "joints", "constraints", "results": [one object per input state]}
// where each result holds the inputs used (q, qd, params, all by name) and
//   M (nested rows), h, N, xi, Phi (nested rows), dPhi_dt_qd, kinetic_energy, potential_energy,
//   points {name: {position [x, y], velocity [vx, vy], jacobian [[dx/dq], [dy/dq]]}},
//   force_elements {name: {length, gradient (dl/dq), rate (dl/dt)}},
//   joints {name: {angle, gradient, rate}};
// vectors over coordinates are in the order of "coordinates". Bad input (an unknown model, name or
// field, malformed JSON, a missing file, a non-finite number) is a message on stderr and exit 2, as in
// every app; other failures exit 1.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/interface/exit_status.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/mechanics/model_loading.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/mechanics/kernel_evaluation.hpp"

namespace {

using nlohmann::json;

int run(const std::string& model_name, const std::string& states_path, const std::string& out_path) {
  const gait_generated::ModelDescriptor& m = gait::model_by_name(model_name);
  std::ifstream in(states_path);
  if (!in) throw gait::DataError("cannot open states file '" + states_path + "'");
  json input;
  try {
    input = json::parse(in);
  } catch (const json::parse_error& e) {
    throw gait::DataError(states_path + ": malformed JSON: " + e.what());
  }
  std::vector<gait::KernelState> states;
  if (input.is_array()) {
    if (input.empty()) throw gait::DataError(states_path + ": the list of states is empty");
    for (std::size_t i = 0; i < input.size(); ++i)
      states.push_back(gait::read_kernel_state(input[i], states_path + ": state " + std::to_string(i), m));
  } else {
    states.push_back(gait::read_kernel_state(input, states_path, m));
  }

  json out = gait::model_names(m);
  out["results"] = json::array();
  for (const gait::KernelState& s : states) out["results"].push_back(gait::evaluate_kernels(m, s));

  const std::string text = out.dump(2) + "\n";
  if (out_path.empty()) {
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("cannot write to standard output");
  } else {
    gait::write_file_atomic(out_path, text);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gait_eval: evaluate the generated kernels of a model at given states (JSON in, JSON out)"};
  gait::use_command_line_conventions(app);
  std::string model, states, out;
  app.add_option("--model", model,
                 "model name (e.g. prosthesis, healthy, coupled, double_pendulum) or a description file PATH.yaml, "
                 "compiled at its first use")->required();
  app.add_option_function<std::string>(
      "--cache", [](const std::string& dir) { gait::set_model_cache_dir(dir); },
      "folder of the compiled --model PATH.yaml (default: $GAIT_MODEL_CACHE, else $XDG_CACHE_HOME/gaitgen)");
  app.add_option("--states", states, "JSON file: one state or a list of {\"q\": {..}, \"qd\": {..}, \"params\": {..}}")
      ->required();
  app.add_option("--out", out, "write the result here (atomically) instead of standard output");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] { return run(model, states, out); });
}
