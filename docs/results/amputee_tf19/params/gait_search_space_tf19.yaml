# TF19's gait search space (docs/amputees.md): params/gait_search_space.yaml with the bounds the
# fourth stage ended on widened: the ankle's offset (upper 0.30 -> 0.45 rad), the healthy hip's
# amplitude (1.20 -> 1.50 rad), the knee's quadrature drive (-0.8 -> -1.2), and the knee's and the
# ankle's stiffness floors and gains (60/300/40/200 -> 20/100/15/60 N m/rad): the sound leg of a
# person on a locked passive knee is softer and swings wider than the able-bodied gait's.
free:
  # trajectory network (Eq. 14): where each joint's reference is centred and how far it swings
  - {name: offset_hip1,    unit: rad, lower: -0.05, upper: 0.40}
  - {name: offset_hip2,    unit: rad, lower: -0.05, upper: 0.40}
  - {name: offset_knee,    unit: rad, lower: 0.20,  upper: 0.90}
  - {name: offset_ankle,   unit: rad, lower: -0.20, upper: 0.45}
  - {name: amplitude_hip1, unit: rad, lower: 0.40,  upper: 1.50}
  - {name: amplitude_hip2, unit: rad, lower: 0.50,  upper: 1.40}
  - {name: amplitude_knee, unit: rad, lower: 0.50,  upper: 1.60}
  - {name: amplitude_ankle, unit: rad, lower: 0.10, upper: 0.70}
  # the knee's and the ankle's phase relative to the hips (in-phase and quadrature drive)
  - {name: w_knee_hip1,    unit: "1", lower: -0.8,  upper: 0.8}
  - {name: wv_knee_hip1,   unit: "1", lower: -1.2,  upper: 0.8}
  - {name: w_ankle_knee,   unit: "1", lower: -0.8,  upper: 0.8}
  - {name: wv_ankle_knee,  unit: "1", lower: -0.8,  upper: 0.8}
  # stiffness network (Eq. 13) and the joint damping (Eq. 12)
  - {name: k_min_hip1,     unit: N*m/rad, lower: 600,  upper: 2500}
  - {name: k_min_hip2,     unit: N*m/rad, lower: 600,  upper: 2500}
  - {name: k_min_knee,     unit: N*m/rad, lower: 20,   upper: 800}
  - {name: k_gain_knee,    unit: N*m/rad, lower: 100,  upper: 5000}
  - {name: k_min_ankle,    unit: N*m/rad, lower: 15,   upper: 500}
  - {name: k_gain_ankle,   unit: N*m/rad, lower: 60,   upper: 3000}
  - {name: damping_hip1,   unit: N*m*s/rad, lower: 40, upper: 250}
  - {name: damping_hip2,   unit: N*m*s/rad, lower: 40, upper: 250}
  - {name: damping_knee,   unit: N*m*s/rad, lower: 4,  upper: 60}
  - {name: damping_ankle,  unit: N*m*s/rad, lower: 2,  upper: 30}
  # when in the cycle the knee and ankle stiffen, and the load feedback on stiffness
  - {name: w_s_from_trajectory_knee,  unit: "1", lower: -1.0, upper: 1.0}
  - {name: wv_s_from_trajectory_knee, unit: "1", lower: -1.0, upper: 1.0}
  - {name: w_s_from_trajectory_ankle, unit: "1", lower: -1.0, upper: 1.0}
  - {name: wv_s_from_trajectory_ankle, unit: "1", lower: -1.0, upper: 1.0}
  - {name: fb_contact_stiffness, unit: "1", lower: 0.0, upper: 0.6}
  # the start: Eq. (18) angles and the CPG phase at the prosthetic heel strike
  - {name: "eta:a1",    unit: rad, lower: -0.45, upper: 0.0}
  - {name: "eta:a2",    unit: rad, lower: 0.15,  upper: 0.55}
  - {name: "eta:knee1", unit: rad, lower: 0.0,   upper: 0.4}
  - {name: "eta:knee2", unit: rad, lower: 0.0,   upper: 0.2}
  - {name: "eta:b1",    unit: rad, lower: -0.4,  upper: 0.1}
  - {name: cpg_phase,   unit: "1", lower: 0.30,  upper: 0.65}
