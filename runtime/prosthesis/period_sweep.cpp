#include "runtime/prosthesis/period_sweep.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "runtime/support/evaluation_journal.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// Sample values: 10 significant digits (far below the tolerance, keeps the file small).
std::string format_sample(double v) {
  if (!std::isfinite(v)) return format_field(v);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

double parse_double(const std::string& s, const std::string& what) {
  if (s == "nan") return NAN;
  if (s == "inf") return INFINITY;
  if (s == "-inf") return -INFINITY;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') throw ResultsFileError("bad number '" + s + "' in column " + what);
  return v;
}

// A results field must not hold ',', '"' or newlines.
std::string clean_message(std::string s) {
  for (char& ch : s) {
    if (ch == ',') ch = ';';
    else if (ch == '"') ch = '\'';
    else if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return s;
}

std::string key_of(const PointParameters& p) {
  return format_field(p.drive.hip_y_scale) + "|" + format_field(p.drive.thigh_scale) + "|" + format_field(p.drive.hip_y_offset);
}


}  // namespace

struct PeriodSweep::CacheEntry {
  std::once_flag once;
  std::shared_ptr<const ProsthesisExperiment> experiment;
  std::exception_ptr error;
};

PeriodSweep::PeriodSweep(const ProsthesisExperimentOptions& experiment, const PeriodSweepSettings& settings)
    : settings_(settings), experiment_options_(experiment) {
  settings_.validate();
  base_ = std::make_shared<const ProsthesisExperiment>(experiment_options_);
  experiment_options_ = base_->options();  // with the default paths filled in
  settings_.stiffness_unit = base_->tunable("k").unit;
  settings_.damping_unit = base_->tunable("c").unit;
  if (std::isnan(settings_.k)) settings_.k = base_->hydraulic().first;  // the parameter folder's
}

PeriodSweep::~PeriodSweep() = default;

const ProsthesisExperiment& PeriodSweep::base_experiment() const { return *base_; }

void PeriodSweep::grid(long index, int& i1, int& i2, double& value1, double& value2) const {
  if (index < 0 || index >= size()) throw std::out_of_range("sweep point " + std::to_string(index) + " out of range");
  i1 = static_cast<int>(index % settings_.axis.points);
  i2 = static_cast<int>(index / settings_.axis.points);
  value1 = settings_.axis.value(i1);
  value2 = settings_.axis2 ? settings_.axis2->value(i2) : NAN;
}

PointParameters PeriodSweep::parameters(const std::vector<std::pair<SweepParameter, double>>& overrides) const {
  double k = settings_.k, c_fixed = settings_.c, ratio = settings_.c_over_k;
  PointParameters p;
  p.drive = experiment_options_.drive;
  bool c_given = false, ratio_given = false;
  for (const auto& [param, v] : overrides) {
    switch (param) {
      case SweepParameter::k: k = v; break;
      case SweepParameter::c: c_fixed = v, c_given = true; break;
      case SweepParameter::c_over_k: ratio = v, ratio_given = true; break;
      case SweepParameter::hip_y_scale: p.drive.hip_y_scale = v; break;
      case SweepParameter::thigh_scale: p.drive.thigh_scale = v; break;
      case SweepParameter::hip_y_offset: p.drive.hip_y_offset = v; break;
    }
  }
  if (c_given && ratio_given) throw ParameterError("c and c/k cannot both be given for one point");
  p.k = k;
  // A swept ratio wins over a fixed c; a swept/fixed c wins over the default ratio.
  p.c = (ratio_given || std::isnan(c_fixed)) ? ratio * k : c_fixed;
  return p;
}

PointParameters PeriodSweep::parameters(long index) const {
  int i1, i2;
  double v1, v2;
  grid(index, i1, i2, v1, v2);
  std::vector<std::pair<SweepParameter, double>> o = {{settings_.axis.parameter, v1}};
  if (settings_.axis2) o.push_back({settings_.axis2->parameter, v2});
  return parameters(o);
}

std::shared_ptr<const ProsthesisExperiment> PeriodSweep::experiment(const PointParameters& p) const {
  const ProsthesisExperimentOptions& b = experiment_options_;
  const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
  if (same(p.drive.hip_y_scale, b.drive.hip_y_scale) && same(p.drive.thigh_scale, b.drive.thigh_scale) && same(p.drive.hip_y_offset, b.drive.hip_y_offset))
    return base_;
  std::shared_ptr<CacheEntry> entry;
  {
    std::lock_guard<std::mutex> lock(cache_mutex_);
    std::shared_ptr<CacheEntry>& e = cache_[key_of(p)];
    if (!e) e = std::make_shared<CacheEntry>();
    entry = e;
  }
  // Built once, outside the cache lock, so other drive values are not held up.
  std::call_once(entry->once, [&] {
    try {
      ProsthesisExperimentOptions o = b;
      o.drive = p.drive;
      entry->experiment = std::make_shared<const ProsthesisExperiment>(o);
    } catch (...) {
      entry->error = std::current_exception();
    }
  });
  if (entry->error) std::rethrow_exception(entry->error);
  return entry->experiment;
}

SweepPoint PeriodSweep::make_point(const PointParameters& p, ProsthesisRun* keep) const {
  const PeriodSweepSettings& s = settings_;
  SweepPoint pt;
  pt.parameters = p;
  pt.hip_y_offset = p.drive.hip_y_offset;
  pt.spreads.assign(s.period.max_period, INFINITY);
  for (int q = 0; q < s.n_samples(); ++q) {
    pt.cycle.push_back(s.transient + q);
    pt.section.push_back({NAN, NAN, NAN});
  }
  ProsthesisRun run;
  try {
    std::shared_ptr<const ProsthesisExperiment> ex = experiment(p);
    pt.hip_y_offset = ex->hip_y_offset();
    run = ex->simulate(p.k, p.c, s.cycles, s.output_per_cycle);
    pt.outcome = run.sim.outcome;
    pt.message = clean_message(run.sim.message);
    pt.t_end = run.sim.t_end;
    if (run.ok()) pt.rms_deg = run.rms_deg;
    const Trajectory& tr = run.sim.trajectory;
    const double T = ex->period();
    const double t_last = tr.rows.empty() ? -1 : tr.rows.back()[0];
    const int cols[3] = {tr.column("knee2"), tr.column("knee2_rate"), tr.column("b2")};
    for (int q = 0; q < s.n_samples(); ++q) {
      const int j = pt.cycle[q];
      if (s.section_phase == 0) {
        if (j < static_cast<int>(run.section.size()))
          for (int i = 0; i < 3; ++i) pt.section[q][i] = run.section[j][i] * kDeg;
      } else {
        const double t = (j + s.section_phase) * T;
        if (t <= t_last + 1e-9)
          for (int i = 0; i < 3; ++i) pt.section[q][i] = tr.interpolate(cols[i], t) * kDeg;
      }
    }
  } catch (const std::exception& e) {
    pt.outcome = Outcome::error;
    pt.message = clean_message(e.what());
  }

  // Period of the section (in the solver's units, rad and rad/s, against the scales).
  const bool sim_ok = pt.outcome == Outcome::completed || pt.outcome == Outcome::terminal_event;
  std::vector<Eigen::VectorXd> samples;
  for (const auto& v : pt.section) samples.push_back(Eigen::Vector3d(v[0], v[1], v[2]) / kDeg);
  const Eigen::VectorXd scales = s.scales;
  const PeriodResult r = detect_period(samples, scales, s.period);
  pt.bounded = sim_ok && r.bounded;
  if (pt.bounded) {
    pt.period = r.period;
    pt.spread = r.spread;
    const long N = static_cast<long>(samples.size());
    for (int n = 1; n <= s.period.max_period; ++n) {
      if (N < static_cast<long>(s.period.min_repetitions) * n) break;
      double spread = 0;
      for (long j = 0; j + n < N; ++j) spread = std::max(spread, scaled_distance(samples[j], samples[j + n], scales));
      pt.spreads[n - 1] = spread;
    }
  } else {
    pt.period = 0;
    pt.spread = INFINITY;
  }
  if (keep) *keep = std::move(run);
  return pt;
}

SweepPoint PeriodSweep::evaluate(const PointParameters& p, ProsthesisRun* run) const {
  SweepPoint pt = make_point(p, run);
  pt.index = -1;
  return pt;
}

SweepPoint PeriodSweep::evaluate(long index) const {
  int i1, i2;
  double v1, v2;
  grid(index, i1, i2, v1, v2);
  SweepPoint pt = make_point(parameters(index), nullptr);
  pt.index = index;
  pt.i1 = i1, pt.i2 = i2, pt.value1 = v1, pt.value2 = v2;
  return pt;
}

std::vector<std::string> PeriodSweep::columns() const {
  std::vector<std::string> c = {"i1",          "i2",          "value1",          "value2",        "k_N_per_m",
                                "c_N_s_per_m", "hip_y_scale", "thigh_scale",     "hip_y_offset_m", "outcome",
                                "t_end_s",     "period",      "spread",          "bounded",       "rms_knee_deg"};
  for (int n = 1; n <= settings_.period.max_period; ++n) c.push_back("spread_n" + std::to_string(n));
  const char* names[3] = {"knee_deg_j", "knee_rate_deg_s_j", "foot_deg_j"};
  for (const char* name : names)
    for (int q = 0; q < settings_.n_samples(); ++q) c.push_back(name + std::to_string(settings_.transient + q));
  c.push_back("message");
  return c;
}

std::vector<std::string> PeriodSweep::fields(const SweepPoint& pt) const {
  std::vector<std::string> f = {std::to_string(pt.i1),
                                std::to_string(pt.i2),
                                format_field(pt.value1),
                                format_field(pt.value2),
                                format_field(pt.parameters.k),
                                format_field(pt.parameters.c),
                                format_field(pt.parameters.drive.hip_y_scale),
                                format_field(pt.parameters.drive.thigh_scale),
                                format_field(pt.hip_y_offset),
                                outcome_name(pt.outcome),
                                format_field(pt.t_end),
                                std::to_string(pt.period),
                                format_field(pt.spread),
                                pt.bounded ? "1" : "0",
                                format_field(pt.rms_deg)};
  for (double v : pt.spreads) f.push_back(format_field(v));
  for (int i = 0; i < 3; ++i)
    for (const auto& v : pt.section) f.push_back(format_sample(v[i]));
  f.push_back(clean_message(pt.message));
  return f;
}

SweepPoint PeriodSweep::parse(long index, const std::vector<std::string>& f) const {
  const std::vector<std::string> cols = columns();
  if (f.size() != cols.size())
    throw ResultsFileError("sweep point " + std::to_string(index) + ": " + std::to_string(f.size()) +
                           " fields, expected " + std::to_string(cols.size()));
  auto num = [&](std::size_t i) { return parse_double(f[i], cols[i]); };
  SweepPoint pt;
  pt.index = index;
  pt.i1 = static_cast<int>(num(0));
  pt.i2 = static_cast<int>(num(1));
  pt.value1 = num(2);
  pt.value2 = num(3);
  pt.parameters.k = num(4);
  pt.parameters.c = num(5);
  pt.parameters.drive.hip_y_scale = num(6);
  pt.parameters.drive.thigh_scale = num(7);
  pt.hip_y_offset = num(8);
  pt.parameters.drive.hip_y_offset = parameters(index).drive.hip_y_offset;
  const std::optional<Outcome> outcome = parse_outcome(f[9]);
  if (!outcome) throw ResultsFileError("sweep point " + std::to_string(index) + ": unknown outcome '" + f[9] + "'");
  pt.outcome = *outcome;
  pt.t_end = num(10);
  pt.period = static_cast<int>(num(11));
  pt.spread = num(12);
  pt.bounded = f[13] == "1";
  pt.rms_deg = num(14);
  std::size_t i = 15;
  for (int n = 0; n < settings_.period.max_period; ++n) pt.spreads.push_back(num(i++));
  const int ns = settings_.n_samples();
  pt.section.assign(ns, {NAN, NAN, NAN});
  for (int c = 0; c < 3; ++c)
    for (int q = 0; q < ns; ++q) pt.section[q][c] = num(i++);
  for (int q = 0; q < ns; ++q) pt.cycle.push_back(settings_.transient + q);
  pt.message = f[i];
  return pt;
}

std::string PeriodSweep::fingerprint() const {
  return "period_sweep v2; " + settings_.describe() + "; " + base_->fingerprint();
}

SweepRunResult PeriodSweep::run(const std::string& path, const SweepRunOptions& options) const {
  const auto start = std::chrono::steady_clock::now();
  ResumableResults results(path, fingerprint(), columns(), options.overwrite, 1, "--overwrite");
  SweepRunResult out;
  ResumableRunOptions run;
  run.run = options.run;
  run.progress_label = "period sweep";
  run.progress_style.force = true;
  if (::isatty(STDERR_FILENO) != 1) run.progress_style.interval_seconds = 10;
  if (options.on_point)
    run.on_record = [&](long index, const std::vector<std::string>& f) { options.on_point(parse(index, f)); };
  out.outcome = run_resumable(
      results, size(), [&](long index) { return std::optional(fields(evaluate(index))); }, run);
  // Every recorded point, replayed through the journal: its swept values (value1, value2, the
  // decision vector) must be the grid's at its index.
  const EvaluationJournal journal(results, 2, 2, "use --overwrite");
  for (long i : results.indices()) {
    if (i >= size()) continue;
    int i1, i2;
    double v1, v2;
    grid(i, i1, i2, v1, v2);
    out.points.push_back(parse(i, *journal.replay(i, {v1, v2})));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<PeriodRange> period_ranges(const std::vector<SweepPoint>& points) {
  std::vector<PeriodRange> out;
  const SweepPoint* prev = nullptr;
  for (const SweepPoint& p : points) {
    const int period = p.bounded ? p.period : -1;
    const bool extends = prev && prev->i2 == p.i2 && prev->i1 + 1 == p.i1 && !out.empty() && out.back().period == period;
    if (extends) {
      out.back().to = p.value1;
      ++out.back().points;
    } else {
      out.push_back({p.value2, period, p.value1, p.value1, 1});
    }
    prev = &p;
  }
  return out;
}

}  // namespace gait
