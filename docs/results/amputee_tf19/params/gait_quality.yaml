# The gait-quality report (runtime/walker/gait_quality.hpp; walk and search_gait write gait_quality.json):
# how a gait of the coupled model is compared with the measured able-bodied cycle, and the targets
# it is judged by (MODEL.md: what "walks like a person" means for this model).
phase_points:      {value: 101, unit: "1", note: "points of the 0-100 % gait-cycle grid the curves are compared on"}
contact_threshold: {value: 20,  unit: N,   note: "a foot is in contact while its vertical force exceeds this: the force plate's grf_20N events use the same level"}
target_thigh_rms:  {value: 5,   unit: deg, note: "healthy thigh angle vs measured, RMS over the cycle"}
target_knee_rms:   {value: 8,   unit: deg, note: "healthy knee angle vs measured"}
target_ankle_rms:  {value: 6,   unit: deg, note: "healthy ankle angle vs measured"}
target_healthy_knee_min: {value: -2, unit: deg, note: "the healthy knee never hyperextends beyond this"}
target_prosthetic_knee_peak_min: {value: 45, unit: deg, note: "the prosthetic knee's swing flexion peak at least this (measured knee: 65 deg)"}
target_grf_peak:   {value: 1.5, unit: body weights, note: "vertical force peak of each foot (force plate: 1.03-1.06)"}
target_grf_rms:    {value: 0.2, unit: body weights, note: "healthy foot's vertical force vs the force plate, RMS over the cycle"}
target_contact_phases: {value: 1, unit: "1", note: "contact phases per foot per cycle (no bouncing)"}
target_stance_share_tolerance: {value: 5, unit: "%", note: "each foot's stance share of its cycle (force above contact_threshold) within this many percentage points of the force plate's (65 % for the bundled cycle): a foot that drags through swing is not one contact phase of a person"}
target_speed_min:  {value: 0.87, unit: m/s, note: "the data's 0.97 m/s - 0.1"}
target_speed_max:  {value: 1.07, unit: m/s, note: "the data's 0.97 m/s + 0.1"}
