// gait_continuation: the periodic gait of the coupled model followed through a range of the
// prosthesis' hydraulic stiffness k (the knee parameter a prosthetist sets; paper section 3.2
// studies it for the driven prosthesis, this asks the same of the walker): at each k, from the
// previous k's fixed point, a few iterates of the full-state stride map F (none once the orbit
// has lost stability: they would push away from it), the Ceres refinement
// of F(s) = s and the eigenvalues of its Jacobian (runtime/walker/gait_stability.hpp), and a short
// continuous walk from the fixed point.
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

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "runtime/interface/exit_status.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/presentation/plot.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/walker/eta_file.hpp"
#include "runtime/walker/gait_stability.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/support/shared_files.hpp"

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

// max - min of the last six stride durations of a walk [s]: 0 on a period-1 gait, the size of
// the alternation on a period-2 one (NaN with fewer than six strides).
double stride_spread(const WalkResult& walk) {
  const auto& st = walk.gait.strides;
  if (st.size() < 6) return NAN;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = st.size() - 6; i < st.size(); ++i) lo = std::min(lo, st[i].duration), hi = std::max(hi, st[i].duration);
  return hi - lo;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Follow the periodic gait of the coupled model through a range of the hydraulic stiffness k"};
  gait::use_command_line_conventions(app);
  std::string k_text = "20400,18000,16000,14000,12000,10000,8000", start_state, out = "out/gait_k", params;
  std::string model_name = "prosthesis";
  double c_over_k = -1;
  std::optional<double> c_fixed;
  int settle_iterates = 3, walk_strides = 20;
  bool difference_jacobian = false;
  unsigned threads = 0;
  app.add_option("--k", k_text, "knee stiffness values (four-bar: hydraulic k [N/m]), comma-separated, in continuation order");
  auto* c_option = app.add_option("--c", c_fixed, "knee damping at every k (four-bar: [N s/m]; default: the constants file's)");
  app.add_option("--c-over-k", c_over_k, "damping c = (this) k [s] (default: the constants file's c)")->excludes(c_option);
  add_prosthesis_model_options(app, model_name);
  app.add_option("--start-state", start_state, "fixed point of the first k's neighbour (find_gait's fixed_point_state.json)")
      ->required();
  app.add_option("--settle", settle_iterates, "iterates of F before each refinement");
  app.add_option("--strides", walk_strides, "strides of the continuous walk from each fixed point");
  app.add_option("--threads", threads, "threads (0: all cores)");
  app.add_flag("--difference-jacobian", difference_jacobian,
               "each k's stability Jacobian by differences of the stride map (47 strides) instead of the monodromy of one "
               "stride with forward sensitivities");
  app.add_option("--params", params, "parameter folder");
  app.add_option("--out", out, "output folder");
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return run_app([&]() -> int {
    const std::vector<double> ks = parse_list(k_text, "--k");
    for (double k : ks) checked_knee_stiffness("--k", k);
    if (c_fixed) checked_knee_damping("--c", *c_fixed);
    if (c_over_k != -1) check_range("--c-over-k [s]", c_over_k, 0.0, 10.0);
    if (settle_iterates < 0 || walk_strides < 1) throw ParameterError("--settle must be >= 0 and --strides >= 1");
    PoincareOptions base;
    base.model.params_dir = params;
    base.model.prosthesis_model = model_name;
    if (c_fixed) base.model.hydraulic_damping = *c_fixed;
    const CoupledGaitModel reference(base.model);
    const auto [knee_k, knee_c] = reference.knee_constants();  // names and units of this knee's constants
    const StrideStateMap F0(base);
    Eigen::VectorXd s = F0.coordinates(read_state_file(start_state, reference));
    bool previous_unstable = false;  // the last finished k's orbit had a multiplier outside the unit circle
    ensure_directory(out);
    InterruptGuard guard;
    // The leading multiplier's real and imaginary parts tell how stability is lost: through -1 (a
    // flip: period doubling), +1, or a complex pair (a torus).
    std::vector<std::string> columns = {"k",           "c",             "converged",      "scaled_residual",
                                        "largest_modulus", "stable",    "stride_time",    "stride_length",
                                        "strides_walked",  "walk_speed", "leading_re",    "leading_im",
                                        "backward_columns", "walk_stride_spread"};
    const int first_s = static_cast<int>(columns.size());
    for (const auto& n : F0.names()) columns.push_back("s_" + n);
    std::string fingerprint = "gait_continuation v4; model " + model_name + "; k " + k_text + "; c " +
                              (c_fixed ? format_field(*c_fixed) : std::string("file")) + "; c/k " + format_field(c_over_k) + "; settle " +
                              std::to_string(settle_iterates) + "; strides " + std::to_string(walk_strides) +
                              (difference_jacobian ? "; difference Jacobian" : "; monodromy") +
                              "; start " + start_state + "; params " + gait::display_path(params.empty() ? default_params_dir() : params) +
                              "; inputs " + inputs_fingerprint({start_state, params.empty() ? default_params_dir() : params});
    ResumableResults results(out + "/continuation.csv", fingerprint, columns);

    // Elapsed time and ETA over the values this run computes (resumed ones cost nothing).
    const auto run_start = std::chrono::steady_clock::now();
    std::size_t computed = 0, to_compute = 0;
    for (std::size_t i = 0; i < ks.size(); ++i) to_compute += results.done(static_cast<long>(i)) ? 0 : 1;
    for (std::size_t i = 0; i < ks.size(); ++i) {
      const long index = static_cast<long>(i);
      if (results.done(index)) {  // resume: carry on exactly as the run that recorded this k did
        const std::vector<std::string> f = results.fields(index);
        if (std::isnan(std::stod(f[6]))) {  // the gait was lost here (no stride time): that run stopped
          std::fprintf(stderr, "gait_continuation: k = %g %s: the gait was lost here before; stopping\n", ks[i], knee_k.unit.c_str());
          break;
        }
        if (f[2] == "1")  // a converged fixed point is the next start
          for (int j = 0; j < s.size(); ++j) s[j] = std::stod(f[first_s + j]);
        previous_unstable = std::stod(f[4]) > 1;
        std::fprintf(stderr, "gait_continuation: k = %g %s done before\n", ks[i], knee_k.unit.c_str());
        continue;
      }
      if (interrupted()) break;
      PoincareOptions o = base;
      o.model.hydraulic_stiffness = ks[i];
      if (c_over_k != -1) o.model.hydraulic_damping = c_over_k * ks[i];
      const StrideStateMap F(fixed_point_map_options(o));
      {
        char label[160];
        std::snprintf(label, sizeof label, "gait_continuation: k = %g %s (%zu of %zu); this run", ks[i], knee_k.unit.c_str(), i + 1, ks.size());
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
        std::fprintf(stderr, "%s\n", ProgressReporter::format_line(label, computed, to_compute, elapsed).c_str());
      }
      // Iterating F pulls towards a stable orbit but pushes away from an unstable one: past the
      // previous k's loss of stability, refine from its fixed point directly.
      const SettleResult settled = settle(F, s, previous_unstable ? 0 : settle_iterates, "settle");
      if (interrupted()) break;
      std::vector<double> row = {ks[i], c_over_k != -1 ? c_over_k * ks[i] : knee_c.value};
      if (settled.s.size() == 0) {
        std::fprintf(stderr, "gait_continuation: at k = %g the gait is lost (%s); stopping\n", ks[i], settled.message.c_str());
        row.insert(row.end(), {0, NAN, NAN, 0, NAN, NAN, 0, NAN, NAN, NAN, 0, NAN});
        for (int j = 0; j < s.size(); ++j) row.push_back(NAN);
        results.record(index, row);
        break;
      }
      GaitStabilityOptions go;
      go.run.threads = threads;
      go.monodromy = !difference_jacobian;
      const GaitStability g = refine_and_judge(F, settled.s, go);
      if (g.fixed.outcome == Outcome::interrupted) break;
      std::vector<double> y;
      std::string why;
      WalkResult walk;
      const CoupledGaitModel model(o.model);
      if (F.state(g.fixed_point, y, &why)) walk = simulate_walk(model, y, walk_strides, model.walk_settings());
      // The orbit's own stride: one map evaluation at the refined point (the settle iterates
      // before it belong to the previous k's orbit).
      const StateMapResult orbit = F(g.fixed_point);
      const double stride_time = orbit.ok() ? orbit.stride_time : NAN, stride_length = orbit.ok() ? orbit.hip_advance : NAN;
      row.insert(row.end(), {g.converged() ? 1.0 : 0.0, g.fixed.scaled_residual_norm,
                             g.jacobian.ok ? g.eigen.largest_modulus : NAN, g.jacobian.ok && g.eigen.stable ? 1.0 : 0.0,
                             stride_time, stride_length,
                             static_cast<double>(walk.gait.strides.size()), walk.gait.mean_speed,
                             g.jacobian.ok ? g.eigen.eigenvalues[0].real() : NAN, g.jacobian.ok ? g.eigen.eigenvalues[0].imag() : NAN,
                             static_cast<double>(g.jacobian.backward_components.size()), stride_spread(walk)});
      for (int j = 0; j < g.fixed_point.size(); ++j) row.push_back(g.fixed_point[j]);
      results.record(index, row);
      std::fprintf(stderr, "gait_continuation: k = %g %s: %s, leading eigenvalue %.4f%+.4fi (|.| %.4f), stride %.4f s, %zu of %d strides walked\n",
                   ks[i], knee_k.unit.c_str(), g.converged() ? "converged" : "not converged", g.jacobian.ok ? g.eigen.eigenvalues[0].real() : NAN,
                   g.jacobian.ok ? g.eigen.eigenvalues[0].imag() : NAN, g.eigen.largest_modulus, stride_time,
                   walk.gait.strides.size(), walk_strides);
      ++computed;
      if (g.converged()) s = g.fixed_point;
      previous_unstable = g.jacobian.ok && g.eigen.largest_modulus > 1;
    }
    results.flush();
    if (interrupted()) {
      std::fprintf(stderr, "gait_continuation: interrupted; rerun the same command to resume from %s/continuation.csv\n",
                   out.c_str());
      return static_cast<int>(exit_interrupted);
    }

    // Figures from the file (every finished k whose refinement converged, this run's and earlier ones).
    Series modulus{"largest |eigenvalue| of dF/ds", {}, {}, "linespoints"}, unit{"stability limit", {}, {}, "lines"};
    Series stride{"stride time [s]", {}, {}, "linespoints"}, speed{"walking speed [m/s]", {}, {}, "linespoints"};
    for (std::size_t i = 0; i < ks.size(); ++i) {
      if (!results.done(static_cast<long>(i))) continue;
      const std::vector<std::string> f = results.fields(static_cast<long>(i));
      if (f[2] != "1") continue;  // not converged: no fixed point, nothing to show
      modulus.x.push_back(ks[i]), modulus.y.push_back(std::stod(f[4]));
      unit.x.push_back(ks[i]), unit.y.push_back(1.0);
      stride.x.push_back(ks[i]), stride.y.push_back(std::stod(f[6]));
      speed.x.push_back(ks[i]), speed.y.push_back(std::stod(f[9]));
    }
    Figure a, b;
    a.title = "Periodic gait of the coupled model against the knee stiffness (converged fixed points)";
    a.xlabel = knee_k.name + " [" + knee_k.unit + "]";
    a.ylabel = "largest eigenvalue modulus";
    a.series = {modulus, unit};
    a.height = 400;
    b.xlabel = knee_k.name + " [" + knee_k.unit + "]";
    b.ylabel = "s, m/s";
    b.series = {stride, speed};
    b.key = "right center";  // between the stride times (about 1.2 s) and the speeds (about 1.05 m/s)
    b.height = 400;
    write_png({a, b}, out + "/continuation.png");
    std::printf("gait_continuation: %zu values of k; table %s/continuation.csv, figure %s/continuation.png\n", ks.size(),
                out.c_str(), out.c_str());
    return 0;
  });
}
