# A double pendulum of two uniform rods hanging from a pivot whose position (px, py) is a
# coordinate. Used by tests/test_prescribed_pivot.cpp with px, py prescribed: the mass matrix then
# couples the rods to the pivot's acceleration (M_fp qdd_p), and the result must equal the
# fixed-pivot double pendulum in the effective gravity g - pivot acceleration.
# Angles follow MODEL.md: measured from the downward vertical, counter-clockwise positive.
model: moving_pivot_pendulum
subsystem: pendulum
coordinates:
  - {name: px,  unit: m,   doc: "pivot, horizontal"}
  - {name: py,  unit: m,   doc: "pivot, height"}
  - {name: th1, unit: rad, doc: "upper rod angle from the downward vertical"}
  - {name: th2, unit: rad, doc: "lower rod angle from the downward vertical"}
parameters:
  g:  {value: 9.81, unit: m/s^2, kind: acceleration, doc: "gravity"}
  l1: {value: 0.9, unit: m, kind: length}
  l2: {value: 0.6, unit: m, kind: length}
  m1: {value: 1.2, unit: kg, kind: mass}
  m2: {value: 0.8, unit: kg, kind: mass}
  I1: {value: 0.081, unit: kg m^2, kind: inertia, doc: "about the rod's centre, m1 l1^2 / 12"}
  I2: {value: 0.024, unit: kg m^2, kind: inertia, doc: "m2 l2^2 / 12"}
points:
  pivot:    {at: [px, py]}
  elbow:    {from: pivot, length: l1, angle: th1}
  tip:      {from: elbow, length: l2, angle: th2}
  rod1_com: {from: pivot, length: l1/2, angle: th1}
  rod2_com: {from: elbow, length: l2/2, angle: th2}
bodies:
  rod1: {mass: m1, com: rod1_com, angle: th1, inertia: I1}
  rod2: {mass: m2, com: rod2_com, angle: th2, inertia: I2}
joints:
  elbow: {angle: th1 - th2}
