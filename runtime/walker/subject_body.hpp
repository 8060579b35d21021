// The body of a person (walk, find_gait, search_gait --subject): the healthy leg's, the trunk's
// and the stump's segment lengths, masses and inertias scaled from the person's height H and body
// mass by Winter's anthropometric table (D. A. Winter, Biomechanics and Motor Control of Human
// Movement, 4th ed., Wiley 2009, Table 4.1; the fractions in params/anthropometry.yaml), and the
// prosthesis fitted to the leg length. The default body of models/healthy.yaml is the table at
// 1.75 m and an intact 70 kg (MODEL.md "Body parameters").
//
//   * Mass. The measured body mass of an amputee includes the prosthesis, and the stump plus a
//     prosthesis weigh less than the leg they replace. The table is therefore applied to the
//     intact-equivalent mass M_i that makes the model's total mass equal the measured one:
//       (trunk + thigh + shank + foot fractions) M_i + stump_mass M_i / M_ref + m_prosthesis = body_mass,
//     m_prosthesis the prosthesis description's own masses (socket, knee, pylon, foot, with the
//     constants file's overrides). At 1.75 m and the default model's total mass (65.94 kg), M_i is
//     the table's 70 kg; a 1.75 m, 70 kg amputee on the four-bar has M_i = 74.52 kg.
//   * Healthy leg and trunk: l = f_l H, m = f_m M_i, centre of mass c = f_c l from the proximal
//     end, inertia about it I = m (f_g l)^2; the foot's centre of mass is the model's heel-toe
//     midpoint and its heel-to-ankle share r_f1 is kept.
//   * Stump (MODEL.md's 4.2 kg, 0.15 m, 0.06 kg m^2 at the reference subject): mass with M_i, centre
//     of mass with the thigh length, inertia with M_i l_t1^2.
//   * Prosthesis: its knee mechanism, masses and foot are the description's; a prosthetist fits
//     the leg length, so the socket and the pylon (l_t2, c_t2, l_s2, c_s2) take one factor that
//     makes the straight prosthetic hip-to-ankle length the scaled l_t1 + l_s1 (MODEL.md: "l_s2
//     makes the prosthetic hip-to-ankle length at full extension equal the healthy one";
//     runtime/mechanics/leg_length.hpp).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/mechanics/multibody.hpp"
#include "runtime/support/parameters.hpp"

namespace gait {

// params/anthropometry.yaml.
struct Anthropometry {
  std::string source;
  double reference_height = 0, reference_body_mass = 0;                 // m, kg
  double trunk_mass = 0;                                                // fraction of M
  double thigh_length = 0, shank_length = 0, foot_length = 0;           // fractions of H
  double thigh_mass = 0, shank_mass = 0, foot_mass = 0;                 // fractions of M
  double thigh_com = 0, shank_com = 0;                                  // fractions of the segment
  double thigh_gyration = 0, shank_gyration = 0, foot_gyration = 0;     // fractions of the segment
  double stump_mass = 0, stump_com = 0, stump_inertia = 0;              // kg, m, kg m^2 at the reference
  double height_min = 0, height_max = 0, body_mass_min = 0, body_mass_max = 0;  // m, kg
  static Anthropometry from(const ParameterSet& set);
};

// The person of a subject file (a ParameterSet): height [m] and the measured body mass [kg],
// which for an amputee includes the prosthesis. ParameterError naming the file when either is
// missing or outside the anthropometry file's bounds.
struct Subject {
  std::string source;
  double height = 0, body_mass = 0;
  static Subject load(const std::string& path, const Anthropometry& anthropometry);
};

// One description parameter's value for a body.
struct BodyParameter {
  std::string name;
  double value = 0;
  std::string unit;
};

// The scaled segments of Winter's table at height H [m] and intact-equivalent mass M [kg]: the
// healthy leg, the trunk and the stump (names of models/healthy.yaml).
std::vector<BodyParameter> winter_segments(const Anthropometry& a, double height, double intact_mass);

// Sum of the masses (parameters in kg) of a system's subsystems, each name counted once.
double body_mass_of(const MultibodySystem& system);

struct SubjectBody {
  Subject subject;
  std::string prosthesis_model;      // the description the socket and pylon were fitted on
  double intact_mass = 0;            // kg, the M the table is applied to
  double prosthesis_mass = 0;        // kg, the prosthesis description's own
  double leg_length_scale = 1;       // the factor on socket and pylon
  double hip_to_ankle = 0;           // m, l_t1 + l_s1, the straight prosthetic leg's as well
  std::vector<BodyParameter> parameters;  // healthy leg, trunk, stump, socket and pylon
  // Sets every parameter in `system` (after the constants file's overrides).
  void apply(MultibodySystem& system) const;
  nlohmann::json to_json() const;
  std::string describe() const;
};

// The body of `subject` with the prosthesis models/<prosthesis_model>.yaml and its constants
// <params_dir>/<prosthesis_model>.yaml, by <params_dir>/anthropometry.yaml.
SubjectBody scale_body(const Subject& subject, const Anthropometry& anthropometry, const std::string& prosthesis_model,
                       const std::string& params_dir);
// The same from a subject file (empty params_dir: the project's params/).
SubjectBody load_subject_body(const std::string& subject_file, const std::string& prosthesis_model,
                              const std::string& params_dir = "");
// The body of the person of `subject_file` (the apps' --subject, the Python module's subject) on
// the prosthesis `prosthesis_model`; null without one (the descriptions' default body).
std::shared_ptr<const SubjectBody> subject_body_option(const std::string& subject_file, const std::string& prosthesis_model,
                                                       const std::string& params_dir);
// A report's "body" entry: the person's body (to_json), or, for null, the descriptions' default.
nlohmann::json body_json(const SubjectBody* body);

}  // namespace gait
