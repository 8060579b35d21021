// write_mjcf: writes the MJCF (MuJoCo XML) file of the coupled model, models/coupled.mjcf.xml,
// from the parameter defaults of the generated descriptor (gait_generated::coupled::descriptor),
// so geometry or mass changes in models/*.yaml propagate: rebuild, rerun this, rerun
// `bench_mujoco --check` (bench/mujoco/bench_mujoco.cpp, which reads the file).
//
//   build/apps/write_mjcf [--out models/coupled.mjcf.xml]
//
// The MJCF model (MuJoCo's x-z plane, z up: this project's (x, y) is MuJoCo's (x, z)):
// - body "trunk": slide joints x (axis +x) and y (axis +z); a point mass m_trunk at the hip H
//   (tiny isotropic inertia: it only translates).
// - every other body hangs from its parent by a hinge about MuJoCo's -y axis, which is
//   counter-clockwise in this project's x-y plane; hinge qpos = the body's absolute angle minus
//   its parent's (relative angles). The map from the project's absolute coordinates z is constant:
//     qpos = T z + c with c = 0:  x, y, a1, a11-a1, b1-a11, a2, thA-a2, a22-thA, b2-a22, thB-a2
//   (joint names x, y, a1, a11, b1, a2, thA, a22, b2, thB name the child's coordinate).
// - the four-bar as a tree: stump (a2) > socket (welded) > link_AB (welded, frame at A) and
//   link_AD (hinge at A) > pylon (hinge at D) > link_CD (welded) and prosthetic_foot (hinge at the
//   ankle); link_BC hangs from B on link_AB. The loop is closed by <connect> at C between link_BC
//   and link_CD; it does not enter M or the bias forces.
// - the XML configuration (qpos0) is the assembled reference pose a2 = a22 = 0 on the working
//   branch (thA0, thB0 solved here by Newton on the generated closure): link_AD and link_BC are
//   rotated by thA0 and thB0 in the XML, their hinges carry ref = thA0, thB0 (the pylon
//   ref = -thA0), so qpos stays the relative angle and MuJoCo computes the connect anchor on
//   link_CD at a closed pose.
// - bodies carry the model's mass, centre of mass and inertia about the hinge axis (about the
//   centre of mass; the other two diagonal entries are set equal to it, which satisfies the
//   triangle inequality; a planar model only sees the hinge-axis entry). No contacts
//   (contype = conaffinity = 0), no damping, armature or friction loss.
// - sites named after the generated points (point::...), so bench_mujoco checks the geometry
//   against point_positions.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "runtime/interface/command_line.hpp"
#include "coupled.hpp"
#include "runtime/mechanics/assembly.hpp"
#include "runtime/support/atomic_file.hpp"

namespace {

namespace gc = gait_generated::coupled;

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
// A vector in MuJoCo coordinates from this project's planar (x, y): (x, 0, y).
std::string vec(double x, double y) { return num(x) + " 0 " + num(y); }
// l * u(a), u(a) = (sin a, -cos a), as a MuJoCo vector string; and its components.
struct P2 {
  double x, y;
};
P2 seg(double l, double a) { return {l * std::sin(a), -l * std::cos(a)}; }
std::string vec(P2 p) { return vec(p.x, p.y); }

// The four-bar assembled at a2 = a22 = 0 on its working branch (MODEL.md: thA = +0.011740,
// thB = -0.205124) by the runtime's assembly (the description's guess, Gauss-Newton on the closure).
void assemble_straight_knee(const double* p, double& thA, double& thB) {
  gait::MultibodySystem sys({&gc::descriptor});
  for (int k = 0; k < gc::n_params; ++k)
    sys.set_parameter(gc::descriptor.param_names[k], p[k], gc::descriptor.param_units[k]);
  const gait::ConstrainedDynamics dyn(sys, {});
  std::vector<double> y(dyn.state_size(), 0.0);
  if (!gait::assemble(dyn, 0, y.data(), 1e-16) || !gait::on_assembly_branch(sys, y.data()))
    throw std::runtime_error("four-bar assembly did not converge on its working branch");
  thA = y[gc::coord::thA];
  thB = y[gc::coord::thB];
}

struct Writer {
  std::ostringstream o;
  int depth = 2;
  std::string pad() const { return std::string(2 * depth, ' '); }
  void line(const std::string& s) { o << pad() << s << '\n'; }
  void open_body(const std::string& name, const std::string& pos, double rot = 0.0) {
    std::string s = "<body name=\"" + name + "\" pos=\"" + pos + "\"";
    if (rot != 0.0) s += " axisangle=\"0 -1 0 " + num(rot) + "\"";
    line(s + ">");
    ++depth;
  }
  void close_body() {
    --depth;
    line("</body>");
  }
  void hinge(const std::string& name, double ref = 0.0) {
    std::string s = "<joint name=\"" + name + "\" type=\"hinge\" axis=\"0 -1 0\"";
    if (ref != 0.0) s += " ref=\"" + num(ref) + "\"";
    line(s + "/>");
  }
  void inertial(const std::string& pos, double m, double I) {
    line("<inertial pos=\"" + pos + "\" mass=\"" + num(m) + "\" diaginertia=\"" + num(I) + " " + num(I) + " " +
         num(I) + "\"/>");
  }
  void capsule(const std::string& from, const std::string& to, double r = 0.015) {
    line("<geom type=\"capsule\" fromto=\"" + from + " " + to + "\" size=\"" + num(r) + "\"/>");
  }
  void site(const std::string& name, const std::string& pos) {
    line("<site name=\"" + name + "\" pos=\"" + pos + "\"/>");
  }
};

std::string mjcf(const double* p) {
  namespace pr = gc::param;
  double thA0, thB0;
  assemble_straight_knee(p, thA0, thB0);
  const double g = p[pr::g], g1 = p[pr::gamma1], g2 = p[pr::gamma2];
  const double y0 = p[pr::l_t1] + p[pr::l_s1];  // hip height of the XML pose (standing, for viewing)
  const std::string o0 = "0 0 0";
  Writer w;
  w.o << "<!-- GENERATED by apps/write_mjcf.cpp from the parameter defaults of the generated descriptor\n"
         "     (models/coupled.yaml = healthy.yaml + prosthesis.yaml). Do not edit; rerun write_mjcf.\n"
         "     The coupled gait model in MuJoCo's x-z plane (z up): the project's (x, y) is MuJoCo's (x, z).\n"
         "     Hinges about -y (counter-clockwise in the project's x-y plane); hinge qpos is the child's\n"
         "     absolute angle minus the parent's: qpos = (x, y, a1, a11-a1, b1-a11, a2, thA-a2, a22-thA,\n"
         "     b2-a22, thB-a2), joints named after the child's coordinate. XML pose = qpos0: a2 = a22 = 0,\n"
         "     thA = "
      << num(thA0) << ", thB = " << num(thB0)
      << " (four-bar closed), hip at y = " << num(y0)
      << ".\n"
         "     The connect at C closes the four-bar; it enters neither M nor qfrc_bias. -->\n";
  w.o << "<mujoco model=\"coupled\">\n"
         "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
         "  <option gravity=\"0 0 "
      << num(-g)
      << "\" timestep=\"0.0005\"/>\n"
         "  <default>\n"
         "    <joint limited=\"false\" damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\"/>\n"
         "    <geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.6 0.7 1\"/>\n"
         "    <site size=\"0.008\"/>\n"
         "  </default>\n"
         "  <worldbody>\n";
  // Trunk: a point mass at H with slide joints.
  w.open_body("trunk", vec(0, y0));
  w.line("<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>");
  w.line("<joint name=\"y\" type=\"slide\" axis=\"0 0 1\" ref=\"" + num(y0) + "\"/>");
  w.inertial(o0, p[pr::m_trunk], 1e-6);
  w.line("<geom type=\"sphere\" size=\"0.05\"/>");
  w.site("H", o0);
  {  // healthy leg
    w.open_body("healthy_thigh", o0);
    w.hinge("a1");
    w.inertial(vec(seg(p[pr::c_t1], 0)), p[pr::m_t1], p[pr::I_t1]);
    w.capsule(o0, vec(seg(p[pr::l_t1], 0)));
    w.site("thigh1_com", vec(seg(p[pr::c_t1], 0)));
    w.site("knee1", vec(seg(p[pr::l_t1], 0)));
    w.open_body("healthy_shank", vec(seg(p[pr::l_t1], 0)));
    w.hinge("a11");
    w.inertial(vec(seg(p[pr::c_s1], 0)), p[pr::m_s1], p[pr::I_s1]);
    w.capsule(o0, vec(seg(p[pr::l_s1], 0)));
    w.site("shank1_com", vec(seg(p[pr::c_s1], 0)));
    w.site("ankle1", vec(seg(p[pr::l_s1], 0)));
    w.open_body("healthy_foot", vec(seg(p[pr::l_s1], 0)));
    w.hinge("b1");
    const double lf = p[pr::l_f1], rf = p[pr::r_f1];
    w.inertial(vec((0.5 - rf) * lf, 0), p[pr::m_f1], p[pr::I_f1]);
    w.capsule(vec(-rf * lf, 0), vec((1 - rf) * lf, 0), 0.01);
    w.site("heel1", vec(-rf * lf, 0));
    w.site("toe1", vec((1 - rf) * lf, 0));
    w.site("foot1_com", vec((0.5 - rf) * lf, 0));
    w.close_body();
    w.close_body();
    w.close_body();
  }
  {  // stump, socket and the four-bar prosthesis
    w.open_body("stump", o0);
    w.hinge("a2");
    w.inertial(vec(seg(p[pr::c_st], 0)), p[pr::m_st], p[pr::I_st]);
    w.site("stump_com", vec(seg(p[pr::c_st], 0)));
    w.open_body("socket", o0);  // welded to the stump
    w.inertial(vec(seg(p[pr::c_t2], 0)), p[pr::m_t2], p[pr::I_t2]);
    w.capsule(o0, vec(seg(p[pr::l_t2], 0)), 0.02);
    w.site("socket_com", vec(seg(p[pr::c_t2], 0)));
    w.site("A", vec(seg(p[pr::l_t2], 0)));
    const P2 B = seg(p[pr::l_AB], -g1);
    w.open_body("link_AB", vec(seg(p[pr::l_t2], 0)));  // welded, frame at A
    w.inertial(vec(seg(p[pr::l_AB] / 2, -g1)), p[pr::m_AB], p[pr::I_AB]);
    w.capsule(o0, vec(B), 0.01);
    w.site("AB_com", vec(seg(p[pr::l_AB] / 2, -g1)));
    w.site("B", vec(B));
    const P2 upper_offset = seg(p[pr::cylinder_upper_offset], 0);  // along the socket from B
    w.site("cylinder_upper", vec(B.x + upper_offset.x, B.y + upper_offset.y));
    w.open_body("link_BC", vec(B), thB0);  // hinge at B, XML pose thB0 (absolute)
    w.hinge("thB", thB0);
    w.inertial(vec(seg(p[pr::l_BC] / 2, 0)), p[pr::m_BC], p[pr::I_BC]);
    w.capsule(o0, vec(seg(p[pr::l_BC], 0)), 0.008);
    w.site("BC_com", vec(seg(p[pr::l_BC] / 2, 0)));
    w.site("C_via_B", vec(seg(p[pr::l_BC], 0)));
    w.close_body();  // link_BC
    w.close_body();  // link_AB
    w.open_body("link_AD", vec(seg(p[pr::l_t2], 0)), thA0);  // hinge at A, XML pose thA0
    w.hinge("thA", thA0);
    w.inertial(vec(seg(p[pr::l_AD] / 2, 0)), p[pr::m_AD], p[pr::I_AD]);
    w.capsule(o0, vec(seg(p[pr::l_AD], 0)), 0.01);
    w.site("AD_com", vec(seg(p[pr::l_AD] / 2, 0)));
    w.site("D", vec(seg(p[pr::l_AD], 0)));
    w.open_body("pylon", vec(seg(p[pr::l_AD], 0)), -thA0);  // hinge at D, XML pose a22 = 0
    w.hinge("a22", -thA0);
    w.inertial(vec(seg(p[pr::c_s2], 0)), p[pr::m_s2], p[pr::I_s2]);
    w.capsule(o0, vec(seg(p[pr::l_s2], 0)), 0.015);
    w.site("pylon_com", vec(seg(p[pr::c_s2], 0)));
    w.site("cylinder_lower", vec(seg(p[pr::cylinder_lower_offset], 0)));  // along the pylon from D
    w.site("ankle2", vec(seg(p[pr::l_s2], 0)));
    w.open_body("link_CD", o0);  // welded to the pylon, frame at D
    w.inertial(vec(seg(p[pr::l_CD] / 2, M_PI + g2)), p[pr::m_CD], p[pr::I_CD]);
    w.capsule(o0, vec(seg(p[pr::l_CD], M_PI + g2)), 0.01);
    w.site("CD_com", vec(seg(p[pr::l_CD] / 2, M_PI + g2)));
    w.site("C_via_D", vec(seg(p[pr::l_CD], M_PI + g2)));
    w.close_body();  // link_CD
    w.open_body("prosthetic_foot", vec(seg(p[pr::l_s2], 0)));
    w.hinge("b2");
    const double lf = p[pr::l_f2], rf = p[pr::r_f2];
    w.inertial(vec((0.5 - rf) * lf, 0), p[pr::m_f2], p[pr::I_f2]);
    w.capsule(vec(-rf * lf, 0), vec((1 - rf) * lf, 0), 0.01);
    w.site("heel2", vec(-rf * lf, 0));
    w.site("toe2", vec((1 - rf) * lf, 0));
    w.site("foot2_com", vec((0.5 - rf) * lf, 0));
    w.close_body();  // prosthetic_foot
    w.close_body();  // pylon
    w.close_body();  // link_AD
    w.close_body();  // socket
    w.close_body();  // stump
  }
  w.close_body();  // trunk
  w.o << "  </worldbody>\n"
         "  <equality>\n"
         "    <!-- four-bar closure at C: anchor in link_BC's frame; MuJoCo places it on link_CD at qpos0 -->\n"
         "    <connect name=\"four_bar_closure\" body1=\"link_BC\" body2=\"link_CD\" anchor=\""
      << vec(seg(p[pr::l_BC], 0))
      << "\"/>\n"
         "  </equality>\n"
         "</mujoco>\n";
  return w.o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write the MJCF (MuJoCo XML) file of the coupled model from the generated parameter defaults"};
  gait::use_command_line_conventions(app);
  std::string out = "coupled.mjcf.xml";  // the committed copy: --out models/coupled.mjcf.xml
  app.add_option("--out", out, "output file")->capture_default_str();
  if (const auto status = gait::parse_command_line(app, argc, argv)) return *status;
  try {
    gait::write_file_atomic(out, mjcf(gc::descriptor.param_defaults));
    std::cout << "wrote " << out << "\n";
  } catch (const std::exception& e) {
    std::cerr << "write_mjcf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
