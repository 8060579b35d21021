# A free uniform rod (centre (x, y), angle th from the downward vertical) whose upper end is held
# at a pivot (px, py) by a loop-closure constraint. Used by tests/test_prescribed_pivot.cpp with
# px, py prescribed: the constraint then involves prescribed coordinates (Phi_p qdd_p and the
# matching Baumgarte terms), and the rod must swing as the closed-form pendulum on a moving pivot.
model: moving_pivot_rod
subsystem: rod
coordinates:
  - {name: px, unit: m,   doc: "pivot, horizontal"}
  - {name: py, unit: m,   doc: "pivot, height"}
  - {name: x,  unit: m,   doc: "rod centre, horizontal"}
  - {name: y,  unit: m,   doc: "rod centre, height"}
  - {name: th, unit: rad, doc: "rod angle from the downward vertical"}
parameters:
  g:     {value: 9.81, unit: m/s^2, kind: acceleration, doc: gravity}
  m_rod: {value: 1.5, unit: kg, kind: mass}
  l_rod: {value: 0.8, unit: m, kind: length}
  I_rod: {value: 0.08, unit: kg m^2, kind: inertia, doc: "m l^2 / 12"}
  m_pivot: {value: 0.5, unit: kg, kind: mass, doc: "the pivot's slider; with px, py prescribed it does not act on the rod"}
points:
  pivot:     {at: [px, py]}
  centre:    {at: [x, y]}
  upper_end: {from: centre, length: l_rod/2, angle: th + pi}
  lower_end: {from: centre, length: l_rod/2, angle: th}
bodies:
  rod: {mass: m_rod, com: centre, angle: th, inertia: I_rod}
  pivot_slider: {mass: m_pivot, com: pivot}
constraints:
  hinge: {coincide: [upper_end, pivot]}
joints:
  swing: {angle: th}
