// The MJCF (MuJoCo XML) file of the coupled model (models/coupled.mjcf.xml, written by
// apps/write_mjcf from the parameter defaults of the generated descriptor and read by
// bench/mujoco/bench_mujoco.cpp).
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
//   against point_positions.#pragma once
#include <string>

namespace gait {

// The MJCF text of the coupled model for the parameter values `p`, in the order of
// gait_generated::coupled::descriptor's parameters (its param_defaults for the committed file).
// Throws std::runtime_error if the four-bar does not assemble on its working branch.
std::string coupled_model_mjcf(const double* p);

}  // namespace gait
