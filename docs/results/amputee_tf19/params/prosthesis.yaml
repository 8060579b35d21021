# Passive elements of the prosthesis (MODEL.md "Hydraulic cylinder (Eqs. 7-8)" and the ankle note).
# A parameter of models/prosthesis.yaml given here overrides the description's value. fit_range:
# the bounds of fit_knee --free for that parameter.
hydraulic_stiffness:   {value: 20400, unit: N/m,   fit_range: [500, 2.0e5], note: "k, paper section 3.2"}
hydraulic_damping:     {value: 1020,  unit: N s/m, fit_range: [1, 2.0e4], note: "c = 0.05 k, paper section 3.2"}
hydraulic_rest_length: {value: 0.16879, unit: m,   fit_range: [0.150, 0.190], note: "l0 = 168.79 mm (Eq. 7)"}
cylinder_upper_offset: {value: 0.0,   unit: m,     fit_range: [-0.04, 0.04], note: "cylinder's upper mount from B along the socket, down positive (description parameter)"}
cylinder_lower_offset: {value: 0.0,   unit: m,     fit_range: [-0.02, 0.06], note: "cylinder's lower mount from D down the pylon (description parameter)"}
knee_stop_angle:       {value: 0.0,   unit: rad,   note: "extension stop on the knee angle a2 - a22 (no hyperextension)"}
knee_stop_stiffness:   {value: 2000,  unit: N m/rad, note: "stiff one-sided spring of the stop (~35 N m/deg)"}
knee_stop_damping:     {value: 20,    unit: N m s/rad, note: "stop damping c_s, ramped in over stop_damping_depth"}
ankle_stiffness:       {value: 300,   unit: N m/rad, fit_range: [0, 2000], note: "passive foot about the ankle (MODEL.md: about 300 N m/rad; 0 = the paper's free foot)"}
ankle_damping:         {value: 2,     unit: N m s/rad, fit_range: [0, 50], note: "MODEL.md default"}
ankle_neutral:         {value: 0.0,   unit: rad,   note: "foot perpendicular to the pylon (ankle angle b2 - a22 = 0)"}
ankle_range_lower:     {value: -0.35, unit: rad,   note: "plantarflexion limit, -20 deg"}
ankle_range_upper:     {value: 0.35,  unit: rad,   note: "dorsiflexion limit, +20 deg"}
ankle_stop_stiffness:  {value: 2000,  unit: N m/rad, note: "range stops"}
ankle_stop_damping:    {value: 10,    unit: N m s/rad, note: "range stops"}
stop_damping_depth:    {value: 0.017453, unit: rad, note: "d_s = 1 deg: every stop's damping ramps in over its first d_s of penetration, tau = max(0, k_s d + c_s min(d/d_s, 1) dd/dt), so the torque is continuous at stop entry (MODEL.md)"}
