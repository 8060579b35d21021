# The damping study of TF19's gait (docs/amputees.md section 3): space_sound_leg.yaml without the
# knee's two damping entries, which cpg_start_low_swing_damping.yaml fixes at a low swing damping.
# space_sound_leg.yaml was: space_whole.yaml's entries of the knee and the ankle, with their stiffness-proportional
# damping, and the knee's stiffness floor lowered to 5 N m/rad. The hips, the start and the CPG
# phase stay at the base CPG file's and the start file's values, so CMA-ES searches 20 dimensions
# instead of 35.
free:
  # trajectory network (Eq. 14): where each joint's reference is centred and how far it swings
  - {name: offset_knee,    unit: rad, lower: 0.20,  upper: 0.90}
  - {name: offset_ankle,   unit: rad, lower: -0.20, upper: 0.45}
  - {name: amplitude_knee, unit: rad, lower: 0.50,  upper: 1.60}
  - {name: amplitude_ankle, unit: rad, lower: 0.10, upper: 0.70}
  # the knee's and the ankle's phase relative to the hips (in-phase and quadrature drive)
  - {name: w_knee_hip1,    unit: "1", lower: -0.8,  upper: 0.8}
  - {name: wv_knee_hip1,   unit: "1", lower: -1.2,  upper: 0.8}
  - {name: w_ankle_knee,   unit: "1", lower: -0.8,  upper: 0.8}
  - {name: wv_ankle_knee,  unit: "1", lower: -0.8,  upper: 0.8}
  # stiffness network (Eq. 13) and the joint damping (Eq. 12)
  - {name: k_min_knee,     unit: N*m/rad, lower: 5,    upper: 800}
  - {name: k_gain_knee,    unit: N*m/rad, lower: 100,  upper: 5000}
  - {name: k_min_ankle,    unit: N*m/rad, lower: 15,   upper: 500}
  - {name: k_gain_ankle,   unit: N*m/rad, lower: 60,   upper: 3000}
  - {name: damping_ankle,  unit: N*m*s/rad, lower: 1,  upper: 30}
  - {name: damping_per_stiffness_ankle, unit: s, lower: 0, upper: 0.05}
  # when in the cycle the knee and ankle stiffen, and the load feedback on stiffness
  - {name: w_s_from_trajectory_knee,  unit: "1", lower: -1.0, upper: 1.0}
  - {name: wv_s_from_trajectory_knee, unit: "1", lower: -1.0, upper: 1.0}
  - {name: w_s_from_trajectory_ankle, unit: "1", lower: -1.0, upper: 1.0}
  - {name: wv_s_from_trajectory_ankle, unit: "1", lower: -1.0, upper: 1.0}
