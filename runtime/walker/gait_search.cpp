#include "runtime/walker/gait_search.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "runtime/support/resumable_results.hpp"

namespace gait {

namespace {

constexpr char kEtaPrefix[] = "eta:";
constexpr char kPhaseName[] = "cpg_phase";
constexpr char kContactPrefix[] = "contact:";

bool is_contact(const std::string& name) { return name.rfind(kContactPrefix, 0) == 0; }
std::string contact_name(const std::string& name) { return name.substr(sizeof kContactPrefix - 1); }

int eta_index(const std::string& name) {
  if (name.rfind(kEtaPrefix, 0) != 0) return -1;
  const std::string entry = name.substr(sizeof kEtaPrefix - 1);
  for (int i = 0; i < 10; ++i)
    if (entry == eq18_names()[i]) return i;
  throw ParameterError("search parameter '" + name + "': no Eq. (18) entry '" + entry + "'");
}

// A constant of the CPG file (not an Eq. 18 entry, the phase or a contact constant).
bool is_cpg_constant(const std::string& name) { return eta_index(name) < 0 && name != kPhaseName && !is_contact(name); }

// The Eq. (18) numbers of a state scaled like the Poincare map's cost: 1 on angles, 0.1 s on rates.
Eigen::Matrix<double, 10, 1> scaled_eq18(const CoupledGaitModel& model, const std::vector<double>& y) {
  const Eq18Vector e = eq18_of_state(model, y);
  Eigen::Matrix<double, 10, 1> s;
  for (int i = 0; i < 10; ++i) s[i] = e[i] * (i < 5 ? 1.0 : 0.1);
  return s;
}

// The state of the walk at the row recorded at time t (an event row of a prosthetic strike).
bool state_at(const CoupledGaitModel& model, const Trajectory& tr, double t, std::vector<double>& y) {
  for (const auto& row : tr.rows)
    if (row[0] == t) {
      y = state_of_row(model, row);
      return true;
    }
  return false;
}

}  // namespace

GaitSearchSettings GaitSearchSettings::from_files(const std::string& params_dir, const std::string& space_file) {
  GaitSearchSettings s;
  s.params_dir = params_dir;
  const ParameterSet p = load_params(params_dir, "gait_search.yaml");
  s.strides = static_cast<int>(p.get_positive("strides_per_evaluation", "1"));
  s.max_time_per_stride = p.get_positive("max_time_per_stride", "s");
  s.w_force = p.get_nonnegative("weight_force", "1");
  s.w_peak = p.get_nonnegative("weight_force_peak", "1");
  s.w_phase = p.get_nonnegative("weight_contact_phases", "1");
  s.w_hyper = p.get_nonnegative("weight_hyperextension", "1");
  s.w_swing = p.get_nonnegative("weight_prosthetic_swing", "1");
  s.w_speed = p.get_nonnegative("weight_speed", "1");
  s.w_periodic = p.get_nonnegative("weight_periodicity", "1");
  s.w_stance = p.get_nonnegative("weight_stance_share", "1");
  s.fall_cost = p.get_positive("fall_cost", "1");
  s.fall_cost_per_stride = p.get_nonnegative("fall_cost_per_stride", "1");
  if (s.strides < 3) throw ParameterError(p.source() + ": strides_per_evaluation must be at least 3 (a cycle and its predecessor after a transient)");

  const std::string space = space_file.find('/') != std::string::npos ? space_file : params_dir + "/" + space_file;
  YAML::Node root;
  try {
    root = YAML::LoadFile(space);
  } catch (const YAML::Exception& e) {
    throw ParameterError(space + ": " + e.what());
  }
  if (!root["free"] || !root["free"].IsSequence()) throw ParameterError(space + ": expected a list 'free' of {name, unit, lower, upper}");
  for (const auto& node : root["free"]) {
    const std::string where = space + ":" + std::to_string(node.Mark().line + 1);
    SearchParameter f;
    try {
      f.name = node["name"].as<std::string>();
      f.unit = node["unit"].as<std::string>();
      f.lower = node["lower"].as<double>();
      f.upper = node["upper"].as<double>();
    } catch (const YAML::Exception&) {
      throw ParameterError(where + ": each free parameter needs name, unit, lower and upper");
    }
    if (!(std::isfinite(f.lower) && std::isfinite(f.upper) && f.lower < f.upper))
      throw ParameterError(where + ": '" + f.name + "': lower must be below upper (both finite)");
    for (const auto& g : s.free)
      if (g.name == f.name) throw ParameterError(where + ": '" + f.name + "' is listed twice");
    s.free.push_back(f);
  }
  if (s.free.empty()) throw ParameterError(space + ": no free parameters");
  return s;
}

GaitSearchProblem::GaitSearchProblem(GaitSearchSettings settings, MeasuredGait measured)
    : settings_(std::move(settings)), measured_(std::move(measured)) {
  params_dir_ = settings_.params_dir.empty() ? default_params_dir() : settings_.params_dir;
  base_cpg_ = ParameterSet::load(cpg_path());
  base_contact_ = load_params(params_dir_, "contact.yaml");
  walk_ = WalkSettings::from(load_params(params_dir_, "walk.yaml"));
  quality_ = gait_quality_settings(params_dir_, measured_.amputee_pair);
  if (measured_.amputee_pair) {
    const ParameterSet p = load_params(params_dir_, "gait_search_amputee.yaml");
    settings_.w_prosthetic_thigh = p.get_nonnegative("weight_prosthetic_thigh", "1");
    settings_.w_prosthetic_knee = p.get_nonnegative("weight_prosthetic_knee", "1");
    settings_.w_knee_stance = p.get_nonnegative("weight_prosthetic_knee_stance", "1");
  }
  const CoupledGaitModel model(model_options(start()));
  quality_.body_weight = model.total_mass() * model.gravity();
  for (const auto& f : settings_.free) {  // names and units exist
    if (is_contact(f.name)) base_contact_.get(contact_name(f.name), f.unit);
    else if (is_cpg_constant(f.name)) base_cpg_.get(f.name, f.unit);
  }
}

std::string GaitSearchProblem::cpg_path() const {
  return settings_.cpg_file.find('/') != std::string::npos ? settings_.cpg_file : params_dir_ + "/" + settings_.cpg_file;
}

std::vector<double> GaitSearchProblem::lower() const {
  std::vector<double> v;
  for (const auto& f : settings_.free) v.push_back(f.lower);
  return v;
}
std::vector<double> GaitSearchProblem::upper() const {
  std::vector<double> v;
  for (const auto& f : settings_.free) v.push_back(f.upper);
  return v;
}

std::vector<double> GaitSearchProblem::start() const {
  std::vector<double> x;
  for (const auto& f : settings_.free) {
    const int e = eta_index(f.name);
    const double v = e >= 0                   ? settings_.start_eta[e]
                     : f.name == kPhaseName   ? settings_.start_phase
                     : is_contact(f.name)     ? base_contact_.get(contact_name(f.name), f.unit)
                                              : base_cpg_.get(f.name, f.unit);
    x.push_back(std::clamp(v, f.lower, f.upper));
  }
  return x;
}

Eq18Vector GaitSearchProblem::eta(const std::vector<double>& x) const {
  Eq18Vector e = settings_.start_eta;
  for (std::size_t i = 0; i < settings_.free.size(); ++i)
    if (const int k = eta_index(settings_.free[i].name); k >= 0) e[k] = x[i];
  return e;
}

double GaitSearchProblem::phase(const std::vector<double>& x) const {
  for (std::size_t i = 0; i < settings_.free.size(); ++i)
    if (settings_.free[i].name == kPhaseName) return x[i];
  return settings_.start_phase;
}

CoupledGaitOptions GaitSearchProblem::model_options(const std::vector<double>& x) const {
  auto cpg = std::make_shared<ParameterSet>(base_cpg_);
  auto contact = std::make_shared<ParameterSet>(base_contact_);
  for (std::size_t i = 0; i < settings_.free.size(); ++i) {
    const auto& f = settings_.free[i];
    if (is_contact(f.name)) contact->set(contact_name(f.name), x[i], f.unit);
    else if (is_cpg_constant(f.name)) cpg->set(f.name, x[i], f.unit);
  }
  CoupledGaitOptions o;
  o.params_dir = params_dir_;
  o.prosthesis_model = settings_.prosthesis_model;
  o.body = settings_.body;
  o.cpg_parameters = cpg;
  o.contact_parameters = contact;
  WalkSettings w = walk_;
  w.cpg_phase = std::clamp(phase(x), 0.0, 0.999999);
  o.walk_settings = std::make_shared<const WalkSettings>(w);
  return o;
}

double GaitSearchProblem::cost(const GaitQuality& q, const WalkResult& walk, double periodicity) const {
  const GaitSearchSettings& s = settings_;
  const int walked = static_cast<int>(walk.gait.strides.size());
  if (walk.outcome != Outcome::completed || !q.ok)
    return s.fall_cost + s.fall_cost_per_stride * std::max(0, s.strides - walked);
  const GaitQualitySettings& t = quality_;
  const bool pair = measured_.amputee_pair;
  const GaitQualitySettings::Amputee& a = t.amputee;
  double c = pair ? q.thigh_rms / a.thigh_rms_max + q.knee_rms / a.knee_rms_max + q.ankle_rms / a.ankle_rms_max
                  : q.thigh_rms / t.thigh_rms_max + q.knee_rms / t.knee_rms_max + q.ankle_rms / t.ankle_rms_max;
  if (pair) {
    // Both legs tracked, each against its own side, and the passive knee straight in stance.
    c += s.w_prosthetic_thigh * q.amputee.prosthetic_thigh_rms / a.prosthetic_thigh_rms_max;
    c += s.w_prosthetic_knee * q.prosthetic_knee_rms / a.prosthetic_knee_rms_max;
    c += s.w_knee_stance * std::max(0.0, q.amputee.knee_stance_max_model - a.prosthetic_knee_stance_max);
  }
  if (std::isfinite(q.force_rms)) c += s.w_force * q.force_rms / t.grf_rms_max;
  const double peak = pair ? a.grf_peak_max : t.grf_peak_max;
  const int phases = pair ? a.contact_phases : t.contact_phases;
  c += s.w_peak * (std::max(0.0, q.force_peak_healthy - peak) + std::max(0.0, q.force_peak_prosthetic - peak)) / 0.1;
  c += s.w_phase * (std::abs(q.contact_phases_healthy - phases) + std::abs(q.contact_phases_prosthetic - phases));
  c += s.w_hyper * std::max(0.0, t.healthy_knee_min - q.healthy_knee_min);
  c += s.w_swing * std::max(0.0, t.prosthetic_knee_peak_min - q.prosthetic_knee_peak) / 5.0;
  const double speed_mid = pair ? measured_.belt_speed : 0.5 * (t.speed_min + t.speed_max);
  const double speed_half = pair ? a.speed_tolerance : 0.5 * (t.speed_max - t.speed_min);
  c += s.w_speed * std::pow((q.speed - speed_mid) / speed_half, 2);
  c += s.w_periodic * periodicity;
  if (std::isfinite(q.stance_share_measured))
    c += s.w_stance * std::abs(q.stance_share_healthy - q.stance_share_measured) / t.stance_share_tolerance;
  if (std::isfinite(q.stance_share_measured_prosthetic))
    c += s.w_stance * std::abs(q.stance_share_prosthetic - q.stance_share_measured_prosthetic) / t.stance_share_tolerance;
  return c;
}

GaitEvaluation GaitSearchProblem::evaluate(const std::vector<double>& x) const {
  GaitEvaluation r;
  const double refused = settings_.fall_cost + settings_.fall_cost_per_stride * settings_.strides;
  try {
    const CoupledGaitModel model(model_options(x));
    const Completion start = complete_eq18(model, eta(x));
    if (!start.ok) {
      r.outcome = Outcome::invalid_start;
      r.message = "no start: " + start.message;
      r.cost = refused;
      return r;
    }
    WalkSettings ws = model.walk_settings();
    ws.max_time = settings_.max_time_per_stride * settings_.strides;
    const WalkResult walk = simulate_walk(model, start.y, settings_.strides, ws);
    r.outcome = walk.outcome;
    r.message = walk.message;
    r.strides = static_cast<int>(walk.gait.strides.size());
    r.quality = assess_gait(walk.run.trajectory, walk.gait, measured_, quality_);
    r.periodicity = std::numeric_limits<double>::quiet_NaN();
    if (r.strides >= 2) {
      std::vector<double> y_last, y_prev;
      const auto& st = walk.gait.strides;
      if (state_at(model, walk.run.trajectory, st.back().t_start, y_prev) &&
          state_at(model, walk.run.trajectory, st.back().t_end, y_last))
        r.periodicity = (scaled_eq18(model, y_last) - scaled_eq18(model, y_prev)).norm();
    }
    if (!std::isfinite(r.periodicity)) r.periodicity = 1.0;
    r.cost = cost(r.quality, walk, r.periodicity);
  } catch (const ParameterError& e) {
    r.outcome = Outcome::invalid_start;
    r.message = std::string("refused: ") + e.what();  // e.g. a CPG network that does not oscillate
    r.cost = refused;
  }
  return r;
}

std::string GaitSearchProblem::cpg_file_text(const std::vector<double>& x, const std::string& header) const {
  return rewritten(cpg_path(), "", base_cpg_, x, header);
}

std::string GaitSearchProblem::contact_file_text(const std::vector<double>& x, const std::string& header) const {
  for (const auto& f : settings_.free)
    if (is_contact(f.name)) return rewritten(params_dir_ + "/contact.yaml", kContactPrefix, base_contact_, x, header);
  return "";
}

// `path` with the value of every free entry named <prefix><name> replaced by x (comments, order
// and units kept; the note says where the value came from).
std::string GaitSearchProblem::rewritten(const std::string& path, const std::string& prefix, const ParameterSet& base,
                                         const std::vector<double>& x, const std::string& header) const {
  std::ifstream in(path);
  if (!in) throw ParameterError("cannot read '" + path + "'");
  const std::string base_name = path.substr(path.find_last_of('/') + 1);
  std::ostringstream out;
  out << header;
  std::string line;
  while (std::getline(in, line)) {
    for (std::size_t i = 0; i < settings_.free.size(); ++i) {
      const auto& f = settings_.free[i];
      if (!(prefix.empty() ? is_cpg_constant(f.name) : f.name.rfind(prefix, 0) == 0)) continue;
      const std::string name = f.name.substr(prefix.size());
      if (line.rfind(name + ":", 0) != 0) continue;
      const std::size_t v = line.find("value:");
      const std::size_t end = line.find(',', v);
      if (v == std::string::npos || end == std::string::npos) throw ParameterError(path + ": cannot rewrite the entry '" + name + "'");
      line = line.substr(0, v) + "value: " + format_field(x[i]) + line.substr(end);
      const std::size_t note = line.find("note: \"");
      char was[64];
      std::snprintf(was, sizeof was, "%.6g", base.get(name, f.unit));
      if (note != std::string::npos) line.insert(note + 7, "human-like gait search (" + base_name + ": " + was + "). ");
    }
    out << line << "\n";
  }
  return out.str();
}

}  // namespace gait
