#include "runtime/design/design_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "runtime/control/matsuoka_cpg.hpp"
#include "runtime/support/resumable_results.hpp"
#include "runtime/walker/poincare_map.hpp"

namespace gait {

const std::vector<DesignObjective>& design_objectives() {
  static const std::vector<DesignObjective> objectives = {
      {"step_time_asymmetry", "%", "step-time symmetry index 200 |a - b| / (a + b)"},
      {"step_length_asymmetry", "%", "step-length symmetry index 200 |a - b| / (a + b)"},
      {"sound_peak_force", "body weights", "the sound foot's peak vertical force"},
      {"effort_per_metre", "(N m)^2 s/m", "integral of the squared CPG torques (both hips, healthy knee and ankle) per metre walked"},
      {"sound_side_distance", "deg", "RMS of the healthy thigh, knee and ankle RMS against the subject's sound side"}};
  return objectives;
}

DesignStudySettings DesignStudySettings::from(const ParameterSet& f) {
  const auto count = [&](const char* name, double lo, double hi) {
    return static_cast<int>(InputRange{lo, hi}.check(f.where(name) + ": " + name, f.get(name, "1")));
  };
  DesignStudySettings s;
  s.population = count("population", 8, 1e5);
  s.crossover_probability = InputRange{0, 1}.check(f.where("crossover_probability"), f.get("crossover_probability", "1"));
  s.crossover_distribution = InputRange{1, 100}.check(f.where("crossover_distribution"), f.get("crossover_distribution", "1"));
  s.mutation_distribution = InputRange{1, 100}.check(f.where("mutation_distribution"), f.get("mutation_distribution", "1"));
  s.settle_iterates = count("settle_iterates", 0, 1000);
  s.walk_in_iterates = count("walk_in_iterates", 0, 1000);
  s.walk_strides = count("walk_strides", 3, 1e4);
  s.refine_iterations = count("refine_iterations", 1, 1000);
  s.chord_refinement = count("chord_refinement", 0, 1) == 1;
  s.residual_max = f.get_positive("residual_max", "1");
  s.largest_modulus_max = InputRange{0, 1, true, false}.check(f.where("largest_modulus_max"), f.get("largest_modulus_max", "1"));
  s.speed_tolerance = f.get_positive("speed_tolerance", "1");
  s.infeasible_objective = f.get_positive("infeasible_objective", "1");
  return s;
}

const char* design_path_name(DesignPath path) {
  switch (path) {
    case DesignPath::gait: return "gait";
    case DesignPath::continuation: return "continuation";
    case DesignPath::walk_in: return "walk_in";
    case DesignPath::none: break;
  }
  return "none";
}

double squared_torque_integral(const Trajectory& trajectory, double t0, double t1) {
  std::vector<int> tau;
  for (int j = 0; j < kCpgJoints; ++j) tau.push_back(trajectory.column(std::string("tau_") + cpg_joint_name(j)));
  const auto squared = [&](const std::vector<double>& row) {
    double s = 0;
    for (int c : tau) s += row[static_cast<std::size_t>(c)] * row[static_cast<std::size_t>(c)];
    return s;
  };
  double integral = 0;
  for (std::size_t i = 1; i < trajectory.rows.size(); ++i) {
    const auto &a = trajectory.rows[i - 1], &b = trajectory.rows[i];
    if (a[0] >= t0 && b[0] <= t1) integral += 0.5 * (b[0] - a[0]) * (squared(a) + squared(b));
  }
  return integral;
}

std::vector<double> walk_objectives(const GaitQuality& q, const Trajectory& trajectory) {
  if (!q.ok || !(q.stride_length > 0)) return std::vector<double>(design_objectives().size(), NAN);
  const double effort =
      squared_torque_integral(trajectory, q.healthy_cycle.t_start, q.healthy_cycle.t_end) / q.stride_length;
  const double distance = std::sqrt((q.thigh_rms * q.thigh_rms + q.knee_rms * q.knee_rms + q.ankle_rms * q.ankle_rms) / 3);
  return {q.step_time_symmetry, q.step_length_symmetry, q.force_peak_healthy, effort, distance};
}

void judge_constraints(DesignRecord& r, bool walked, bool has_cycle, double subject_speed, const DesignStudySettings& s) {
  // The violations, each scaled to about 1 for a clear miss; the outcome names the first one.
  const double residual = std::isfinite(r.scaled_residual) ? std::max(0.0, std::log10(r.scaled_residual / s.residual_max)) : 10;
  const double modulus = std::isfinite(r.largest_modulus) ? std::max(0.0, (r.largest_modulus - s.largest_modulus_max) / 0.1) : 10;
  const double speed_error = std::abs(r.walk_speed / subject_speed - 1);
  const double speed = std::isfinite(speed_error) ? std::max(0.0, speed_error - s.speed_tolerance) / s.speed_tolerance : 10;
  r.violation = (walked ? 0 : 50) + (has_cycle ? 0 : 50) + residual + modulus + speed;
  if (!walked) r.outcome = "fell";
  else if (!has_cycle) r.outcome = "no_cycle";
  else if (!(r.scaled_residual < s.residual_max) || !r.converged) r.outcome = "not_periodic";
  else if (!(r.largest_modulus < 1)) r.outcome = "unstable";
  else if (!(r.largest_modulus <= s.largest_modulus_max)) r.outcome = "low_margin";
  else if (!(speed_error <= s.speed_tolerance)) r.outcome = "speed";
  else r.outcome = "feasible";
  if (r.feasible()) r.violation = 0;
  else r.violation = std::max(r.violation, 1e-3);  // an infeasible design never ties a feasible one
}

namespace {

double speed_of(const MeasuredGait& m) { return m.amputee_pair ? m.belt_speed : m.speed; }

}  // namespace

DesignEvaluator::DesignEvaluator(const DesignSpace& space, const DesignStudySettings& settings,
                                 const std::vector<double>& gait_state, const MeasuredGaitSources& reference)
    : space_(space), settings_(settings), reference_(reference) {
  PoincareOptions current;
  current.model = space.model_at(space.current());
  const StrideStateMap F(current);
  gait_point_ = F.coordinates(gait_state);
  section_names_ = F.names();
  quality_ = gait_quality_settings(current.model.params_dir, !reference.pair.empty());
  quality_.body_weight = F.model().total_mass() * F.model().gravity();
  reference_.phases = quality_.phases;
  measured_ = load_measured_gait(reference_);
  subject_speed_ = speed_of(measured_);
  if (!(subject_speed_ > 0)) throw ParameterError("the reference record " + measured_.description + " gives no walking speed");
}

DesignGait DesignEvaluator::gait_from(const std::vector<double>& values, const Eigen::VectorXd& start, int settle) const {
  PoincareOptions design;
  design.model = space_.model_at(values);
  DesignGaitOptions o;
  o.settle_iterates = settle;
  o.walk_strides = settings_.walk_strides;
  o.threads = 1;  // the study runs designs in parallel, one thread each
  o.keep_walk = true;
  o.refine_iterations = settings_.refine_iterations;
  o.chord_jacobian = settings_.chord_refinement;
  o.progress = false;  // the study reports per design
  return gait_at_design(design, start, o);
}

std::optional<DesignRecord> DesignEvaluator::evaluate(const std::vector<double>& values, const Eigen::VectorXd& start,
                                                     long start_design) const {
  const auto t0 = std::chrono::steady_clock::now();
  DesignRecord r;
  r.values = values;
  r.start_design = start_design;
  r.path = start_design < 0 ? DesignPath::gait : DesignPath::continuation;
  DesignGait g = gait_from(values, start, settings_.settle_iterates);
  if (g.status == DesignGait::Status::interrupted) return std::nullopt;
  if (g.status == DesignGait::Status::lost || !g.converged) {
    DesignGait walked_in = gait_from(values, gait_point_, settings_.walk_in_iterates);
    if (walked_in.status == DesignGait::Status::interrupted) return std::nullopt;
    if (walked_in.status == DesignGait::Status::found && walked_in.converged) {
      g = std::move(walked_in);
      r.path = DesignPath::walk_in;
      r.start_design = -1;
    }
  }
  judge(g, r);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

void DesignEvaluator::judge(const DesignGait& g, DesignRecord& r) const {
  r.objectives.assign(design_objectives().size(), NAN);
  r.fixed_point = g.fixed_point;
  if (g.status == DesignGait::Status::lost) {
    r.path = DesignPath::none;
    r.outcome = "lost";
    r.violation = 100;
    return;
  }
  r.converged = g.converged;
  r.scaled_residual = g.scaled_residual;
  r.largest_modulus = g.largest_modulus;
  r.walk_speed = g.walk_speed;
  r.stride_time = g.stride_time;
  const GaitQuality q = assess_gait(g.walk.run.trajectory, g.walk.gait, measured_, quality_);
  r.objectives = walk_objectives(q, g.walk.run.trajectory);
  judge_constraints(r, g.walk.outcome == Outcome::completed, q.ok, subject_speed_, settings_);
}

DesignEvaluator::Walked DesignEvaluator::walk(const DesignRecord& record) const {
  PoincareOptions design;
  design.model = space_.model_at(record.values);
  const StrideStateMap F(design);
  std::string why;
  Walked w;
  w.walk = walk_from_section_point(F, F.model(), record.fixed_point, settings_.walk_strides, &why);
  if (!why.empty()) throw ParameterError("design " + std::to_string(record.index) + ": " + why);
  w.quality = assess_gait(w.walk.run.trajectory, w.walk.gait, measured_, quality_);
  return w;
}

std::vector<double> search_objectives(const DesignRecord& r, const DesignStudySettings& s) {
  if (r.feasible()) return r.objectives;
  return std::vector<double>(design_objectives().size(), s.infeasible_objective * (1 + r.violation));
}

std::vector<std::string> DesignEvaluator::journal_columns() const {
  std::vector<std::string> c = space_.names();
  for (const char* name : {"path", "start_design", "outcome", "converged", "scaled_residual", "largest_modulus", "walk_speed",
                           "stride_time", "violation", "seconds"})
    c.push_back(name);
  for (const DesignObjective& o : design_objectives()) c.push_back(o.name);
  for (const std::string& n : section_names_) c.push_back("s_" + n);
  return c;
}

std::vector<std::string> DesignEvaluator::journal_fields(const DesignRecord& r) const {
  std::vector<std::string> f;
  for (double v : r.values) f.push_back(format_field(v));
  f.push_back(design_path_name(r.path));
  f.push_back(std::to_string(r.start_design));
  f.push_back(r.outcome);
  f.push_back(r.converged ? "1" : "0");
  for (double v : {r.scaled_residual, r.largest_modulus, r.walk_speed, r.stride_time, r.violation, r.seconds}) f.push_back(format_field(v));
  for (double v : r.objectives) f.push_back(format_field(v));
  for (Eigen::Index j = 0; j < r.fixed_point.size(); ++j) f.push_back(format_field(r.fixed_point[j]));
  f.resize(journal_columns().size(), "nan");  // a lost design has no fixed point
  return f;
}

DesignRecord DesignEvaluator::from_journal_fields(long index, const std::vector<std::string>& f) const {
  const std::size_t n = space_.size();
  DesignRecord r;
  r.index = index;
  for (std::size_t i = 0; i < n; ++i) r.values.push_back(std::stod(f[i]));
  const std::string path = f[n];
  for (DesignPath p : {DesignPath::gait, DesignPath::continuation, DesignPath::walk_in, DesignPath::none})
    if (path == design_path_name(p)) r.path = p;
  r.start_design = std::stol(f[n + 1]);
  r.outcome = f[n + 2];
  r.converged = f[n + 3] == "1";
  r.scaled_residual = std::stod(f[n + 4]), r.largest_modulus = std::stod(f[n + 5]);
  r.walk_speed = std::stod(f[n + 6]), r.stride_time = std::stod(f[n + 7]), r.violation = std::stod(f[n + 8]);
  r.seconds = std::stod(f[n + 9]);
  std::size_t k = n + 10;
  for (std::size_t i = 0; i < design_objectives().size(); ++i) r.objectives.push_back(std::stod(f[k++]));
  r.fixed_point.resize(static_cast<Eigen::Index>(section_names_.size()));
  for (Eigen::Index j = 0; j < r.fixed_point.size(); ++j) r.fixed_point[j] = std::stod(f[k++]);
  return r;
}

}  // namespace gait
