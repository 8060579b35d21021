#include "runtime/walker/gait_continuation.hpp"

#include <algorithm>
#include <optional>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <tuple>

#include "runtime/support/interrupt.hpp"
#include "runtime/support/parallel_map.hpp"
#include "runtime/support/parameters.hpp"
#include "runtime/support/shared_files.hpp"
#include "runtime/walker/walk_driver.hpp"

namespace gait {

double stride_spread(const WalkResult& walk) {
  const auto& st = walk.gait.strides;
  if (st.size() < 6) return NAN;
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = st.size() - 6; i < st.size(); ++i) lo = std::min(lo, st[i].duration), hi = std::max(hi, st[i].duration);
  return hi - lo;
}

WalkResult walk_from_section_point(const StrideStateMap& F, const CoupledGaitModel& model, const Eigen::VectorXd& s,
                                   int strides, std::string* why) {
  std::vector<double> y;
  std::string refused;
  if (!F.state(s, y, &refused)) {
    if (why) *why = refused.empty() ? "the section point has no state" : refused;
    return {};
  }
  return simulate_walk(model, y, strides, model.walk_settings());
}

namespace {

// The walk stage: the orbit's own stride (one map evaluation at the refined point: the settle
// iterates before it belong to the previous design's orbit) and a continuous walk from it.
void walk_from_fixed_point(const StrideStateMap& F, const PoincareOptions& design, int walk_strides, bool keep_walk,
                           DesignGait& gait) {
  const CoupledGaitModel walking(design.model);
  WalkResult walk = walk_from_section_point(F, walking, gait.fixed_point, walk_strides);
  const StateMapResult orbit = F(gait.fixed_point);
  gait.stride_time = orbit.ok() ? orbit.stride_time : NAN;
  gait.stride_length = orbit.ok() ? orbit.hip_advance : NAN;
  gait.strides_walked = walk.gait.strides.size();
  gait.walk_speed = walk.gait.mean_speed;
  gait.walk_stride_spread = stride_spread(walk);
  if (keep_walk) gait.walk = std::move(walk);
}

// The judged fields of a refinement (NaN and false where there is no Jacobian).
void record_stability(const GaitStability& g, DesignGait& gait) {
  gait.converged = g.converged();
  gait.scaled_residual = g.fixed.scaled_residual_norm;
  gait.largest_modulus = g.jacobian.ok ? g.eigen.largest_modulus : NAN;
  gait.stable = g.jacobian.ok && g.eigen.stable;
  gait.leading_re = g.jacobian.ok ? g.eigen.eigenvalues[0].real() : NAN;
  gait.leading_im = g.jacobian.ok ? g.eigen.eigenvalues[0].imag() : NAN;
  gait.backward_columns = g.jacobian.backward_components.size();
  gait.fixed_point = g.fixed_point;
}

}  // namespace

DesignGait gait_at_design(const PoincareOptions& design, const Eigen::VectorXd& start, const DesignGaitOptions& options) {
  const StrideStateMap F(fixed_point_map_options(design));
  DesignGait gait;
  const SettleResult settled = settle(F, start, options.settle_iterates, options.progress ? "settle" : "");
  if (interrupted()) {
    gait.status = DesignGait::Status::interrupted;
    return gait;
  }
  if (settled.s.size() == 0) {
    gait.status = DesignGait::Status::lost;
    gait.message = settled.message;
    gait.fixed_point = Eigen::VectorXd::Constant(F.size(), NAN);
    return gait;
  }
  GaitStabilityOptions go;
  go.run.threads = options.threads;
  go.run.progress = options.progress;
  go.refine_iterations = options.refine_iterations;
  go.monodromy = !options.difference_jacobian;
  go.chord_jacobian = options.chord_jacobian && go.monodromy;
  gait.stability = refine_and_judge(F, settled.s, go);
  if (gait.stability.fixed.outcome == Outcome::interrupted) {
    gait.status = DesignGait::Status::interrupted;
    return gait;
  }
  record_stability(gait.stability, gait);
  walk_from_fixed_point(F, design, options.walk_strides, options.keep_walk, gait);
  return gait;
}

namespace {

// The journal's value columns before the section coordinates, in the row order of journal_row.
const std::vector<std::string>& design_columns() {
  static const std::vector<std::string> columns = {
      "k",           "c",          "converged",  "scaled_residual", "largest_modulus",  "stable",
      "stride_time", "stride_length", "strides_walked", "walk_speed", "leading_re", "leading_im",
      "backward_columns", "walk_stride_spread"};
  return columns;
}

std::vector<double> journal_row(const ContinuationPoint& p) {
  const DesignGait& g = p.gait;
  std::vector<double> row = {p.k, p.c, g.converged ? 1.0 : 0.0, g.scaled_residual, g.largest_modulus, g.stable ? 1.0 : 0.0,
                             g.stride_time, g.stride_length, static_cast<double>(g.strides_walked), g.walk_speed,
                             g.leading_re, g.leading_im, static_cast<double>(g.backward_columns), g.walk_stride_spread};
  for (int j = 0; j < g.fixed_point.size(); ++j) row.push_back(g.fixed_point[j]);
  return row;
}

}  // namespace

std::vector<std::string> continuation_columns(const std::vector<std::string>& state_names) {
  std::vector<std::string> columns = design_columns();
  for (const auto& n : state_names) columns.push_back("s_" + n);
  return columns;
}

std::string continuation_fingerprint(const ContinuationOptions& options, const std::string& k_list,
                                     const std::string& start_state_file) {
  const CoupledGaitOptions& m = options.base.model;
  const DesignGaitOptions& d = options.design;
  const std::string params = m.params_dir.empty() ? default_params_dir() : m.params_dir;
  return "gait_continuation v4; model " + m.prosthesis_model + "; k " + k_list + "; c " +
         (m.hydraulic_damping >= 0 ? format_field(m.hydraulic_damping) : std::string("file")) + "; c/k " +
         format_field(options.c_over_k) + "; settle " + std::to_string(d.settle_iterates) + "; strides " +
         std::to_string(d.walk_strides) + (d.difference_jacobian ? "; difference Jacobian" : d.chord_jacobian ? "; monodromy, chord" : "; monodromy") + "; start " +
         start_state_file + "; params " + display_path(params) + "; inputs " + inputs_fingerprint({start_state_file, params});
}

JournalReplay resume_from_journal(const EvaluationJournal& journal, long index, double k,
                                  const std::vector<std::string>& state_names, ContinuationState& state,
                                  ContinuationPoint& point) {
  const std::optional<std::vector<std::string>> fields = journal.replay(index, {k});
  if (!fields) return JournalReplay::absent;
  const std::vector<std::string>& columns = journal.results().columns();
  auto value = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw ResultsFileError(journal.results().path() + ": no column " + name);
    return std::stod((*fields)[static_cast<std::size_t>(it - columns.begin())]);
  };
  DesignGait& g = point.gait;
  point.k = value("k"), point.c = value("c");
  g.converged = value("converged") == 1, g.scaled_residual = value("scaled_residual");
  g.largest_modulus = value("largest_modulus"), g.stable = value("stable") == 1;
  g.stride_time = value("stride_time"), g.stride_length = value("stride_length");
  g.strides_walked = static_cast<std::size_t>(value("strides_walked")), g.walk_speed = value("walk_speed");
  g.leading_re = value("leading_re"), g.leading_im = value("leading_im");
  g.backward_columns = static_cast<std::size_t>(value("backward_columns"));
  g.walk_stride_spread = value("walk_stride_spread");
  g.fixed_point.resize(static_cast<Eigen::Index>(state_names.size()));
  for (std::size_t j = 0; j < state_names.size(); ++j) g.fixed_point[static_cast<Eigen::Index>(j)] = value("s_" + state_names[j]);
  // Carry on exactly as the run that recorded this k did: it stopped where the gait was lost (no
  // stride time); a converged fixed point is the next start.
  if (std::isnan(g.stride_time)) return JournalReplay::lost_before;
  if (g.converged) state.start = g.fixed_point;
  state.previous_unstable = g.largest_modulus > 1;
  return JournalReplay::replayed;
}

namespace {

// The stderr line before k number i: elapsed time and ETA over the k this run computes.
void report_progress(const ContinuationOptions& o, std::size_t i, const std::string& unit, std::size_t computed,
                     std::size_t to_compute, std::chrono::steady_clock::time_point run_start) {
  char label[160];
  std::snprintf(label, sizeof label, "gait_continuation: k = %g %s (%zu of %zu); this run", o.ks[i], unit.c_str(), i + 1,
                o.ks.size());
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();
  std::fprintf(stderr, "%s\n", ProgressReporter::format_line(label, computed, to_compute, elapsed).c_str());
}

void report_point(const ContinuationPoint& p, const std::string& unit, int walk_strides) {
  const DesignGait& g = p.gait;
  std::fprintf(stderr,
               "gait_continuation: k = %g %s: %s, leading eigenvalue %.4f%+.4fi (|.| %.4f), stride %.4f s, %zu of %d "
               "strides walked\n",
               p.k, unit.c_str(), g.converged ? "converged" : "not converged", g.leading_re, g.leading_im,
               g.stability.eigen.largest_modulus, g.stride_time, g.strides_walked, walk_strides);
}

// The design at k: the base model with this k, and c = c_over_k k when c follows k.
PoincareOptions design_at(const ContinuationOptions& o, double k) {
  PoincareOptions design = o.base;
  design.model.hydraulic_stiffness = k;
  if (o.c_over_k != -1) design.model.hydraulic_damping = o.c_over_k * k;
  return design;
}

}  // namespace

ContinuationResult run_continuation(const ContinuationOptions& o, const std::vector<double>& start_state,
                                    const std::string& journal_path, const std::string& fingerprint) {
  const StrideStateMap F0(o.base);
  ContinuationResult result;
  std::tie(result.knee_k, result.knee_c) = F0.model().knee_constants();
  const std::string& unit = result.knee_k.unit;
  ContinuationState state{F0.coordinates(start_state), false};
  ResumableResults journal_file(journal_path, fingerprint, continuation_columns(F0.names()));
  // Row i is k number i: k, the decision, is its first column.
  EvaluationJournal journal(journal_file, 0, 1, "the continuation is of other knee values (use another --out folder)");
  const auto run_start = std::chrono::steady_clock::now();
  std::size_t computed = 0, to_compute = 0;
  for (std::size_t i = 0; i < o.ks.size(); ++i) to_compute += journal_file.done(static_cast<long>(i)) ? 0 : 1;
  for (std::size_t i = 0; i < o.ks.size(); ++i) {
    const long index = static_cast<long>(i);
    ContinuationPoint point;
    const JournalReplay replay = resume_from_journal(journal, index, o.ks[i], F0.names(), state, point);
    if (replay != JournalReplay::absent) result.points.push_back(point);
    if (replay == JournalReplay::lost_before) {
      std::fprintf(stderr, "gait_continuation: k = %g %s: the gait was lost here before; stopping\n", o.ks[i], unit.c_str());
      break;
    }
    if (replay == JournalReplay::replayed) {
      std::fprintf(stderr, "gait_continuation: k = %g %s done before\n", o.ks[i], unit.c_str());
      continue;
    }
    if (interrupted()) break;
    report_progress(o, i, unit, computed, to_compute, run_start);
    DesignGaitOptions d = o.design;
    if (state.previous_unstable) d.settle_iterates = 0;  // refine from the previous fixed point directly
    point = {o.ks[i], o.c_over_k != -1 ? o.c_over_k * o.ks[i] : result.knee_c.value,
             gait_at_design(design_at(o, o.ks[i]), state.start, d)};
    if (point.gait.status == DesignGait::Status::interrupted) break;
    journal.record(index, journal_row(point));
    result.points.push_back(point);
    if (point.gait.status == DesignGait::Status::lost) {
      std::fprintf(stderr, "gait_continuation: at k = %g the gait is lost (%s); stopping\n", o.ks[i],
                   point.gait.message.c_str());
      break;
    }
    report_point(point, unit, o.design.walk_strides);
    ++computed;
    if (point.gait.converged) state.start = point.gait.fixed_point;
    state.previous_unstable = point.gait.largest_modulus > 1;
  }
  journal.flush();
  result.interrupted = interrupted();
  return result;
}

}  // namespace gait
