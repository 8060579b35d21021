// gait_continuation: the periodic gait of the coupled model followed through a range of the
// prosthesis' hydraulic stiffness k (the knee parameter a prosthetist sets; paper section 3.2
// studies it for the driven prosthesis, this asks the same of the walker): at each k, from the
// previous k's fixed point, a few iterates of the full-state stride map F (none once the orbit
// has lost stability: they would push away from it), the Ceres refinement
// of F(s) = s (its Jacobian the monodromy at the start, kept for every iteration: the chord method;
// --jacobian-every-iteration for a new one each) and the eigenvalues of its Jacobian
// (runtime/walker/gait_stability.hpp), and a short
// continuous walk from the fixed point: the study runtime/walker/gait_continuation.hpp.
//
//   gait_continuation --start-state docs/results/gait_search/fixed_point_state.json
//       --k 20400,18000,16000,14000,12000,10000,8000 --out docs/results/gait_k
//
// Writes <out>/continuation.csv (one row per k, written as it is done: Ctrl-C and rerun resumes
// after the last finished k, whose fixed point is in the file) and continuation.png (largest
// eigenvalue modulus, stride time and speed against k). c stays at the knee's constants file
// (<params>/<model>.yaml) unless --c or --c-over-k is given (the paper's prosthesis: c/k = 0.05 s).
// --model prosthesis_single_axis follows the single-axis knee's stiffness [N m/rad] instead.
#include <CLI/CLI.hpp>

#include <cmath>
#include <optional>
#include <sstream>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/continuation_figure.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/walker/gait_continuation.hpp"

using namespace gait;

namespace {

std::vector<double> parse_list(const std::string& text, const std::string& what) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::size_t used = 0;
    double x = NAN;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(x))
      throw ParameterError(what + ": '" + item + "' is not a number");
    v.push_back(x);
  }
  if (v.empty()) throw ParameterError(what + ": empty list");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Follow the periodic gait of the coupled model through a range of the hydraulic stiffness k"};
  gait::use_command_line_conventions(app);
  std::string k_text = "20400,18000,16000,14000,12000,10000,8000", start_state, out = "out/gait_k";
  ContinuationOptions o;
  std::optional<double> c_fixed, c_over_k;
  DesignGaitOptions& d = o.design;
  app.add_option("--k", k_text, "knee stiffness values (four-bar: hydraulic k [N/m]), comma-separated, in continuation order");
  auto* c_option = app.add_option("--c", c_fixed, "knee damping at every k (four-bar: [N s/m]; default: the constants file's)");
  app.add_option("--c-over-k", c_over_k, "damping c = (this) k [s] (default: the constants file's c)")->excludes(c_option);
  add_prosthesis_model_options(app, o.base.model.prosthesis_model);
  app.add_option("--start-state", start_state, "fixed point of the first k's neighbour (find_gait's fixed_point_state.json)")
      ->required();
  app.add_option("--settle", d.settle_iterates, "iterates of F before each refinement");
  app.add_option("--strides", d.walk_strides, "strides of the continuous walk from each fixed point");
  app.add_option("--threads", d.threads, "threads (0: all cores)");
  bool jacobian_every_iteration = false;
  app.add_flag("--jacobian-every-iteration", jacobian_every_iteration,
               "a new monodromy at every refinement iteration instead of the one at the start kept for all (the chord method)");
  app.add_flag("--difference-jacobian", d.difference_jacobian,
               "each k's stability Jacobian by differences of the stride map (47 strides) instead of the monodromy of one "
               "stride with forward sensitivities");
  app.add_option("--params", o.base.model.params_dir, "parameter folder");
  app.add_option("--out", out, "output folder");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  d.chord_jacobian = !jacobian_every_iteration;
  return run_app([&]() -> int {
    o.ks = parse_list(k_text, "--k");
    for (double k : o.ks) checked_knee_stiffness("--k", k);
    if (c_fixed) checked_knee_damping("--c", *c_fixed);
    if (c_over_k) o.c_over_k = kDampingOverStiffnessRange.check("--c-over-k [s]", *c_over_k);
    kSettleIteratesRange.check("--settle", d.settle_iterates);
    kWalkStridesRange.check("--strides", d.walk_strides);
    if (c_fixed) o.base.model.hydraulic_damping = *c_fixed;
    const std::vector<double> start = read_state_file(start_state, CoupledGaitModel(o.base.model));
    ensure_directory(out);
    InterruptGuard guard;
    const ContinuationResult result =
        run_continuation(o, start, out + "/continuation.csv", continuation_fingerprint(o, k_text, start_state));
    if (result.interrupted) {
      std::fprintf(stderr, "gait_continuation: interrupted; rerun the same command to resume from %s/continuation.csv\n",
                   out.c_str());
      return static_cast<int>(exit_interrupted);
    }
    write_continuation_figure(result.points, result.knee_k, out + "/continuation.png");
    std::printf("gait_continuation: %zu values of k; table %s/continuation.csv, figure %s/continuation.png\n", o.ks.size(),
                out.c_str(), out.c_str());
    return 0;
  });
}
