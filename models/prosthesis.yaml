# The passive prosthesis subsystem q (MODEL.md "Subsystems and coordinates", "Prosthetic knee
# geometry (four-bar, TABLE 1 of the paper)", "Hydraulic cylinder"). The cylinder acts between its
# two mounts, at B and D by default; their offsets along the socket and the pylon are parameters
# so that a fit can move them (fit_knee --free). The socket is rigid with the
# stump (coordinate a2); the four-bar knee A-B-C-D closes through two routes to C.
# Segment direction u(a) = (sin a, -cos a); foot direction e(b) = (cos b, sin b) (MODEL.md frame).
model: prosthesis
subsystem: prosthesis
coordinates:
  - {name: x,   unit: m,   doc: "hip horizontal position"}
  - {name: y,   unit: m,   doc: "hip height"}
  - {name: a2,  unit: rad, doc: "residual thigh / socket angle"}
  - {name: a22, unit: rad, doc: "pylon (prosthetic shank) angle"}
  - {name: thA, unit: rad, doc: "four-bar link AD angle"}
  - {name: thB, unit: rad, doc: "four-bar link BC angle"}
  - {name: b2,  unit: rad, doc: "prosthetic foot angle from the horizontal"}
parameters:
  g:      {value: 9.81, unit: m/s^2, kind: acceleration, doc: "gravity"}
  l_t2:   {value: 0.38, unit: m, kind: length, doc: "socket, H to A"}
  m_t2:   {value: 1.0, unit: kg, kind: mass, doc: "socket without link AB"}
  c_t2:   {value: 0.30, unit: m, kind: length, doc: "socket centre of mass from H"}
  I_t2:   {value: 0.01, unit: kg m^2, kind: inertia, doc: "socket about its centre of mass"}
  l_AB:   {value: 0.0225, unit: m, kind: length, doc: "TABLE 1"}
  m_AB:   {value: 0.333, unit: kg, kind: mass, doc: "TABLE 1"}
  I_AB:   {value: 1.45079e-4, unit: kg m^2, kind: inertia, doc: "TABLE 1, 145079 g mm^2"}
  l_AD:   {value: 0.167, unit: m, kind: length, doc: "TABLE 1"}
  m_AD:   {value: 0.2444, unit: kg, kind: mass, doc: "TABLE 1"}
  I_AD:   {value: 8.52553e-4, unit: kg m^2, kind: inertia, doc: "TABLE 1, 852553 g mm^2"}
  l_BC:   {value: 0.078, unit: m, kind: length, doc: "TABLE 1"}
  m_BC:   {value: 0.1356, unit: kg, kind: mass, doc: "TABLE 1"}
  I_BC:   {value: 1.18791e-4, unit: kg m^2, kind: inertia, doc: "TABLE 1, 118791 g mm^2"}
  l_CD:   {value: 0.0992, unit: m, kind: length, doc: "TABLE 1"}
  m_CD:   {value: 0.1967, unit: kg, kind: mass, doc: "TABLE 1"}
  I_CD:   {value: 3.40507e-4, unit: kg m^2, kind: inertia, doc: "TABLE 1, 340507 g mm^2"}
  gamma1: {value: 90, unit: deg, kind: angle, doc: "socket to link AB"}
  gamma2: {value: 24, unit: deg, kind: angle, doc: "pylon to link CD"}
  l_s2:   {value: 0.31225, unit: m, kind: length, doc: "pylon, D to ankle"}
  m_s2:   {value: 0.5, unit: kg, kind: mass, doc: "pylon without link CD"}
  c_s2:   {value: 0.156125, unit: m, kind: length, doc: "pylon centre of mass from D"}
  I_s2:   {value: 0.00406, unit: kg m^2, kind: inertia, doc: "pylon about its centre of mass"}
  l_f2:   {value: 0.266, unit: m, kind: length, doc: "prosthetic foot length, heel to toe"}
  r_f2:   {value: 0.25, unit: "1", kind: ratio, doc: "heel-to-ankle share of the foot length"}
  m_f2:   {value: 0.6, unit: kg, kind: mass, doc: "prosthetic foot"}
  I_f2:   {value: 0.00354, unit: kg m^2, kind: inertia, doc: "prosthetic foot about its centre of mass"}
  cylinder_upper_offset: {value: 0.0, unit: m, kind: offset, doc: "hydraulic cylinder's upper mount from B along the socket, down positive (0: at B, MODEL.md)"}
  cylinder_lower_offset: {value: 0.0, unit: m, kind: offset, doc: "hydraulic cylinder's lower mount from D along the pylon, down positive (0: at D, MODEL.md)"}
points:
  H:        {at: [x, y]}
  A:        {from: H, length: l_t2, angle: a2}
  B:        {from: A, length: l_AB, angle: a2 - gamma1}
  D:        {from: A, length: l_AD, angle: thA}
  C_via_B:  {from: B, length: l_BC, angle: thB}
  C_via_D:  {from: D, length: l_CD, angle: a22 + pi + gamma2}
  ankle2:   {from: D, length: l_s2, angle: a22}
  heel2:    {from: ankle2, length: r_f2*l_f2, foot_angle: b2 + pi}
  toe2:     {from: ankle2, length: (1 - r_f2)*l_f2, foot_angle: b2}
  cylinder_upper: {from: B, length: cylinder_upper_offset, angle: a2}
  cylinder_lower: {from: D, length: cylinder_lower_offset, angle: a22}
  socket_com: {from: H, length: c_t2, angle: a2}
  AB_com:   {from: A, length: l_AB/2, angle: a2 - gamma1}
  AD_com:   {from: A, length: l_AD/2, angle: thA}
  BC_com:   {from: B, length: l_BC/2, angle: thB}
  CD_com:   {from: D, length: l_CD/2, angle: a22 + pi + gamma2}
  pylon_com: {from: D, length: c_s2, angle: a22}
  foot2_com: {midpoint: [heel2, toe2]}
bodies:
  socket:         {mass: m_t2, com: socket_com, angle: a2, inertia: I_t2}
  link_AB:        {mass: m_AB, com: AB_com, angle: a2 - gamma1, inertia: I_AB}
  link_AD:        {mass: m_AD, com: AD_com, angle: thA, inertia: I_AD}
  link_BC:        {mass: m_BC, com: BC_com, angle: thB, inertia: I_BC}
  link_CD:        {mass: m_CD, com: CD_com, angle: a22 + pi + gamma2, inertia: I_CD}
  pylon:          {mass: m_s2, com: pylon_com, angle: a22, inertia: I_s2}
  prosthetic_foot: {mass: m_f2, com: foot2_com, angle: b2, inertia: I_f2}
constraints:
  four_bar_closure: {coincide: [C_via_B, C_via_D]}
force_elements:
  hydraulic_cylinder: {between: [cylinder_upper, cylinder_lower]}
joints:
  knee2: {angle: a2 - a22}
  ankle2: {angle: b2 - a22}
# The closure fixes thA and thB; Newton starts from the open (working) assembly near the straight
# knee, rotated with the socket and the pylon. On that branch D is below A, i.e. cos(thA) > 0 (D =
# A + l_AD u(thA)); the crossed assembly has D above A.
assembly:
  unknowns: {thA: "a22 + 0.011740 + 0.5*(a2 - a22)", thB: "a2 - 0.205124"}
  branch: "cos(thA)"
# The passive elements and the params/prosthesis.yaml entries that hold their constants: the
# hydraulic cylinder (Eqs. 7-8), the knee's extension stop (no hyperextension; flexion is the
# cylinder's) and the passive foot about the ankle with its range stops (MODEL.md).
passive_elements:
  hydraulic_cylinder: {law: linear_spring_damper, element: hydraulic_cylinder, stiffness: hydraulic_stiffness,
                       damping: hydraulic_damping, rest_length: hydraulic_rest_length}
  knee2_extension_stop: {law: joint_spring, joint: knee2, lower: knee_stop_angle, stop_stiffness: knee_stop_stiffness,
                         stop_damping: knee_stop_damping, stop_damping_depth: stop_damping_depth}
  ankle2_spring: {law: joint_spring, joint: ankle2, stiffness: ankle_stiffness, damping: ankle_damping,
                  neutral: ankle_neutral, lower: ankle_range_lower, upper: ankle_range_upper,
                  stop_stiffness: ankle_stop_stiffness, stop_damping: ankle_stop_damping,
                  stop_damping_depth: stop_damping_depth}
# What fit_knee's k and c are for this knee.
knee_fit: {k: hydraulic_stiffness, c: hydraulic_damping}
# The stick figure: the socket, the four-bar (A-B, A-D, B-C, C-D; C drawn where link BC ends),
# the pylon from D and the foot.
drawing: {segments: [[H, A], [A, B], [A, D], [B, C_via_B], [C_via_B, D], [D, ankle2], [heel2, toe2]], foot: [heel2, toe2]}
