// ===========================================================================================
// GENERATED FILE - DO NOT EDIT. Produced by gaitgen (generator/) from generator/emit_cpp.cpp (the same for every model).
// Regenerate with `cmake --build build --target regen`; tests/test_generator_output.cpp fails
// when this copy is stale.
// ===========================================================================================
// The descriptor of one generated model: sizes, names (in array order), parameter defaults and
// units, and the kernels. All arrays are row-major; q, qd (n_coords), p (n_params); SI units.
#pragma once

namespace gait_generated {

struct ModelDescriptor {
  const char* name;
  const char* source;  // description file it was generated from
  bool parameters_folded;
  int n_coords, n_params, n_constraints, n_points, n_forces, n_joints, n_bodies;
  const char* const* coord_names;       // (n_coords)
  const char* const* param_names;       // (n_params)
  const char* const* param_units;       // (n_params)
  const double* param_defaults;         // (n_params)
  const char* const* point_names;       // (n_points)
  const char* const* force_names;       // (n_forces)
  const char* const* joint_names;       // (n_joints)
  const char* const* constraint_names;  // (n_constraints / 2): each a coincidence of two points
  const char* const* body_names;        // (n_bodies)
  const char* const* body_subsystems;   // (n_bodies)
  void (*mass_matrix)(const double* q, const double* p, double* M);                           // (n x n)
  void (*bias_forces)(const double* q, const double* qd, const double* p, double* h);         // C qd (n)
  void (*gravity_forces)(const double* q, const double* p, double* N);                        // (n)
  void (*constraint_residual)(const double* q, const double* p, double* xi);                  // (nc)
  void (*constraint_jacobian)(const double* q, const double* p, double* Phi);                 // (nc x n)
  void (*constraint_bias)(const double* q, const double* qd, const double* p, double* out);   // (nc)
  void (*point_positions)(const double* q, const double* p, double* r);                       // (npt x 2)
  void (*point_velocities)(const double* q, const double* qd, const double* p, double* v);    // (npt x 2)
  void (*point_jacobians)(const double* q, const double* p, double* J);                       // (npt x 2 x n)
  void (*force_lengths)(const double* q, const double* p, double* l);                         // (nf)
  void (*force_gradients)(const double* q, const double* p, double* dl);                      // (nf x n)
  void (*joint_angles)(const double* q, const double* p, double* theta);                      // (nj)
  void (*joint_gradients)(const double* q, const double* p, double* G);                       // (nj x n)
  void (*energies)(const double* q, const double* qd, const double* p, double* T, double* V); // (1), (1)
  // M, h and N in one call.
  void (*equations_of_motion)(const double* q, const double* qd, const double* p, double* M, double* h, double* N);
  // Everything one right-hand side needs at once: M, h, N, xi, Phi, dPhi/dt qd, point positions,
  // velocities and Jacobians, force lengths and gradients, joint angles and gradients.
  void (*dynamics_terms)(const double* q, const double* qd, const double* p, double* M, double* h, double* N,
                         double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l,
                         double* dl, double* theta, double* G);
  // The same with the points restricted to the foot's ground-contact points (foot_points, in that
  // order): r, v (n_foot_points x 2), J (n_foot_points x 2 x n). The same bits as dynamics_terms.
  void (*rhs_terms)(const double* q, const double* qd, const double* p, double* M, double* h, double* N,
                    double* xi, double* Phi, double* cbias, double* r, double* v, double* J, double* l, double* dl,
                    double* theta, double* G);
  // Derivatives for the analytic Jacobian of the right-hand side, for given a, b (n) and mu (nc):
  // d(M a)/dq, dh/dq, dh/dqd, dN/dq, d(Phi' mu)/dq (n x n); d(Phi b)/dq, d(dPhi/dt qd)/dq and /dqd
  // (nc x n); d^2 r/dq^2 of the points (npt x 2 x n x n), of the force lengths (nf x n x n) and of
  // the joint angles (nj x n x n); entry [i][j] is d(row i)/d q_j. Only nonzero entries are
  // written: the caller zero-fills the arrays.
  void (*jacobian_terms)(const double* q, const double* qd, const double* a, const double* b, const double* mu,
                         const double* p, double* dMa, double* dh_dq, double* dh_dqd, double* dN, double* dPhimu,
                         double* dPhib, double* dcb_dq, double* dcb_dqd, double* Hr, double* Hl, double* HG);
  // The mechanism (the description's assembly, passive_elements, drawing and knee_fit sections).
  // The coordinates the loop closure fixes, and the guess its Newton starts from (the branch).
  int n_assembly_unknowns;
  const char* const* assembly_unknowns;                                                      // (n_assembly_unknowns)
  void (*assembly_guess)(const double* q, const double* p, double* guess);                   // (n_assembly_unknowns)
  void (*assembly_branch)(const double* q, const double* p, double* branch);                 // (1): > 0 on the branch
  // Passive elements: name, force law, the force element or joint it acts on, and its constants:
  // element e's law fields are passive_element_fields[offsets[e] .. offsets[e + 1]), each read
  // from the parameter-file entry of the same index in passive_element_parameters.
  int n_passive_elements;
  const char* const* passive_element_names;       // (n_passive_elements)
  const char* const* passive_element_laws;        // (n_passive_elements)
  const char* const* passive_element_targets;     // (n_passive_elements)
  const int* passive_element_offsets;             // (n_passive_elements + 1)
  const char* const* passive_element_fields;      // (offsets[n_passive_elements])
  const char* const* passive_element_parameters;  // (offsets[n_passive_elements])
  int n_segments;
  const char* const* segment_points;  // (2 n_segments): the stick figure's segments, point names
  int n_foot_points;
  const char* const* foot_points;     // (n_foot_points): the drawn foot's ground-contact points
  const char* knee_stiffness;         // parameter-file names fit_knee's k and c stand for ("" if none)
  const char* knee_damping;
};

// The layout of ModelDescriptor, for a model compiled and loaded at run time
// (runtime/mechanics/model_loading.hpp): its object exports gaitgen_descriptor_abi(), which must
// return this number, and gaitgen_model(), its descriptor. Raised with every change of the struct.
constexpr int kDescriptorAbi = 1;

// The models emitted together with this file (model_registry.cpp); nullptr for an unknown name.
const ModelDescriptor* find_model(const char* name);
extern const ModelDescriptor* const all_models[];
extern const int n_models;

}  // namespace gait_generated
