# Passive elements of the single-axis knee prosthesis (models/prosthesis_single_axis.yaml): the
# knee's rotational hydraulic unit tau = -k (theta - theta_0) - c dtheta/dt with its extension
# stop, and the same passive foot as the four-bar prosthesis (params/prosthesis.yaml). A parameter
# of the description given here overrides its value. fit_range: the bounds of fit_knee --free.
knee_stiffness:       {value: 20,    unit: N m/rad,   fit_range: [0.5, 2000], note: "k of the rotational unit; about the four-bar cylinder's k times its moment arm squared (20400 N/m x (3 cm)^2)"}
knee_damping:         {value: 1.0,   unit: N m s/rad, fit_range: [0.01, 200], note: "c of the rotational unit (the four-bar's c = 0.05 k, times the arm squared)"}
knee_alignment_offset: {value: 0.0, unit: m,     fit_range: [-0.01, 0.04], note: "knee axis behind the socket's axis, posterior positive (description parameter; a prosthetist aligns it behind the load line for stance stability)"}
knee_neutral:         {value: 0.0,   unit: rad,     fit_range: [-0.15, 0.15], note: "knee angle where the unit's spring is relaxed (full extension)"}
knee_stop_angle:      {value: 0.0,   unit: rad,     fit_range: [-0.15, 0.10], note: "extension stop on the knee angle a2 - a22 (no hyperextension); free in a fit, it is where a marker-based knee angle reads the straight knee (Plug-in Gait reads it a few degrees negative)"}
knee_stop_stiffness:  {value: 2000,  unit: N m/rad, note: "stiff one-sided spring of the stop (~35 N m/deg)"}
knee_stop_damping:    {value: 20,    unit: N m s/rad, note: "stop damping c_s, ramped in over stop_damping_depth"}
stance_damping:       {value: 0.0,   unit: N m s/rad, fit_range: [0, 2000], note: "weight-activated stance control: extra knee damping while the heel bears weight (3R80-type knees); 0: none"}
stance_engage_depth:  {value: 0.001, unit: m,       note: "h: the stance control is half closed at 2 h of heel penetration (under load), 98 % at 4 h, open at touch"}
ankle_stiffness:      {value: 300,   unit: N m/rad, fit_range: [0, 2000], note: "passive foot about the ankle (MODEL.md: about 300 N m/rad; 0 = the paper's free foot)"}
ankle_damping:        {value: 2,     unit: N m s/rad, fit_range: [0, 50], note: "MODEL.md default"}
ankle_neutral:        {value: 0.0,   unit: rad,     note: "foot perpendicular to the pylon (ankle angle b2 - a22 = 0)"}
ankle_range_lower:    {value: -0.35, unit: rad,     note: "plantarflexion limit, -20 deg"}
ankle_range_upper:    {value: 0.35,  unit: rad,     note: "dorsiflexion limit, +20 deg"}
ankle_stop_stiffness: {value: 2000,  unit: N m/rad, note: "range stops"}
ankle_stop_damping:   {value: 10,    unit: N m s/rad, note: "range stops"}
stop_damping_depth:   {value: 0.017453, unit: rad,  note: "d_s = 1 deg: every stop's damping ramps in over its first d_s of penetration (MODEL.md)"}
