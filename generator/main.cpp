// gaitgen: derive the dynamics of multibody descriptions and emit flat C++ kernels.
//
//   gaitgen --out generated models/double_pendulum.yaml models/healthy.yaml ...
//
// Prints, per model, the sizes, the derivation and emission wall time and each kernel's
// operation count. Exit status 1 with "<file>:<line>: <problem>" on a bad description; nothing
// is written then (all models are derived before any file is emitted).
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "runtime/interface/command_line.hpp"
#include "derivation.hpp"
#include "description.hpp"
#include "emit_cpp.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gaitgen: symbolic derivation of planar multibody dynamics into C++ kernels"};
  gait::use_command_line_conventions(app);
  std::vector<std::string> files;
  std::string out_dir = "generated";
  gaitgen::EmitOptions options;
  bool quiet = false;
  app.add_option("descriptions", files, "model description files (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_dir, "output folder for the generated sources");
  app.add_flag("--fold-parameters", options.fold_parameters,
               "substitute the default parameter values as constants (faster kernels, no runtime geometry change)");
  app.add_option("--name-suffix", options.name_suffix, "suffix for the emitted model names");
  app.add_flag("-q,--quiet", quiet, "print nothing on success");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;

  using clock = std::chrono::steady_clock;
  try {
    std::vector<gaitgen::Derived> models;
    std::vector<double> derive_ms;
    for (const auto& f : files) {
      const auto t0 = clock::now();
      models.push_back(gaitgen::derive(gaitgen::load_description(f)));
      derive_ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
    }
    std::filesystem::create_directories(out_dir);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < models.size(); ++i) {
      const auto t0 = clock::now();
      const gaitgen::ModelReport report = gaitgen::emit_model(models[i], out_dir, options);
      const double emit_ms = std::chrono::duration<double, std::milli>(clock::now() - t0).count();
      names.push_back(report.model);
      if (quiet) continue;
      const auto& d = models[i];
      std::printf("%s (%s): %d coordinates, %zu parameters, %zu bodies, %d constraint rows, %zu points, "
                  "%zu force elements, %zu joints; derived in %.1f ms, emitted in %.1f ms\n",
                  report.model.c_str(), d.desc.source.c_str(), d.n, d.p.size(), d.desc.bodies.size(),
                  d.n_constraints, d.desc.points.size(), d.desc.force_elements.size(), d.desc.joints.size(),
                  derive_ms[i], emit_ms);
      for (const auto& k : report.kernels) std::printf("  %-20s %s\n", k.name.c_str(), k.ops.str().c_str());
    }
    gaitgen::emit_shared(names, out_dir);
  } catch (const gaitgen::DescriptionError& e) {
    std::cerr << "gaitgen: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gaitgen: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
