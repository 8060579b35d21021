# A test description (tests/test_model_loading.cpp): the single-axis knee of
# models/prosthesis_single_axis.yaml with a new mechanism, an elastic strap between the socket and
# the pylon beside the knee (two new points, a new force element and its linear_spring_damper law;
# at its rest length with the knee straight, it pulls the knee towards extension). It is not built
# in: the tests compile and load it at run time. With strap_stiffness = strap_damping = 0 it is
# the single-axis knee exactly.
model: single_axis_with_strap
subsystem: prosthesis
coordinates:
  - {name: x,   unit: m,   doc: "hip horizontal position"}
  - {name: y,   unit: m,   doc: "hip height"}
  - {name: a2,  unit: rad, doc: "residual thigh / socket angle"}
  - {name: a22, unit: rad, doc: "pylon (prosthetic shank) angle"}
  - {name: b2,  unit: rad, doc: "prosthetic foot angle from the horizontal"}
parameters:
  g:      {value: 9.81, unit: m/s^2, kind: acceleration, doc: "gravity"}
  l_t2:   {value: 0.40, unit: m, kind: length, doc: "socket, H to the knee axis (2 cm below the four-bar's A)"}
  m_t2:   {value: 1.0, unit: kg, kind: mass, doc: "socket (as the four-bar's)"}
  c_t2:   {value: 0.30, unit: m, kind: length, doc: "socket centre of mass from H"}
  I_t2:   {value: 0.01, unit: kg m^2, kind: inertia, doc: "socket about its centre of mass"}
  m_knee: {value: 0.9097, unit: kg, kind: mass, doc: "knee housing at the axis: the four-bar's four links (TABLE 1)"}
  knee_alignment_offset: {value: 0.0, unit: m, kind: length, doc: "knee axis behind the socket's axis (posterior positive); the ankle stays on the axis"}
  l_s2:   {value: 0.46, unit: m, kind: length, doc: "pylon, knee axis to ankle (the straight leg as long as the four-bar's)"}
  m_s2:   {value: 0.5, unit: kg, kind: mass, doc: "pylon"}
  c_s2:   {value: 0.23, unit: m, kind: length, doc: "pylon centre of mass from the knee axis"}
  I_s2:   {value: 0.00406, unit: kg m^2, kind: inertia, doc: "pylon about its centre of mass"}
  l_f2:   {value: 0.266, unit: m, kind: length, doc: "prosthetic foot length, heel to toe"}
  r_f2:   {value: 0.25, unit: "1", kind: ratio, doc: "heel-to-ankle share of the foot length"}
  m_f2:   {value: 0.6, unit: kg, kind: mass, doc: "prosthetic foot"}
  I_f2:   {value: 0.00354, unit: kg m^2, kind: inertia, doc: "prosthetic foot about its centre of mass"}
  strap_upper_distance: {value: 0.05, unit: m, kind: length, doc: "the strap's upper anchor: on the socket's normal at the hip, this far from its axis"}
  strap_lower_distance: {value: 0.04, unit: m, kind: length, doc: "its lower anchor: on the pylon's normal at the knee axis, this far from its axis (the same side)"}
points:
  H:         {at: [x, y]}
  # The alignment: the knee axis sits knee_alignment_offset behind the socket's axis and the pylon
  # brings the ankle back onto it, so the straight leg's ankle stays l_t2 + l_s2 below the hip. An
  # axis behind the load line keeps a passive knee straight in stance (the prosthetist's bench
  # alignment); 0 is the axis on the line.
  knee_line: {from: H, length: l_t2, angle: a2}
  knee2:     {from: knee_line, length: knee_alignment_offset, angle: a2 - pi/2}
  pylon_end: {from: knee2, length: l_s2, angle: a22}
  ankle2:    {from: pylon_end, length: knee_alignment_offset, angle: a22 + pi/2}
  heel2:     {from: ankle2, length: r_f2*l_f2, foot_angle: b2 + pi}
  toe2:      {from: ankle2, length: (1 - r_f2)*l_f2, foot_angle: b2}
  socket_com: {from: H, length: c_t2, angle: a2}
  pylon_com: {from: knee2, length: c_s2, angle: a22}
  foot2_com: {midpoint: [heel2, toe2]}
  strap_upper: {from: H, length: strap_upper_distance, angle: a2 + pi/2}
  strap_lower: {from: knee2, length: strap_lower_distance, angle: a22 + pi/2}
bodies:
  socket:          {mass: m_t2, com: socket_com, angle: a2, inertia: I_t2}
  knee_housing:    {mass: m_knee, com: knee2}
  pylon:           {mass: m_s2, com: pylon_com, angle: a22, inertia: I_s2}
  prosthetic_foot: {mass: m_f2, com: foot2_com, angle: b2, inertia: I_f2}
force_elements:
  extension_strap: {between: [strap_upper, strap_lower]}
joints:
  knee2: {angle: a2 - a22}
  ankle2: {angle: b2 - a22}
# Constants in params/prosthesis_single_axis.yaml: the knee's rotational hydraulic unit,
# tau = -k (theta - theta_0) - c dtheta/dt, with its extension stop, its weight-activated stance
# control, and the passive foot.
passive_elements:
  knee2_hydraulic: {law: joint_spring, joint: knee2, stiffness: knee_stiffness, damping: knee_damping,
                    neutral: knee_neutral, lower: knee_stop_angle, stop_stiffness: knee_stop_stiffness,
                    stop_damping: knee_stop_damping, stop_damping_depth: stop_damping_depth}
  # Weight-activated stance control (a 3R80-type knee): flexion damping while the heel bears weight;
  # stance_damping 0 (the default constants) is a knee without it.
  knee2_stance_control: {law: weight_activated_damper, joint: knee2, damping: stance_damping,
                         engage_depth: stance_engage_depth, load_point: heel2}
  extension_strap: {law: linear_spring_damper, element: extension_strap, stiffness: strap_stiffness,
                    damping: strap_damping, rest_length: strap_rest_length}
  ankle2_spring: {law: joint_spring, joint: ankle2, stiffness: ankle_stiffness, damping: ankle_damping,
                  neutral: ankle_neutral, lower: ankle_range_lower, upper: ankle_range_upper,
                  stop_stiffness: ankle_stop_stiffness, stop_damping: ankle_stop_damping,
                  stop_damping_depth: stop_damping_depth}
knee_fit: {k: knee_stiffness, c: knee_damping}
drawing: {segments: [[H, knee2], [knee2, ankle2], [heel2, toe2]], foot: [heel2, toe2]}
