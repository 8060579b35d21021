// Named gaits: a committed periodic gait of the coupled model and everything it was found with,
// so that `walk --gait NAME` (and find_gait) runs it without a list of options. Each is a file
// params/gaits/<NAME>.yaml of text entries (paths relative to the repository; a record pair by its stem DIR/CODE):
//
//   model:     {text: prosthesis_single_axis}       # the prosthesis description
//   params:    {text: docs/results/amputee_tf19/params}   # the parameter folder
//   cpg:       {text: cpg_tf19.yaml}                 # the CPG file in it
//   state:     {text: docs/results/amputee_tf19/gait/fixed_point_state.json}  # the full state
//   reference: {text: docs/results/amputee_tf19/records/TF19}   # a record pair, or absent
//
// "human" is the default gait (the bundled able-bodied record, params/).
#pragma once
#include <string>
#include <vector>

namespace gait {

struct NamedGait {
  std::string name, source;  // source: the file
  std::string model, params_dir, cpg_file, state_file, reference;  // reference empty: the bundled record
};

// The gait `name` of <repository>/params/gaits; ParameterError naming the known gaits otherwise.
NamedGait load_named_gait(const std::string& name);
std::vector<std::string> named_gaits();

}  // namespace gait
