# The human-like gait search (apps/search_gait, runtime/walker/gait_search.hpp): what one evaluation
# simulates and how its gait-quality report (params/gait_quality.yaml) becomes one cost. Every
# term is normalised by its target, so a gait that meets all targets costs about 3-4.
strides_per_evaluation: {value: 6,   unit: "1", note: "strides walked per evaluation; the cost is of the last complete cycle, the periodicity of the last two strides"}
max_time_per_stride:    {value: 2.5, unit: s,   note: "simulated-time cap per requested stride (a walk that stalls ends there)"}
weight_force:           {value: 0.5, unit: "1", note: "healthy foot's vertical force vs the force plate, per 0.2 body weights RMS"}
weight_force_peak:      {value: 1.0, unit: "1", note: "per 0.1 body weights of each foot's vertical force peak above target_grf_peak"}
weight_contact_phases:  {value: 1.0, unit: "1", note: "per contact phase of either foot beyond target_contact_phases (bouncing)"}
weight_hyperextension:  {value: 1.0, unit: "1", note: "per degree of healthy knee angle below target_healthy_knee_min"}
weight_prosthetic_swing: {value: 1.0, unit: "1", note: "per 5 deg of prosthetic knee swing peak below target_prosthetic_knee_peak_min"}
weight_speed:           {value: 1.0, unit: "1", note: "times ((speed - band centre) / band half-width)^2 of the target speed band"}
weight_periodicity:     {value: 5.0, unit: "1", note: "times |S (s_last - s_previous)|, the Eq. (18) state at the last two prosthetic strikes (1 on angles [rad], 0.1 s on rates): a period-1 gait has 0"}
weight_stance_share:    {value: 1.0, unit: "1", note: "per target_stance_share_tolerance (5 %) of either foot's stance share away from the measured one: no foot dragging through swing"}
fall_cost:              {value: 50,  unit: "1", note: "cost of a walk that falls, stalls or fails"}
fall_cost_per_stride:   {value: 10,  unit: "1", note: "plus this per stride it did not walk"}
