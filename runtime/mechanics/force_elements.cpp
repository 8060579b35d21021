#include "runtime/mechanics/force_elements.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <sstream>

#include "runtime/mechanics/kernel_evaluation.hpp"
#include "runtime/mechanics/model_loading.hpp"


namespace gait {

ContactParameters ContactParameters::from(const ParameterSet& set) {
  ContactParameters p;
  p.stiffness = set.get_positive("contact_stiffness", "N/m");
  p.damping = set.get_nonnegative("contact_damping", "N s/m");
  p.friction = set.get_nonnegative("friction_coefficient", "1");
  p.smoothing_normal = set.get_positive("smoothing_normal", "1/m");
  p.smoothing_friction = set.get_positive("smoothing_friction", "s/m");
  p.allow_adhesion = set.get("allow_adhesion", "1") != 0;
  return p;
}

GroundContact::GroundContact(const MultibodySystem& system, const std::string& point, ContactParameters params)
    : name_(point), point_(system.point(point)), n_(system.n_coords()), p_(params) {}

double GroundContact::normal_force(const ContactParameters& p, double y, double yd) {
  // Eq. (3) corrected: the smoothed step (1/2 - atan(C1 y)/pi) switches the Kelvin-Voigt force on
  // below the ground; the leading minus makes it push up (y < 0 gives a positive force).
  const double spring_damper = p.stiffness * y + p.damping * yd;
  // The step is in [0, 1], so F_N has the sign of -(K_N y + chi_N y'): without adhesion a
  // non-negative spring-damper force is clipped to 0 (no pulling at lift-off), and a foot in the
  // air, or leaving the ground faster than its spring returns, costs no atan.
  if (!p.allow_adhesion && spring_damper >= 0) return 0;
  return -spring_damper * (0.5 - std::atan(p.smoothing_normal * y) / M_PI);
}

void GroundContact::contact_force(const ContactParameters& p, double y, double xd, double yd, double& normal,
                                  double& friction) {
  normal = normal_force(p, y, yd);
  friction = normal == 0 ? 0 : -(2.0 / M_PI) * std::atan(p.smoothing_friction * xd) * p.friction * normal;  // Eq. (4)
}

void GroundContact::apply(const ForceContext& c, double* Q, double* outputs) const {
  const Kinematics& k = *c.k;
  double normal, friction;
  contact_force(p_, k.r[2 * point_ + 1], k.v[2 * point_], k.v[2 * point_ + 1], normal, friction);
  const double* Jx = &k.J[(2 * point_) * n_];
  const double* Jy = &k.J[(2 * point_ + 1) * n_];
  if (normal != 0)
    for (int i = 0; i < n_; ++i) Q[i] += Jx[i] * friction + Jy[i] * normal;
  if (outputs) outputs[0] = normal, outputs[1] = friction;
}

// Derivatives of the contact law, with s(y) = 1/2 - atan(C1 y)/pi, s'(y) = -C1 / (pi (1 + C1^2 y^2)):
//   dF_N/dy  = -K_N s - (K_N y + chi_N yd) s',   dF_N/dyd = -chi_N s   (both 0 where F_N is clipped),
//   dF_f/dxd = -(2/pi) mu F_N C2 / (1 + C2^2 xd^2),   dF_f/dF_N = -(2/pi) atan(C2 xd) mu.
void GroundContact::normal_force_derivatives(const ContactParameters& p, double y, double yd, double normal,
                                             double& dN_dy, double& dN_dyd) {
  if (normal == 0) {  // clipped (or exactly at the switch)
    dN_dy = dN_dyd = 0;
    return;
  }
  const double sw = 0.5 - std::atan(p.smoothing_normal * y) / M_PI;
  const double dsw = -p.smoothing_normal / (M_PI * (1 + p.smoothing_normal * p.smoothing_normal * y * y));
  dN_dy = -p.stiffness * sw - (p.stiffness * y + p.damping * yd) * dsw;
  dN_dyd = -p.damping * sw;
}

bool GroundContact::add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const {
  const Kinematics& k = *c.k;
  const int n = n_;
  const double y = k.r[2 * point_ + 1], xd = k.v[2 * point_], yd = k.v[2 * point_ + 1];
  double normal, friction;
  contact_force(p_, y, xd, yd, normal, friction);
  if (normal == 0) return true;  // clipped (or exactly at the switch): no force, no derivative
  double dN_dy, dN_dyd;
  normal_force_derivatives(p_, y, yd, normal, dN_dy, dN_dyd);
  const double C2 = p_.smoothing_friction;
  const double dF_dxd = -(2.0 / M_PI) * p_.friction * normal * C2 / (1 + C2 * C2 * xd * xd);
  const double dF_dN = -(2.0 / M_PI) * std::atan(C2 * xd) * p_.friction;
  const double* Jx = &k.J[(2 * point_) * n];
  const double* Jy = &k.J[(2 * point_ + 1) * n];
  const double* Hx = &c.dk->Hr[(2 * point_) * n * n];
  const double* Hy = &c.dk->Hr[(2 * point_ + 1) * n * n];
  for (int j = 0; j < n; ++j) {
    double dvx = 0, dvy = 0;  // d v / d q_j = sum_i dJ_i/dq_j qd_i
    for (int i = 0; i < n; ++i) dvx += Hx[i * n + j] * c.qd[i], dvy += Hy[i * n + j] * c.qd[i];
    const double dN_q = dN_dy * Jy[j] + dN_dyd * dvy, dF_q = dF_dxd * dvx + dF_dN * dN_q;
    const double dN_qd = dN_dyd * Jy[j], dF_qd = dF_dxd * Jx[j] + dF_dN * dN_qd;
    for (int i = 0; i < n; ++i) {
      dQ_dq[i * n + j] += Hx[i * n + j] * friction + Hy[i * n + j] * normal + Jx[i] * dF_q + Jy[i] * dN_q;
      dQ_dqd[i * n + j] += Jx[i] * dF_qd + Jy[i] * dN_qd;
    }
  }
  return true;
}

std::vector<std::string> GroundContact::output_names() const { return {name_ + "_normal", name_ + "_friction"}; }

LinearSpringDamper::LinearSpringDamper(const MultibodySystem& system, const std::string& force_element,
                                       double stiffness, double damping, double rest_length)
    : element_(force_element), force_(system.force(force_element)), n_(system.n_coords()), k_(stiffness),
      c_(damping), l0_(rest_length) {
  check_range(force_element + " stiffness k [N/m]", stiffness, 0, 1e9);
  check_range(force_element + " damping c [N s/m]", damping, 0, 1e9);
  check_range(force_element + " rest length l0 [m]", rest_length, 1e-6, 10);
}

void LinearSpringDamper::apply(const ForceContext& c, double* Q, double* outputs) const {
  const Kinematics& k = *c.k;
  const double* grad = &k.dl[force_ * n_];
  double rate = 0;
  for (int i = 0; i < n_; ++i) rate += grad[i] * c.qd[i];
  const double force = -k_ * (k.l[force_] - l0_) - c_ * rate;  // Eq. (7)
  for (int i = 0; i < n_; ++i) Q[i] += force * grad[i];          // virtual work, Eq. (8)
  if (outputs) outputs[0] = k.l[force_], outputs[1] = force;
}

// Q = F dl/dq with F = -k (l - l0) - c dl/dq . qd:
//   dQ_i/dq_j = dF/dq_j dl_i + F d^2l/dq_i dq_j,  dF/dq_j = -k dl_j - c sum_m d^2l/dq_m dq_j qd_m,
//   dQ_i/dqd_j = -c dl_j dl_i.
bool LinearSpringDamper::add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const {
  const Kinematics& k = *c.k;
  const int n = n_;
  const double* grad = &k.dl[force_ * n];
  const double* H = &c.dk->Hl[force_ * n * n];
  double rate = 0;
  for (int i = 0; i < n; ++i) rate += grad[i] * c.qd[i];
  const double force = -k_ * (k.l[force_] - l0_) - c_ * rate;
  for (int j = 0; j < n; ++j) {
    double drate = 0;
    for (int m = 0; m < n; ++m) drate += H[m * n + j] * c.qd[m];
    const double dF = -k_ * grad[j] - c_ * drate;
    for (int i = 0; i < n; ++i) {
      dQ_dq[i * n + j] += dF * grad[i] + force * H[i * n + j];
      dQ_dqd[i * n + j] += -c_ * grad[j] * grad[i];
    }
  }
  return true;
}

JointSpring::JointSpring(const MultibodySystem& system, const std::string& joint, JointSpringParameters params)
    : name_(joint), joint_(system.joint(joint)), n_(system.n_coords()), p_(params) {
  if (!(p_.lower < p_.upper)) throw ParameterError("joint '" + joint + "': range lower limit must be below the upper");
  if (!(p_.stop_damping_depth >= 0)) throw ParameterError("joint '" + joint + "': stop damping depth must be >= 0");
}

// One-sided stop (MODEL.md "Hydraulic cylinder", the law every joint stop uses): with the
// penetration d >= 0 past the limit, tau = max(0, k_s d + c_s min(d / d_s, 1) dd/dt). The damping
// ramps in over the first d_s of penetration, so the torque is continuous when the stop engages
// (a damping switched on at d = 0 is a jump of c_s dd/dt); max(0, .) keeps the stop from pulling
// the joint back while it leaves. Returns the torque magnitude and, when asked, its derivatives
// by d and by dd/dt (0 where the max clips).
double JointSpring::stop_torque(double d, double d_rate, double* by_d, double* by_rate) const {
  if (by_d) *by_d = 0, *by_rate = 0;
  if (!(d > 0)) return 0;
  const bool ramping = p_.stop_damping_depth > 0 && d < p_.stop_damping_depth;
  const double share = ramping ? d / p_.stop_damping_depth : 1.0;
  const double tau = p_.stop_stiffness * d + p_.stop_damping * share * d_rate;
  if (tau <= 0) return 0;
  if (by_d) {
    *by_d = p_.stop_stiffness + (ramping ? p_.stop_damping * d_rate / p_.stop_damping_depth : 0.0);
    *by_rate = p_.stop_damping * share;
  }
  return tau;
}

double JointSpring::torque(double theta, double rate) const {
  double tau = -p_.stiffness * (theta - p_.neutral) - p_.damping * rate;
  tau += stop_torque(p_.lower - theta, -rate, nullptr, nullptr);  // lower stop pushes theta up
  tau -= stop_torque(theta - p_.upper, rate, nullptr, nullptr);   // upper stop pushes it down
  return tau;
}

void JointSpring::torque_derivatives(double theta, double rate, double& d_theta, double& d_rate) const {
  d_theta = -p_.stiffness;
  d_rate = -p_.damping;
  double by_d, by_rate;
  // Lower: tau += s(d, dd) with d = lower - theta, dd = -rate: dtau/dtheta = -s_d, dtau/drate = -s_dd.
  stop_torque(p_.lower - theta, -rate, &by_d, &by_rate);
  d_theta -= by_d, d_rate -= by_rate;
  // Upper: tau -= s(d, dd) with d = theta - upper, dd = rate.
  stop_torque(theta - p_.upper, rate, &by_d, &by_rate);
  d_theta -= by_d, d_rate -= by_rate;
}

// Q = tau G: dQ_i/dq_j = (tau_theta G_j + tau_rate sum_m d^2theta/dq_m dq_j qd_m) G_i + tau d^2theta/dq_i dq_j,
// dQ_i/dqd_j = tau_rate G_j G_i.
bool JointSpring::add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const {
  const Kinematics& k = *c.k;
  const int n = n_;
  const double theta = k.theta[joint_], rate = k.theta_rate[joint_];
  const double tau = torque(theta, rate);
  double d_theta, d_rate;
  torque_derivatives(theta, rate, d_theta, d_rate);
  const double* G = &k.G[joint_ * n];
  const double* H = &c.dk->HG[joint_ * n * n];
  for (int j = 0; j < n; ++j) {
    double drate = 0;
    for (int m = 0; m < n; ++m) drate += H[m * n + j] * c.qd[m];
    const double dtau = d_theta * G[j] + d_rate * drate;
    for (int i = 0; i < n; ++i) {
      dQ_dq[i * n + j] += dtau * G[i] + tau * H[i * n + j];
      dQ_dqd[i * n + j] += d_rate * G[j] * G[i];
    }
  }
  return true;
}

void JointSpring::apply(const ForceContext& c, double* Q, double* outputs) const {
  const Kinematics& k = *c.k;
  const double tau = torque(k.theta[joint_], k.theta_rate[joint_]);
  const double* G = &k.G[joint_ * n_];
  for (int i = 0; i < n_; ++i) Q[i] += tau * G[i];
  if (outputs) outputs[0] = tau;
}

WeightActivatedDamper::WeightActivatedDamper(const MultibodySystem& system, const std::string& joint,
                                             const std::string& load_point, double damping, double engage_depth)
    : name_(joint), joint_(system.joint(joint)), point_(system.point(load_point)), n_(system.n_coords()),
      damping_(damping), depth_(engage_depth) {
  if (!(damping_ >= 0)) throw ParameterError("joint '" + joint + "': stance damping must be >= 0");
  if (!(depth_ > 0)) throw ParameterError("joint '" + joint + "': stance engage depth must be > 0");
}

double WeightActivatedDamper::engagement(double height) const { return 0.5 * (1 - std::tanh(height / depth_ + 2)); }

void WeightActivatedDamper::apply(const ForceContext& c, double* Q, double* outputs) const {
  const Kinematics& k = *c.k;
  const double tau = -damping_ * engagement(k.r[2 * point_ + 1]) * k.theta_rate[joint_];
  const double* G = &k.G[joint_ * n_];
  for (int i = 0; i < n_; ++i) Q[i] += tau * G[i];
  if (outputs) outputs[0] = tau;
}

namespace {

// The constants of passive element e of `model`, by law field (passive_element_fields).
struct ElementConstants {
  const ModelDescriptor& model;
  int element;
  const ParameterSet& file;
  const char* name() const { return model.passive_element_names[element]; }
  // The parameter-file entry that field `field` names, or null if the description gives none.
  const char* entry(const char* field) const {
    for (int i = model.passive_element_offsets[element]; i < model.passive_element_offsets[element + 1]; ++i)
      if (std::string(model.passive_element_fields[i]) == field) return model.passive_element_parameters[i];
    return nullptr;
  }
  bool has(const char* field) const { return entry(field) != nullptr; }
  enum Sign { any, nonnegative, positive };
  double get(const char* field, const char* unit, Sign sign, double absent) const {
    const char* name = entry(field);
    if (!name) return absent;
    if (!file.has(name))
      throw ParameterError(file.source() + ": missing parameter '" + name + "' [" + unit + "], the " + field +
                           " of passive element '" + this->name() + "' (" + model.source + ")");
    return sign == positive ? file.get_positive(name, unit) : sign == nonnegative ? file.get_nonnegative(name, unit)
                                                                                 : file.get(name, unit);
  }
};

std::shared_ptr<const ForceElement> bind_passive_element(const MultibodySystem& system, const ElementConstants& e) {
  const std::string law = e.model.passive_element_laws[e.element];
  const std::string target = e.model.passive_element_targets[e.element];
  using S = ElementConstants::Sign;
  if (law == "linear_spring_damper")  // Eqs. (7-8) along a force element
    return std::make_shared<LinearSpringDamper>(system, target, e.get("stiffness", "N/m", S::positive, 0),
                                               e.get("damping", "N s/m", S::nonnegative, 0),
                                               e.get("rest_length", "m", S::positive, 0));
  if (law == "joint_spring") {
    JointSpringParameters j;
    j.stiffness = e.get("stiffness", "N m/rad", S::nonnegative, 0);
    j.damping = e.get("damping", "N m s/rad", S::nonnegative, 0);
    j.neutral = e.get("neutral", "rad", S::any, 0);
    j.lower = e.get("lower", "rad", S::any, j.lower);
    j.upper = e.get("upper", "rad", S::any, j.upper);
    if (e.has("lower") || e.has("upper")) {  // a stop needs its spring, damping and ramp depth
      for (const char* field : {"stop_stiffness", "stop_damping", "stop_damping_depth"})
        if (!e.has(field))
          throw ParameterError(std::string(e.model.source) + ": passive element '" + e.name() +
                               "' has a range but no '" + field + "'");
      j.stop_stiffness = e.get("stop_stiffness", "N m/rad", S::positive, 0);
      j.stop_damping = e.get("stop_damping", "N m s/rad", S::nonnegative, 0);
      j.stop_damping_depth = e.get("stop_damping_depth", "rad", S::positive, 0);
    }
    return std::make_shared<JointSpring>(system, target, j);
  }
  if (law == "weight_activated_damper")  // the load point is a point of the description, not a constant
    return std::make_shared<WeightActivatedDamper>(system, target, e.entry("load_point"),
                                                   e.get("damping", "N m s/rad", S::nonnegative, 0),
                                                   e.get("engage_depth", "m", S::positive, 0));
  throw ParameterError(std::string(e.model.source) + ": passive element '" + e.name() + "' has the unknown law '" +
                       law + "'");
}

}  // namespace

ForceList passive_elements(const MultibodySystem& system, const ModelDescriptor& model, const ParameterSet& constants) {
  ForceList out;
  for (int e = 0; e < model.n_passive_elements; ++e)
    out.push_back(bind_passive_element(system, {model, e, constants}));
  return out;
}

namespace {
bool is_prosthesis_model(const ModelDescriptor* m) {
  if (!m || !*m->knee_stiffness) return false;
  for (int b = 0; b < m->n_bodies; ++b)
    if (std::string(m->body_subsystems[b]) != m->body_subsystems[0]) return false;
  return true;
}
}  // namespace

// The names the experiment and the walker bind a prosthesis by (docs/prosthesis.md, "What a
// prosthesis description must name"); ParameterError listing those `model` lacks.
void check_prosthesis_interface(const ModelDescriptor& model, const std::string& file) {
  std::string missing;
  const auto require = [&](const char* kind, const char* const* names, int n, std::initializer_list<const char*> wanted) {
    for (const char* w : wanted)
      if (descriptor_index(names, n, w) < 0) missing += std::string(missing.empty() ? "" : ", ") + kind + " " + w;
  };
  require("coordinate", model.coord_names, model.n_coords, {"x", "y", "a2", "a22", "b2"});
  require("point", model.point_names, model.n_points, {"H", "ankle2", "heel2", "toe2"});
  require("joint", model.joint_names, model.n_joints, {"knee2", "ankle2"});
  require("parameter", model.param_names, model.n_params, {"l_t2", "c_t2", "l_s2", "c_s2"});
  if (!*model.knee_stiffness) missing += std::string(missing.empty() ? "" : ", ") + "a knee_fit section";
  for (int b = 0; b < model.n_bodies; ++b)
    if (std::string(model.body_subsystems[b]) != model.body_subsystems[0]) {
      missing += std::string(missing.empty() ? "" : ", ") + "one subsystem for all bodies";
      break;
    }
  if (!missing.empty())
    throw ParameterError("--model " + file + ": model '" + model.name + "' is not a prosthesis the experiment and the "
                         "walker can bind: it lacks " + missing + " (docs/prosthesis.md)");
}

const ModelDescriptor& prosthesis_model(const std::string& name) {
  if (is_description_path(name)) {  // a description of the user's, compiled and loaded at run time
    const ModelDescriptor& loaded = load_model_description(name);
    check_prosthesis_interface(loaded, name);
    return loaded;
  }
  const ModelDescriptor* model = gait_generated::find_model(name.c_str());
  if (is_prosthesis_model(model)) return *model;
  std::string known;
  for (int m = 0; m < gait_generated::n_models; ++m)
    if (is_prosthesis_model(gait_generated::all_models[m]))
      known += std::string(known.empty() ? "" : ", ") + gait_generated::all_models[m]->name;
  throw ParameterError("--model '" + name + "' is not a generated prosthesis model (a description with a knee_fit "
                       "section); known: " + known + ", or a description file PATH.yaml");
}

std::string prosthesis_constants_file(const std::string& params_dir, const std::string& model) {
  const std::filesystem::path dir(params_dir);
  if (!is_description_path(model)) return (dir / (model + ".yaml")).string();
  // A description file: its stem's constants, else those of the model it names (a copy of
  // models/prosthesis.yaml with another geometry keeps `model: prosthesis`, and its constants).
  const std::string stem_file = (dir / (std::filesystem::path(model).stem().string() + ".yaml")).string();
  std::error_code ec;
  if (std::filesystem::exists(stem_file, ec)) return stem_file;
  const std::string named_file = (dir / (std::string(prosthesis_model(model).name) + ".yaml")).string();
  return std::filesystem::exists(named_file, ec) ? named_file : stem_file;
}

ParameterSet prosthesis_constants(const std::string& params_dir, const std::string& model) {
  const std::string file = prosthesis_constants_file(params_dir, model);
  std::error_code ec;
  if (!is_description_path(model) || std::filesystem::exists(file, ec))
    return load_params(params_dir, std::filesystem::path(file).filename().string());
  // A description of the user's without a constants file (neither its stem's nor its model
  // name's): its own parameters' defaults, among which the passive elements' constants must be.
  const ModelDescriptor& d = prosthesis_model(model);
  ParameterSet defaults("the parameter defaults of " + model + " (no " + file + ")");
  for (int i = 0; i < d.n_params; ++i) defaults.set(d.param_names[i], d.param_defaults[i], d.param_units[i]);
  return defaults;
}

const ModelDescriptor& knee_model(const MultibodySystem& system) {
  for (const Subsystem& s : system.subsystems())
    if (*s.model->knee_stiffness) return *s.model;
  throw ParameterError("no subsystem of the model has a knee (a description with 'knee_fit: {k: ..., c: ...}')");
}

double checked_knee_stiffness(const std::string& option, double k) {
  if (!(std::isfinite(k) && k > kKneeStiffnessRange.lower && k <= kKneeStiffnessRange.upper)) {
    std::ostringstream os;
    os << option << " = " << k << ": a knee stiffness must be above 0 and at most " << kKneeStiffnessRange.upper
       << " (N/m for the four-bar's cylinder, N m/rad for the single-axis knee)";
    throw ParameterError(os.str());
  }
  return k;
}

double checked_knee_damping(const std::string& option, double c) {
  if (!(std::isfinite(c) && c >= kKneeDampingRange.lower && c <= kKneeDampingRange.upper)) {
    std::ostringstream os;
    os << option << " = " << c << ": a knee damping must lie in [0, " << kKneeDampingRange.upper
       << "] (N s/m for the four-bar's cylinder, N m s/rad for the single-axis knee)";
    throw ParameterError(os.str());
  }
  return c;
}

ParameterSet with_knee_constants(const ModelDescriptor& knee, const ParameterSet& p, double k, double c) {
  ParameterSet constants = p;
  if (k > 0) constants.set(knee.knee_stiffness, k, p.unit(knee.knee_stiffness));
  if (c >= 0) constants.set(knee.knee_damping, c, p.unit(knee.knee_damping));
  return constants;
}

ForceList prosthesis_passive_elements(const MultibodySystem& system, const ParameterSet& p, double k, double c) {
  const ModelDescriptor& model = knee_model(system);
  if (k <= 0 && c < 0) return passive_elements(system, model, p);
  return passive_elements(system, model, with_knee_constants(model, p, k, c));
}

ForceList subsystem_passive_elements(const MultibodySystem& system, const std::string& model_name,
                                     const ParameterSet& constants) {
  for (const Subsystem& s : system.subsystems())
    if (s.model->name == model_name) return passive_elements(system, *s.model, constants);
  throw ParameterError("the model has no " + model_name + " subsystem");
}

FootPoints foot_of(const ModelDescriptor& model) {
  if (model.n_foot_points != 2)
    throw ParameterError(std::string(model.source) + ": the description of '" + model.name + "' draws " +
                         std::to_string(model.n_foot_points) + " foot points (drawing: foot), a foot needs two: heel, toe");
  return {model.foot_points[0], model.foot_points[1]};
}

std::vector<FootPoints> feet(const MultibodySystem& system) {
  std::vector<FootPoints> out;
  for (const Subsystem& s : system.subsystems())
    if (s.model->n_foot_points > 0) out.push_back(foot_of(*s.model));
  return out;
}

std::vector<std::string> foot_contact_points(const MultibodySystem& system) {
  std::vector<std::string> points;
  for (const FootPoints& f : feet(system)) points.insert(points.end(), {f.heel, f.toe});
  return points;
}

ForceList ground_contacts(const MultibodySystem& system, const std::vector<std::string>& points,
                          const ContactParameters& params) {
  ForceList out;
  for (const auto& p : points) out.push_back(std::make_shared<GroundContact>(system, p, params));
  return out;
}

}  // namespace gait
