// Subject scaling (runtime/walker/subject_body.hpp): Winter's table (2009, Table 4.1) at the
// default subject is the description's body, at another subject it scales as the table says; the
// model's total mass is the measured body mass; the prosthetic leg is as long as the healthy one;
// a subject file without height, or with an absurd one, is refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>

#include "model_descriptor.hpp"
#include "runtime/mechanics/force_elements.hpp"
#include "runtime/mechanics/leg_length.hpp"
#include "runtime/walker/coupled_gait.hpp"
#include "runtime/walker/subject_body.hpp"
#include "tests/temp_dir.hpp"

using namespace gait;

namespace {

Anthropometry anthropometry() { return Anthropometry::from(load_params(default_params_dir(), "anthropometry.yaml")); }

std::map<std::string, double> by_name(const std::vector<BodyParameter>& v) {
  std::map<std::string, double> m;
  for (const auto& p : v) m[p.name] = p.value;
  return m;
}

// The description's default value of a healthy parameter.
double healthy_default(const std::string& name) {
  const MultibodySystem healthy(std::vector<const ModelDescriptor*>{gait_generated::find_model("healthy")});
  return healthy.parameter(name);
}

std::string write_subject(const gait_test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.file(name);
  std::ofstream(path) << text;
  return path;
}

// The default model's total mass: the subject whose intact-equivalent mass is the table's 70 kg.
double default_total_mass(const std::string& prosthesis = "prosthesis") {
  CoupledGaitOptions o;
  o.prosthesis_model = prosthesis;
  return CoupledGaitModel(o).total_mass();
}

}  // namespace

TEST(SubjectBody, WinterAtTheDefaultSubjectIsTheDescriptionsBody) {
  const auto w = by_name(winter_segments(anthropometry(), 1.75, 70));
  ASSERT_EQ(w.size(), 15u);
  // Lengths and masses are the table's products, as models/healthy.yaml writes them.
  for (const char* name : {"m_trunk", "l_t1", "m_t1", "l_s1", "m_s1", "l_f1", "m_f1", "m_st", "c_st", "I_st"})
    EXPECT_NEAR(w.at(name), healthy_default(name), 1e-12 * std::max(1.0, healthy_default(name))) << name;
  // Centres of mass and inertias: models/healthy.yaml gives the table's products rounded to its
  // last digit (c_t1 0.18565 for 0.433 x 0.42875 = 0.18564875): equal within half a unit of it.
  const std::map<std::string, double> half_unit = {{"c_t1", 5e-6}, {"c_s1", 5e-6}, {"I_t1", 5e-6}, {"I_s1", 5e-6}, {"I_f1", 5e-5}};
  for (const auto& [name, tolerance] : half_unit) EXPECT_NEAR(w.at(name), healthy_default(name), tolerance) << name;
}

TEST(SubjectBody, AnotherSubjectScalesAsWinterSays) {
  const double H = 1.60, M = 61.3;
  const auto w = by_name(winter_segments(anthropometry(), H, M));
  // Winter (2009) Table 4.1, typed here independently of params/anthropometry.yaml.
  EXPECT_NEAR(w.at("l_t1"), 0.245 * H, 1e-12);
  EXPECT_NEAR(w.at("l_s1"), 0.246 * H, 1e-12);
  EXPECT_NEAR(w.at("l_f1"), 0.152 * H, 1e-12);
  EXPECT_NEAR(w.at("m_trunk"), 0.678 * M, 1e-12);
  EXPECT_NEAR(w.at("m_t1"), 0.100 * M, 1e-12);
  EXPECT_NEAR(w.at("m_s1"), 0.0465 * M, 1e-12);
  EXPECT_NEAR(w.at("m_f1"), 0.0145 * M, 1e-12);
  EXPECT_NEAR(w.at("c_t1"), 0.433 * 0.245 * H, 1e-12);
  EXPECT_NEAR(w.at("c_s1"), 0.433 * 0.246 * H, 1e-12);
  EXPECT_NEAR(w.at("I_t1"), 0.100 * M * std::pow(0.323 * 0.245 * H, 2), 1e-12);
  EXPECT_NEAR(w.at("I_s1"), 0.0465 * M * std::pow(0.302 * 0.246 * H, 2), 1e-12);
  EXPECT_NEAR(w.at("I_f1"), 0.0145 * M * std::pow(0.475 * 0.152 * H, 2), 1e-12);
  // The stump from MODEL.md's 4.2 kg, 0.15 m, 0.06 kg m^2 at 1.75 m, 70 kg.
  EXPECT_NEAR(w.at("m_st"), 4.2 * M / 70, 1e-12);
  EXPECT_NEAR(w.at("c_st"), 0.15 * H / 1.75, 1e-12);
  EXPECT_NEAR(w.at("I_st"), 0.06 * (M / 70) * std::pow(H / 1.75, 2), 1e-12);
}

TEST(SubjectBody, TheModelsTotalMassIsTheMeasuredBodyMass) {
  const Anthropometry a = anthropometry();
  for (const std::string prosthesis : {"prosthesis", "prosthesis_single_axis"}) {
    for (const auto& [H, body_mass] : std::vector<std::pair<double, double>>{{1.60, 59.0}, {1.85, 92.5}}) {
      Subject s;
      s.source = "test", s.height = H, s.body_mass = body_mass;
      CoupledGaitOptions o;
      o.prosthesis_model = prosthesis;
      o.body = std::make_shared<const SubjectBody>(scale_body(s, a, prosthesis, ""));
      const CoupledGaitModel model(o);
      EXPECT_NEAR(model.total_mass(), body_mass, 1e-9) << prosthesis << " " << H;
      // The prosthesis keeps its own masses; the rest is the intact-equivalent body's.
      EXPECT_NEAR(o.body->prosthesis_mass, default_total_mass(prosthesis) - (0.678 + 0.1 + 0.0465 + 0.0145) * 70 - 4.2, 1e-9);
      EXPECT_NEAR(model.system().parameter("m_t1"), 0.1 * o.body->intact_mass, 1e-12);
    }
  }
}

TEST(SubjectBody, AtTheDefaultSubjectTheModelIsTheDefaultModel) {
  // 1.75 m and the default model's total mass (65.94 kg): the intact-equivalent mass is the table's 70 kg.
  Subject s;
  s.source = "test", s.height = 1.75, s.body_mass = default_total_mass();
  CoupledGaitOptions scaled;
  scaled.body = std::make_shared<const SubjectBody>(scale_body(s, anthropometry(), "prosthesis", ""));
  EXPECT_NEAR(scaled.body->intact_mass, 70.0, 1e-9);
  // MODEL.md: l_s2 makes the four-bar's straight leg as long as the healthy one, to its 5 digits.
  EXPECT_NEAR(scaled.body->leg_length_scale, 1.0, 2e-5);
  const CoupledGaitModel a{CoupledGaitOptions{}}, b(scaled);
  for (const auto& sub : a.system().subsystems())
    for (int k = 0; k < sub.model->n_params; ++k) {
      const std::string name = sub.model->param_names[k];
      EXPECT_NEAR(b.system().parameter(name), a.system().parameter(name), 1e-5) << name;
    }
}

TEST(SubjectBody, TheProstheticLegIsAsLongAsTheHealthyOne) {
  Subject s;
  s.source = "test", s.height = 1.60, s.body_mass = 59;
  for (const std::string prosthesis : {"prosthesis", "prosthesis_single_axis"}) {
    const SubjectBody body = scale_body(s, anthropometry(), prosthesis, "");
    EXPECT_NEAR(body.hip_to_ankle, (0.245 + 0.246) * 1.60, 1e-12);
    MultibodySystem leg(std::vector<const ModelDescriptor*>{&prosthesis_model(prosthesis)});
    leg.apply_parameters(load_params(default_params_dir(), prosthesis + ".yaml"));
    const double l_t2 = leg.parameter("l_t2"), l_s2 = leg.parameter("l_s2");
    for (const BodyParameter& p : body.parameters)  // the socket and pylon are this system's
      if (leg.has_parameter(p.name)) leg.set_parameter(p.name, p.value, p.unit);
    EXPECT_NEAR(straight_leg_depth(leg, 0.0), body.hip_to_ankle, 1e-9) << prosthesis;
    // One factor on socket and pylon.
    EXPECT_NEAR(leg.parameter("l_t2") / l_t2, body.leg_length_scale, 1e-12);
    EXPECT_NEAR(leg.parameter("l_s2") / l_s2, body.leg_length_scale, 1e-12);
    EXPECT_LT(body.leg_length_scale, 0.95);  // a 1.60 m person's leg is shorter than the 1.75 m default's
  }
}

TEST(SubjectBody, ASubjectFileWithoutHeightIsRefusedByName) {
  gait_test::TempDir dir("subject_body");
  const std::string path = write_subject(dir, "no_height.subject.yaml", "body_mass: {value: 59, unit: kg}\n");
  try {
    load_subject_body(path, "prosthesis");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("height"), std::string::npos) << e.what();
  }
}

TEST(SubjectBody, AbsurdHeightsAndMassesAreRefusedByName) {
  gait_test::TempDir dir("subject_body");
  for (const std::string text : {"height: {value: 175, unit: m}\nbody_mass: {value: 70, unit: kg}\n",
                                 "height: {value: -1.6, unit: m}\nbody_mass: {value: 70, unit: kg}\n",
                                 "height: {value: 1.6, unit: m}\nbody_mass: {value: 700, unit: kg}\n",
                                 "height: {value: 1.6, unit: cm}\nbody_mass: {value: 70, unit: kg}\n"}) {
    const std::string path = write_subject(dir, "bad.subject.yaml", text);
    try {
      load_subject_body(path, "prosthesis");
      FAIL() << "no error for " << text;
    } catch (const ParameterError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(SubjectBody, WalkRefusesABadSubjectWithExitStatus2) {
  gait_test::TempDir dir("subject_body");
  const std::string path = write_subject(dir, "no_height.subject.yaml", "body_mass: {value: 59, unit: kg}\n");
  const std::string cmd = std::string(GAIT_BINARY_DIR) + "/apps/walk --quiet --strides 1 --subject " + path + " --out " +
                          dir.file("out") + " > " + dir.file("log") + " 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  std::ifstream log(dir.file("log"));
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(path), std::string::npos) << text;
}
