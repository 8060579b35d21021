// write_mjcf: writes the MJCF (MuJoCo XML) file of the coupled model, models/coupled.mjcf.xml,
// from the parameter defaults of the generated descriptor (gait_generated::coupled::descriptor),
// so geometry or mass changes in models/*.yaml propagate: rebuild, rerun this, rerun
// `bench_mujoco --check` (bench/mujoco/bench_mujoco.cpp, which reads the file).
//
//   build/apps/write_mjcf [--out models/coupled.mjcf.xml]
//
// The model the file describes: runtime/presentation/mjcf_model.hpp.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "runtime/interface/command_line.hpp"
#include "coupled.hpp"
#include "runtime/presentation/mjcf_model.hpp"
#include "runtime/support/atomic_file.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write the MJCF (MuJoCo XML) file of the coupled model from the generated parameter defaults"};
  gait::use_command_line_conventions(app);
  std::string out = "coupled.mjcf.xml";  // the committed copy: --out models/coupled.mjcf.xml
  app.add_option("--out", out, "output file")->capture_default_str();
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  try {
    gait::write_file_atomic(out, gait::coupled_model_mjcf(gait_generated::coupled::descriptor.param_defaults));
    std::cout << "wrote " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "write_mjcf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
