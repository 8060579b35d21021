// Force elements: each turns the current kinematics into generalized forces Q (virtual work,
// Q = J' F for a force F at a point, Q = tau * d theta/dq for a joint torque, Q = F' dl/dq for a
// force along a line). Each has its constants in a parameter file (params/*.yaml) and reports
// the numbers users plot (contact normal/friction forces, cylinder force, stop torques).
// Elements may carry internal states integrated with the mechanics (the CPG).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "runtime/mechanics/multibody.hpp"

namespace gait {

struct ForceContext {
  double t = 0;
  const double* q = nullptr;   // (n) coordinates z
  const double* qd = nullptr;  // (n) rates
  const Kinematics* k = nullptr;
  const double* state = nullptr;  // this element's internal states (state_size()), else null
  const KinematicsDerivatives* dk = nullptr;  // second derivatives (only in add_jacobian)
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  // Adds the generalized force to Q (n). When `outputs` is not null, writes output_names().size()
  // reported values there.
  virtual void apply(const ForceContext& c, double* Q, double* outputs) const = 0;
  virtual std::vector<std::string> output_names() const { return {}; }
  // The points whose kinematics (Kinematics::r, v and the Jacobian rows J) this element reads,
  // in apply() or in its Jacobian methods: the dynamics' workspace assembles only the rows its
  // elements declare, and the right-hand side may compute no other point (their r, v are NaN).
  virtual std::vector<int> jacobian_points() const { return {}; }
  virtual int state_size() const { return 0; }
  virtual void initial_state(double* /*s*/) const {}
  virtual void state_derivatives(const ForceContext& /*c*/, double* /*ds*/) const {}
  // The analytic derivative of the generalized force: adds dQ/dq and dQ/dqd (n x n row-major,
  // [i * n + j] = dQ_i / d z_j, resp. / d zd_j) at the state of c, whose c.dk holds the second
  // derivatives of the kinematics. Returns false when the element has none (the default):
  // ConstrainedDynamics::jacobian then differences its Q and its internal state rates
  // numerically. Elements with internal states always take that route.
  virtual bool add_jacobian(const ForceContext& /*c*/, double* /*dQ_dq*/, double* /*dQ_dqd*/) const { return false; }
  // The same for an element with internal states s (ns = state_size(), c.state set): adds dQ/dq,
  // dQ/dqd (n x n) and dQ/ds (n x ns), and adds the derivatives of its state rates ds/dt: by q and
  // qd (ns x n each) and by s (ns x ns); all row-major, zero-filled by the caller. Returns false
  // when the element has none (the default): its Q and rates are then differenced.
  virtual bool add_state_jacobian(const ForceContext& /*c*/, double* /*dQ_dq*/, double* /*dQ_dqd*/,
                                  double* /*dQ_ds*/, double* /*drate_dq*/, double* /*drate_dqd*/,
                                  double* /*drate_ds*/) const {
    return false;
  }
};

using ForceList = std::vector<std::shared_ptr<const ForceElement>>;

// Foot-ground contact at a point (MODEL.md "Foot-ground contact", Eqs. 3-4 with the typos fixed):
//   F_N = -(K_N yc + chi_N yc') (1/2 - atan(C1 yc)/pi),  clipped at 0 unless adhesion is allowed,
//   F_f = -(2/pi) atan(C2 xc') mu F_N.
// The ground is y = 0 and stationary, so the point's velocity is its velocity relative to it.
struct ContactParameters {
  double stiffness = 0, damping = 0, friction = 0, smoothing_normal = 0, smoothing_friction = 0;
  bool allow_adhesion = false;
  static ContactParameters from(const ParameterSet& set);  // params/contact.yaml
};

class GroundContact : public ForceElement {
 public:
  GroundContact(const MultibodySystem& system, const std::string& point, ContactParameters params);
  void apply(const ForceContext& c, double* Q, double* outputs) const override;
  std::vector<std::string> output_names() const override;
  std::vector<int> jacobian_points() const override { return {point_}; }
  // The normal force alone (Eq. 3), for height y and rate yd.
  static double normal_force(const ContactParameters& p, double y, double yd);
  // The contact law alone: (normal, friction) for height y, rates (xd, yd).
  static void contact_force(const ContactParameters& p, double y, double xd, double yd, double& normal,
                            double& friction);
  // dF_N/dy and dF_N/dyd of the law at (y, yd) (both 0 where F_N is clipped to 0); `normal` is F_N.
  static void normal_force_derivatives(const ContactParameters& p, double y, double yd, double normal,
                                       double& dN_dy, double& dN_dyd);
  // Q = J' F: dQ/dq = (dJ/dq)' F + J' dF/dq, with F through the point height and velocity
  // (v = J qd, dv/dq = (dJ/dq) qd, dv/dqd = J); the derivatives of the law are in the .cpp.
  bool add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const override;

 private:
  std::string name_;
  int point_, n_;
  ContactParameters p_;
};

// The linear_spring_damper law along a force element of length l (Eqs. 7-8; the four-bar's
// hydraulic cylinder between B and D): F' = -k (l - l0) - c dl/dt, Q = F' dl/dq. Its outputs are
// the element's length and force, "<element>_length" [m] and "<element>_force" [N].
class LinearSpringDamper : public ForceElement {
 public:
  LinearSpringDamper(const MultibodySystem& system, const std::string& force_element, double stiffness,
                     double damping, double rest_length);
  void apply(const ForceContext& c, double* Q, double* outputs) const override;
  std::vector<std::string> output_names() const override { return {element_ + "_length", element_ + "_force"}; }
  bool add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const override;

 private:
  std::string element_;
  int force_, n_;
  double k_, c_, l0_;
};

// A passive rotational spring-damper on a joint angle about a neutral angle, with one-sided stiff
// stops at the ends of its range: tau = -k (theta - theta0) - c dtheta/dt + stop torques, each
// stop tau_s = max(0, k_s d + c_s min(d / d_s, 1) dd/dt) in its penetration d (MODEL.md). With
// k = c = 0 and an infinite range it is absent; with only a lower stop it is the prosthetic knee's
// extension stop (MODEL.md "Hydraulic cylinder": no hyperextension).
struct JointSpringParameters {
  double stiffness = 0, damping = 0, neutral = 0;
  double lower = -1e9, upper = 1e9;  // range [rad]
  double stop_stiffness = 0, stop_damping = 0;
  double stop_damping_depth = 0;  // rad, d_s: the stop damping ramps in over this penetration (0: at once)
};

class JointSpring : public ForceElement {
 public:
  JointSpring(const MultibodySystem& system, const std::string& joint, JointSpringParameters params);
  void apply(const ForceContext& c, double* Q, double* outputs) const override;
  std::vector<std::string> output_names() const override { return {name_ + "_torque"}; }
  double torque(double theta, double theta_rate) const;
  // d tau / d theta and d tau / d theta_rate (one-sided at the stops, as torque()).
  void torque_derivatives(double theta, double theta_rate, double& d_theta, double& d_rate) const;
  bool add_jacobian(const ForceContext& c, double* dQ_dq, double* dQ_dqd) const override;

 private:
  double stop_torque(double penetration, double penetration_rate, double* by_d, double* by_rate) const;
  std::string name_;
  int joint_, n_;
  JointSpringParameters p_;
};

// Weight-activated stance control (the rotary hydraulic knee of the Ottobock 3R80 and its kind:
// MODEL.md is silent, the paper's knee has none): loading the prosthesis through the heel closes
// the unit's flexion valve, so the knee resists flexing while the heel bears weight and swings
// freely once the load has rolled onto the forefoot. Here an extra damping on the joint,
//   tau = -c_s w(y) dtheta/dt,  w(y) = (1 - tanh(y / h + 2)) / 2,
// with y the height of the load point (the prosthetic heel) and h the engage depth: the valve is
// half closed when the heel has sunk 2 h into the compliant ground (under load: the body weight
// presses it about 6 mm in at the contact's 1e5 N/m), 98 % at 4 h, and open (below 2 %) at touch
// and in the air, where the exponential tail leaves no drag on the swing. c_s = 0 is no stance
// control.
class WeightActivatedDamper : public ForceElement {
 public:
  WeightActivatedDamper(const MultibodySystem& system, const std::string& joint, const std::string& load_point,
                        double damping, double engage_depth);
  void apply(const ForceContext& c, double* Q, double* outputs) const override;
  std::vector<std::string> output_names() const override { return {name_ + "_stance_torque"}; }
  std::vector<int> jacobian_points() const override { return {point_}; }
  // w(y): how far the valve is closed at load-point height y [m].
  double engagement(double height) const;

 private:
  std::string name_;
  int joint_, point_, n_;
  double damping_, depth_;
};

// The passive elements a description declares (its passive_elements section, in order): each
// bound to its force law (linear_spring_damper: LinearSpringDamper; joint_spring: JointSpring) on
// its force element or joint, with its constants read from `constants` under the names the
// description gives (params/<model>.yaml). A missing or out-of-range constant is a ParameterError
// naming the file, the entry and the element.
ForceList passive_elements(const MultibodySystem& system, const ModelDescriptor& model, const ParameterSet& constants);
// The prosthesis model `name`: a built-in generated model (a description of one subsystem with a
// knee, its knee_fit section), or a description file PATH.yaml compiled and loaded at run time
// (runtime/mechanics/model_loading.hpp), whose names the experiment and the walker bind to are
// checked (a ParameterError lists the missing ones). Throws ParameterError naming the known ones.
const ModelDescriptor& prosthesis_model(const std::string& name);
// The constants file of prosthesis `model` in `params_dir`: <params_dir>/<name>.yaml for a
// built-in model; for a description file <params_dir>/<its stem>.yaml, else
// <params_dir>/<the model name it declares>.yaml (a copy of a built-in description with another
// geometry keeps its constants), else the stem's (absent: see prosthesis_constants).
std::string prosthesis_constants_file(const std::string& params_dir, const std::string& model);
// Its constants (load_params); for a description file without a constants file, the
// description's own parameter defaults.
ParameterSet prosthesis_constants(const std::string& params_dir, const std::string& model);
// The subsystem with a knee (its description's knee_fit names the constants k and c stand for).
const ModelDescriptor& knee_model(const MultibodySystem& system);
// The knee stiffness and damping a user gives (--k, --c of every app; k=, c= in Python), declared
// once: finite, 0 < k <= 1e7 and 0 <= c <= 1e6 in the knee's units (the four-bar's cylinder: N/m,
// N s/m; the single-axis unit: N m/rad, N m s/rad). Outside, a ParameterError names `option`, the
// value and this range; inside, the value is returned.
constexpr InputRange kKneeStiffnessRange{0, 1e7, true, false}, kKneeDampingRange{0, 1e6};
double checked_knee_stiffness(const std::string& option, double k);
// Damping that follows the stiffness, c = ratio k (the paper's prosthesis: 0.05 s): period_sweep
// and gait_continuation --c-over-k.
constexpr InputRange kDampingOverStiffnessRange{0, 10};
double checked_knee_damping(const std::string& option, double c);
// `p` with the knee's knee_fit stiffness and damping replaced by `k` when positive and `c` when
// non-negative.
ParameterSet with_knee_constants(const ModelDescriptor& knee, const ParameterSet& p, double k, double c);
// The knee model's passive elements (params/prosthesis.yaml for the four-bar), with `k`/`c`
// overriding its constants as with_knee_constants does.
ForceList prosthesis_passive_elements(const MultibodySystem& system, const ParameterSet& prosthesis,
                                      double knee_stiffness = -1, double knee_damping = -1);
// The passive elements of the system's subsystem of model `model_name` (e.g. the healthy limb's
// knee extension stop and ankle range, params/healthy_joints.yaml; MODEL.md "Healthy-limb drive:
// CPG"), with their constants from `constants`. A ParameterError if there is no such subsystem.
ForceList subsystem_passive_elements(const MultibodySystem& system, const std::string& model_name,
                                     const ParameterSet& constants);
// A foot's ground-contact points: its description's drawn foot (drawing: foot), heel first and
// toe last (docs/prosthesis.md, the prosthesis interface).
struct FootPoints {
  std::string heel, toe;
};
// The foot of `model`; a ParameterError naming the description if it draws no foot of two points.
FootPoints foot_of(const ModelDescriptor& model);
// The feet of the system's subsystems that have one, in subsystem order (the walker: the healthy
// foot, then the prosthetic one).
std::vector<FootPoints> feet(const MultibodySystem& system);
// Their points: heel, then toe of each foot, in that order.
std::vector<std::string> foot_contact_points(const MultibodySystem& system);
// Ground contact at each named point.
ForceList ground_contacts(const MultibodySystem& system, const std::vector<std::string>& points,
                          const ContactParameters& params);

}  // namespace gait
