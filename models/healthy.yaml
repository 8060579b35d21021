# The healthy subsystem r (MODEL.md "Subsystems and coordinates", "Body parameters"): the trunk
# as a point mass at the hip H (the trunk stays vertical), the healthy thigh, shank and foot, and
# the residual thigh (stump) that the prosthesis socket is rigidly attached to.
model: healthy
subsystem: healthy
coordinates:
  - {name: x,   unit: m,   doc: "hip horizontal position"}
  - {name: y,   unit: m,   doc: "hip height"}
  - {name: a1,  unit: rad, doc: "healthy thigh angle"}
  - {name: a2,  unit: rad, doc: "residual thigh (stump) angle"}
  - {name: a11, unit: rad, doc: "healthy shank angle"}
  - {name: b1,  unit: rad, doc: "healthy foot angle from the horizontal"}
parameters:
  g:       {value: 9.81, unit: m/s^2, kind: acceleration, doc: "gravity"}
  m_trunk: {value: 47.46, unit: kg, kind: mass, doc: "head-arms-trunk, a point mass at H"}
  l_t1:    {value: 0.42875, unit: m, kind: length, doc: "healthy thigh"}
  m_t1:    {value: 7.0, unit: kg, kind: mass}
  c_t1:    {value: 0.18565, unit: m, kind: length, doc: "thigh centre of mass from the hip"}
  I_t1:    {value: 0.13425, unit: kg m^2, kind: inertia}
  l_s1:    {value: 0.4305, unit: m, kind: length, doc: "healthy shank"}
  m_s1:    {value: 3.255, unit: kg, kind: mass}
  c_s1:    {value: 0.18641, unit: m, kind: length, doc: "shank centre of mass from the knee"}
  I_s1:    {value: 0.05502, unit: kg m^2, kind: inertia}
  l_f1:    {value: 0.266, unit: m, kind: length, doc: "healthy foot length, heel to toe"}
  r_f1:    {value: 0.25, unit: "1", kind: ratio, doc: "heel-to-ankle share of the foot length"}
  m_f1:    {value: 1.015, unit: kg, kind: mass}
  I_f1:    {value: 0.0162, unit: kg m^2, kind: inertia}
  m_st:    {value: 4.2, unit: kg, kind: mass, doc: "residual thigh (stump)"}
  c_st:    {value: 0.15, unit: m, kind: length, doc: "stump centre of mass from the hip"}
  I_st:    {value: 0.06, unit: kg m^2, kind: inertia}
points:
  H:         {at: [x, y]}
  knee1:     {from: H, length: l_t1, angle: a1}
  ankle1:    {from: knee1, length: l_s1, angle: a11}
  heel1:     {from: ankle1, length: r_f1*l_f1, foot_angle: b1 + pi}
  toe1:      {from: ankle1, length: (1 - r_f1)*l_f1, foot_angle: b1}
  thigh1_com: {from: H, length: c_t1, angle: a1}
  shank1_com: {from: knee1, length: c_s1, angle: a11}
  foot1_com: {midpoint: [heel1, toe1]}
  stump_com: {from: H, length: c_st, angle: a2}
bodies:
  trunk:         {mass: m_trunk, com: H}
  healthy_thigh: {mass: m_t1, com: thigh1_com, angle: a1, inertia: I_t1}
  healthy_shank: {mass: m_s1, com: shank1_com, angle: a11, inertia: I_s1}
  healthy_foot:  {mass: m_f1, com: foot1_com, angle: b1, inertia: I_f1}
  stump:         {mass: m_st, com: stump_com, angle: a2, inertia: I_st}
joints:
  hip1:   {angle: a1}
  hip2:   {angle: a2}
  knee1:  {angle: a1 - a11}
  ankle1: {angle: b1 - a11}
# The passive limits of the healthy knee (extension stop) and ankle (range), constants in
# params/healthy_joints.yaml (MODEL.md "Healthy-limb drive: CPG"); the CPG drives the joints between them.
passive_elements:
  knee1_extension_stop: {law: joint_spring, joint: knee1, lower: knee_stop_angle, stop_stiffness: knee_stop_stiffness,
                         stop_damping: knee_stop_damping, stop_damping_depth: stop_damping_depth}
  ankle1_range: {law: joint_spring, joint: ankle1, lower: ankle_range_lower, upper: ankle_range_upper,
                 stop_stiffness: ankle_stop_stiffness, stop_damping: ankle_stop_damping,
                 stop_damping_depth: stop_damping_depth}
# The stick figure: thigh, shank and foot (the ankle lies on the heel-toe line).
drawing: {segments: [[H, knee1], [knee1, ankle1], [heel1, toe1]], foot: [heel1, toe1]}
