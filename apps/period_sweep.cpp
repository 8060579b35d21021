// period_sweep: period of the driven prosthesis's response over a range of one parameter (or a
// grid of two), paper section 3.2, FIGURES 5-6. Per point: `cycles` driving cycles, the
// first `transient` dropped, the stroboscopic section (knee angle, knee rate, foot angle once per
// cycle) and its period (runtime/prosthesis/period_sweep.hpp for the definitions and the tolerance).
//
//   period_sweep --param k --from 20400 --to 12000 --points 60 --out out/period_sweep
//   period_sweep --param k --from 20400 --to 8000 --points 40 --param2 hip_y_scale --from2 1.0
//                --to2 1.1 --points2 5 --out out/grid
//   period_sweep ... --timeseries k=14000,k=14000:hip_y_scale=1.06
//
// Writes into --out (runtime/presentation/period_sweep_figures.hpp):
//   sweep.csv           one line per point (resumable: rerun the same command after Ctrl-C)
//   bifurcation.png     section samples against the first parameter, coloured by detected period,
//                       and the period itself
//   period_map.png      detected period over the grid (2-D sweeps)
//   timeseries_<label>.png/.csv  knee angle over the last cycles of chosen points, section marked
//   summary.json        settings, counts and the parameter ranges of each period
//
// Exit status: 0 ok (failed simulations are points of the sweep, not errors), 1 error, 2 bad input,
// 130 interrupted (the finished points are kept in sweep.csv; the same command resumes).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "runtime/interface/exit_status.hpp"
#include "runtime/interface/shared_options.hpp"
#include "runtime/presentation/period_sweep_figures.hpp"
#include "runtime/prosthesis/period_sweep.hpp"
#include "runtime/support/distributed.hpp"
#include "runtime/support/atomic_file.hpp"
#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The command line's values (the defaults are the options' documented defaults).
struct SweepCommand {
  gait::ProsthesisExperimentOptions options;
  gait::PeriodSweepSettings settings;
  std::string param = "k", param2, out = "out/period_sweep", timeseries;
  double from = 20400, to = 12000, from2 = NAN, to2 = NAN, c_fixed = NAN;
  int points = 60, points2 = 5, ts_cycles = 8;
  unsigned threads = 0;
  bool overwrite = false, no_figures = false;
};

void add_sweep_options(CLI::App& app, SweepCommand& c) {
  gait::PeriodSweepSettings& settings = c.settings;
  gait::add_experiment_options(app, c.options);
  app.add_option("--param", c.param, "swept parameter: k, c, c_over_k (c/k), hip_y_scale, thigh_scale, hip_y_offset");
  app.add_option("--from", c.from, "first value of --param");
  app.add_option("--to", c.to, "last value of --param");
  app.add_option("--points", c.points, "number of values of --param (linear spacing)");
  app.add_option("--param2", c.param2, "second swept parameter (2-D grid)");
  app.add_option("--from2", c.from2, "first value of --param2");
  app.add_option("--to2", c.to2, "last value of --param2");
  app.add_option("--points2", c.points2, "number of values of --param2");
  app.add_option("--k", settings.k, "hydraulic stiffness [N/m] when k is not swept (default: the parameter folder's prosthesis.yaml)");
  app.add_option("--c-over-k", settings.c_over_k, "damping follows k: c = ratio * k [s] (paper: 0.05)");
  app.add_option("--c", c.c_fixed, "fixed damping [N s/m] instead of c = ratio * k");
  app.add_option("--cycles", settings.cycles, "driving cycles per point");
  app.add_option("--transient", settings.transient, "cycles dropped before the section is sampled");
  app.add_option("--section-phase", settings.section_phase, "section at t = (j + phase) T, phase in [0, 1)");
  app.add_option("--tolerance", settings.period.tolerance, "period tolerance, in units of 1 deg, 10 deg/s, 1 deg");
  app.add_option("--max-period", settings.period.max_period, "largest period searched");
  app.add_option("--rows-per-cycle", settings.output_per_cycle, "trajectory rows per cycle");
  app.add_option("--threads", c.threads, "worker threads (0 = all cores)");
  app.add_option("--out", c.out, "output folder");
  app.add_option("--timeseries", c.timeseries, "points for knee time series, e.g. k=14000,k=14000:hip_y_scale=1.06");
  app.add_option("--timeseries-cycles", c.ts_cycles, "cycles shown in the time series");
  app.add_flag("--overwrite", c.overwrite, "replace a sweep.csv of another configuration");
  app.add_flag("--no-figures", c.no_figures, "write sweep.csv and summary.json only");
}

// The sweep's settings from the command line, checked (the rest PeriodSweep checks).
void complete_settings(const CLI::App& app, SweepCommand& c) {
  gait::PeriodSweepSettings& settings = c.settings;
  settings.axis = {gait::parse_sweep_parameter(c.param), c.from, c.to, c.points};
  if (!c.param2.empty()) {
    if (std::isnan(c.from2) || std::isnan(c.to2)) throw gait::ParameterError("--param2 needs --from2 and --to2");
    settings.axis2 = gait::SweepAxis{gait::parse_sweep_parameter(c.param2), c.from2, c.to2, c.points2};
  }
  settings.c = c.c_fixed;
  if (app.count("--k")) gait::checked_knee_stiffness("--k", settings.k);
  if (app.count("--c")) gait::checked_knee_damping("--c", c.c_fixed);
}

int run_sweep(const CLI::App& app, SweepCommand& c) {
  complete_settings(app, c);
  std::vector<gait::TimeseriesPoint> specs;
  for (const std::string& t : split(c.timeseries, ',')) specs.push_back(gait::parse_timeseries_point(t));
  gait::check_range("--timeseries-cycles", c.ts_cycles, 1, 1000);
  const gait::PeriodSweep sweep(c.options, c.settings);  // checks the settings and the record
  const std::string& out = c.out;
  gait::ensure_directory(out);
  std::fprintf(stderr, "period_sweep: %s\nperiod_sweep: %s\n", sweep.base_experiment().describe().c_str(),
               sweep.settings().describe().c_str());
  const unsigned n_threads = gait::resolve_thread_count(c.threads);
  gait::SweepRunResult result;
  {
    gait::InterruptGuard guard;
    gait::SweepRunOptions ro;
    ro.run.threads = n_threads;
    ro.overwrite = c.overwrite;
    ro.run.progress = true;
    result = sweep.run(out + "/sweep.csv", ro);
  }
  const auto& oc = result.outcome;
  std::fprintf(stderr, "period_sweep: %zu points computed in %.1f s (%.3f points/s, %s), %zu resumed from %s/sweep.csv\n",
               oc.computed, result.seconds, oc.computed > 0 ? oc.computed / result.seconds : 0.0,
               gait::workers_description(n_threads).c_str(), oc.skipped, out.c_str());
  if (oc.status == gait::Outcome::interrupted) {
    std::fprintf(stderr, "period_sweep: interrupted with %zu of %ld points done; run the same command to resume\n",
                 result.points.size(), sweep.size());
    return gait::interrupted_exit_code();
  }
  // Under MPI the other ranks have served their points; rank 0 writes the summary and figures.
  if (!gait::is_output_process()) return 0;
  nlohmann::json summary = gait::sweep_summary_json(sweep, result.points);
  std::vector<nlohmann::json> ts;
  if (!specs.empty()) {
    gait::InterruptGuard guard;
    if (!gait::write_timeseries_all(sweep, specs, c.ts_cycles, out, n_threads, ts)) {
      std::fprintf(stderr, "period_sweep: interrupted during the time series\n");
      return gait::interrupted_exit_code();
    }
  }
  summary["timeseries"] = ts;
  gait::write_file_atomic(out + "/summary.json", summary.dump(2) + "\n");
  if (!c.no_figures) {
    gait::write_bifurcation_figure(sweep, result.points, out + "/bifurcation.png");
    if (c.settings.axis2) gait::write_period_map(sweep, result.points, out + "/period_map.png");
  }
  gait::print_period_table(c.settings, result.points, ts);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Period of the driven prosthesis's response over a parameter range (paper FIGURES 5-6)"};
  gait::use_command_line_conventions(app);
  SweepCommand command;
  add_sweep_options(app, command);
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  return gait::run_app([&] { return run_sweep(app, command); });
}
