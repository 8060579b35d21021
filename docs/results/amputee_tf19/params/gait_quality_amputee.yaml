# The gait-quality report against an amputee's record pair (walk, find_gait, search_gait
# --reference DIR/CODE; runtime/walker/gait_quality.hpp): the healthy leg from its own heel strike
# against the sound side, the prosthetic leg from its own heel strike against the prosthetic side,
# and the targets an amputee-like gait is judged by (issue 33, item 5). Used instead of the
# able-bodied targets of gait_quality.yaml, whose phase_points and contact_threshold still apply.
target_sound_thigh_rms:      {value: 5, unit: deg, note: "healthy thigh vs the sound side's, RMS over the cycle"}
target_sound_knee_rms:       {value: 8, unit: deg, note: "healthy knee vs the sound side's"}
target_sound_ankle_rms:      {value: 6, unit: deg, note: "healthy ankle vs the sound side's"}
target_prosthetic_thigh_rms: {value: 6, unit: deg, note: "prosthetic (stump) thigh a2 vs the prosthetic side's"}
target_prosthetic_knee_rms:  {value: 6, unit: deg, note: "prosthetic knee a2 - a22 vs the prosthetic side's"}
target_prosthetic_knee_stance_max: {value: 5, unit: deg, note: "largest prosthetic knee flexion in stance (the window below): a passive knee aligned behind the load line stays straight"}
prosthetic_stance_window:    {value: 40, unit: "%", note: "stance for the knee's stance maximum: 0 to this % of the prosthetic cycle from its heel strike"}
target_speed_tolerance:      {value: 0.05, unit: m/s, note: "walking speed within this of the record's belt_speed"}
target_grf_peak:             {value: 1.5, unit: body weights, note: "vertical force peak of each foot"}
target_contact_phases:       {value: 1, unit: "1", note: "contact phases per foot per cycle (no bouncing)"}
