# TF19, sound side (side R, trial 0p8_05, stride 7143), imported by import_strides from data/amputee/hood2020_strides.csv lines 84 87 89 90 and 'data/amputee/subjects.csv', line 6.
# TF19: segment lengths from height 1.6 m (thigh 0.392, shank 0.3936, foot 0.2432, ankle height 0.0624 m); sound heel strike at 56.95 % of the prosthetic cycle (estimated: both feet on the ground in both double supports; the two chains then differ by 17.01 mm RMS); kinematic stride length 1.164 m; stride time 1.455 s (estimated: stride length / belt speed 0.8 m/s)
height: {value: 1.6, unit: "m", note: "subject table"}
body_mass: {value: 59, unit: "kg", note: "subject table, with the prosthesis"}
subject_thigh_length: {value: 0.392, unit: "m", note: "0.245 x height (Winter 2009, Table 4.1)"}
subject_shank_length: {value: 0.3936, unit: "m", note: "0.246 x height (Winter 2009, Table 4.1)"}
belt_speed: {value: 0.8, unit: "m/s", note: "treadmill belt, from the trial name 0p8_05"}
stride_time: {value: 1.4550461, unit: "s", note: "estimated: kinematic stride length / belt speed (import_strides; about +-10 %)"}
stride_length: {value: 1.1640369, unit: "m", note: "kinematic: the supporting feet's retreat in the hip frame over a cycle"}
contralateral_heel_strike: {value: 43.05, unit: "%", note: "the other side's heel strike in this side's cycle, estimated: both chains equally deep in both double supports"}
double_support_mismatch: {value: 0.017013681, unit: "m", note: "RMS depth difference of the two chains over the double supports"}
toe_off: {value: 69, unit: "%", note: "the toe most behind the hip (Zeni et al. 2008)"}
stance_penetration: {value: 0.003, unit: "m", note: "target mean sole penetration of a straight prosthetic leg over stance (params/stride_import.yaml)"}
side: {text: "sound"}
amputated_side: {text: "Left"}
knee: {text: "3R80 Obk"}
foot: {text: "AllPro FI"}
