#include "runtime/walker/subject_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "runtime/mechanics/force_elements.hpp"
#include "runtime/mechanics/leg_length.hpp"

namespace gait {

Anthropometry Anthropometry::from(const ParameterSet& p) {
  Anthropometry a;
  a.source = p.source();
  a.reference_height = p.get_positive("reference_height", "m");
  a.reference_body_mass = p.get_positive("reference_body_mass", "kg");
  a.trunk_mass = p.get_positive("trunk_mass_fraction", "1");
  a.thigh_length = p.get_positive("thigh_length_fraction", "1");
  a.shank_length = p.get_positive("shank_length_fraction", "1");
  a.foot_length = p.get_positive("foot_length_fraction", "1");
  a.thigh_mass = p.get_positive("thigh_mass_fraction", "1");
  a.shank_mass = p.get_positive("shank_mass_fraction", "1");
  a.foot_mass = p.get_positive("foot_mass_fraction", "1");
  a.thigh_com = p.get_positive("thigh_com_fraction", "1");
  a.shank_com = p.get_positive("shank_com_fraction", "1");
  a.thigh_gyration = p.get_positive("thigh_gyration_fraction", "1");
  a.shank_gyration = p.get_positive("shank_gyration_fraction", "1");
  a.foot_gyration = p.get_positive("foot_gyration_fraction", "1");
  a.stump_mass = p.get_positive("stump_mass", "kg");
  a.stump_com = p.get_positive("stump_com", "m");
  a.stump_inertia = p.get_positive("stump_inertia", "kg m^2");
  a.height_min = p.get_positive("height_min", "m");
  a.height_max = p.get_positive("height_max", "m");
  a.body_mass_min = p.get_positive("body_mass_min", "kg");
  a.body_mass_max = p.get_positive("body_mass_max", "kg");
  if (!(a.height_min < a.height_max)) throw ParameterError(a.source + ": height_min must be below height_max");
  if (!(a.body_mass_min < a.body_mass_max)) throw ParameterError(a.source + ": body_mass_min must be below body_mass_max");
  if (!(a.trunk_mass + a.thigh_mass + a.shank_mass + a.foot_mass < 1))
    throw ParameterError(a.source + ": the trunk and leg mass fractions must sum to less than 1");
  return a;
}

Subject Subject::load(const std::string& path, const Anthropometry& a) {
  const ParameterSet p = ParameterSet::load(path);
  for (const char* name : {"height", "body_mass"})
    if (!p.has(name))
      throw ParameterError(path + ": a subject file needs height [m] and body_mass [kg] (the person the body is scaled "
                                  "to), and has no '" + std::string(name) + "'");
  Subject s;
  s.source = path;
  s.height = p.get("height", "m");
  s.body_mass = p.get("body_mass", "kg");
  char range[160];
  if (!(s.height >= a.height_min && s.height <= a.height_max)) {
    std::snprintf(range, sizeof range, "height %g m is outside [%g, %g] m (%s)", s.height, a.height_min, a.height_max,
                  a.source.c_str());
    throw ParameterError(p.where("height") + ": " + range);
  }
  if (!(s.body_mass >= a.body_mass_min && s.body_mass <= a.body_mass_max)) {
    std::snprintf(range, sizeof range, "body_mass %g kg is outside [%g, %g] kg (%s)", s.body_mass, a.body_mass_min,
                  a.body_mass_max, a.source.c_str());
    throw ParameterError(p.where("body_mass") + ": " + range);
  }
  return s;
}

std::vector<BodyParameter> winter_segments(const Anthropometry& a, double H, double M) {
  const double l_t1 = a.thigh_length * H, l_s1 = a.shank_length * H, l_f1 = a.foot_length * H;
  const double m_t1 = a.thigh_mass * M, m_s1 = a.shank_mass * M, m_f1 = a.foot_mass * M;
  auto inertia = [](double m, double gyration) { return m * gyration * gyration; };
  // The stump scales from the reference subject's: mass with M, length with the thigh, inertia with M l^2.
  const double mass_ratio = M / a.reference_body_mass, length_ratio = l_t1 / (a.thigh_length * a.reference_height);
  return {
      {"m_trunk", a.trunk_mass * M, "kg"},
      {"l_t1", l_t1, "m"},
      {"m_t1", m_t1, "kg"},
      {"c_t1", a.thigh_com * l_t1, "m"},
      {"I_t1", inertia(m_t1, a.thigh_gyration * l_t1), "kg m^2"},
      {"l_s1", l_s1, "m"},
      {"m_s1", m_s1, "kg"},
      {"c_s1", a.shank_com * l_s1, "m"},
      {"I_s1", inertia(m_s1, a.shank_gyration * l_s1), "kg m^2"},
      {"l_f1", l_f1, "m"},
      {"m_f1", m_f1, "kg"},
      {"I_f1", inertia(m_f1, a.foot_gyration * l_f1), "kg m^2"},
      {"m_st", a.stump_mass * mass_ratio, "kg"},
      {"c_st", a.stump_com * length_ratio, "m"},
      {"I_st", a.stump_inertia * mass_ratio * length_ratio * length_ratio, "kg m^2"},
  };
}

double body_mass_of(const MultibodySystem& system) {
  double m = 0;
  std::vector<std::string> seen;
  for (const auto& sub : system.subsystems())
    for (int k = 0; k < sub.model->n_params; ++k) {
      if (std::string(sub.model->param_units[k]) != "kg") continue;
      if (std::find(seen.begin(), seen.end(), sub.model->param_names[k]) != seen.end()) continue;
      seen.push_back(sub.model->param_names[k]);
      m += sub.params[k];
    }
  return m;
}

SubjectBody scale_body(const Subject& subject, const Anthropometry& a, const std::string& prosthesis_model_name,
                       const std::string& params_dir) {
  const std::string dir = params_dir.empty() ? default_params_dir() : params_dir;
  SubjectBody b;
  b.subject = subject;
  b.prosthesis_model = prosthesis_model_name;
  // The prosthesis as the walker builds it: its description with the constants file's overrides.
  MultibodySystem prosthesis(std::vector<const ModelDescriptor*>{&prosthesis_model(prosthesis_model_name)});
  prosthesis.apply_parameters(prosthesis_constants(dir, prosthesis_model_name));
  b.prosthesis_mass = body_mass_of(prosthesis);
  // The intact-equivalent mass: the model's total mass is the measured body mass (header).
  const double per_kg = a.trunk_mass + a.thigh_mass + a.shank_mass + a.foot_mass + a.stump_mass / a.reference_body_mass;
  b.intact_mass = (subject.body_mass - b.prosthesis_mass) / per_kg;
  if (!(b.intact_mass > 0))
    throw ParameterError(subject.source + ": body_mass " + std::to_string(subject.body_mass) +
                         " kg is not more than the prosthesis' own " + std::to_string(b.prosthesis_mass) + " kg");
  b.parameters = winter_segments(a, subject.height, b.intact_mass);
  b.hip_to_ankle = (a.thigh_length + a.shank_length) * subject.height;
  b.leg_length_scale = match_prosthetic_leg_length(prosthesis, b.hip_to_ankle);
  for (const char* name : prosthetic_leg_length_parameters()) b.parameters.push_back({name, prosthesis.parameter(name), "m"});
  return b;
}

SubjectBody load_subject_body(const std::string& subject_file, const std::string& prosthesis_model_name,
                              const std::string& params_dir) {
  const std::string dir = params_dir.empty() ? default_params_dir() : params_dir;
  const Anthropometry a = Anthropometry::from(load_params(dir, "anthropometry.yaml"));
  return scale_body(Subject::load(subject_file, a), a, prosthesis_model_name, dir);
}

void SubjectBody::apply(MultibodySystem& system) const {
  for (const BodyParameter& p : parameters) system.set_parameter(p.name, p.value, p.unit);
}

nlohmann::json SubjectBody::to_json() const {
  nlohmann::json j;
  j["subject_file"] = subject.source;
  j["height_m"] = subject.height;
  j["body_mass_kg"] = subject.body_mass;
  j["intact_equivalent_mass_kg"] = intact_mass;
  j["prosthesis_model"] = prosthesis_model;
  j["prosthesis_mass_kg"] = prosthesis_mass;
  j["hip_to_ankle_m"] = hip_to_ankle;
  j["prosthetic_leg_length_scale"] = leg_length_scale;
  nlohmann::json p;
  for (const BodyParameter& e : parameters) p[e.name] = {{"value", e.value}, {"unit", e.unit}};
  j["parameters"] = p;
  j["scaling"] = "Winter (2009) Table 4.1, params/anthropometry.yaml; intact-equivalent mass so that the model's total "
                 "mass is the measured body mass; socket and pylon fitted to the healthy hip-to-ankle length";
  return j;
}

std::string SubjectBody::describe() const {
  char s[320];
  std::snprintf(s, sizeof s,
                "body of %s: %.3f m, %.2f kg measured (intact-equivalent %.2f kg, prosthesis %.3f kg), hip to ankle %.4f m, "
                "socket and pylon x %.5f",
                subject.source.c_str(), subject.height, subject.body_mass, intact_mass, prosthesis_mass, hip_to_ankle,
                leg_length_scale);
  return s;
}

std::shared_ptr<const SubjectBody> subject_body_option(const std::string& subject_file, const std::string& prosthesis_model,
                                                       const std::string& params_dir) {
  if (subject_file.empty()) return nullptr;
  return std::make_shared<const SubjectBody>(load_subject_body(subject_file, prosthesis_model, params_dir));
}

nlohmann::json body_json(const SubjectBody* body) {
  return body ? body->to_json() : nlohmann::json("default (models/healthy.yaml, MODEL.md 'Body parameters')");
}

}  // namespace gait
