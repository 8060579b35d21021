# The damping study of TF19's gait (docs/amputees.md section 3): the search space of the sixth
# and seventh stages (../params/gait_search_space_tf19.yaml) with the knee's and the ankle's damping
# split into Eq. (12)'s constant part (its floor lowered to 1 N m s/rad) and a part proportional to
# the joint's stiffness, damping_per_stiffness (docs/cpg.md section 12). At the sixth stage's
# optimum the knee's constant damping (57.7 N m s/rad) against its swing stiffness (21.7 N m/rad)
# gives the swing knee a time constant of 2.7 s: a damper rather than a pendulum.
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
  - {name: damping_knee,   unit: N*m*s/rad, lower: 1,  upper: 60}
  - {name: damping_ankle,  unit: N*m*s/rad, lower: 1,  upper: 30}
  - {name: damping_per_stiffness_knee,  unit: s, lower: 0, upper: 0.08}
  - {name: damping_per_stiffness_ankle, unit: s, lower: 0, upper: 0.05}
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
