# Passive elements of the prosthesis (MODEL.md "Hydraulic cylinder (Eqs. 7-8)" and the ankle note).
hydraulic_stiffness:   {value: 20400, unit: N/m,   note: "k, paper section 3.2"}
hydraulic_damping:     {value: 1020,  unit: N s/m, note: "c = 0.05 k, paper section 3.2"}
hydraulic_rest_length: {value: 0.16879, unit: m,   note: "l0 = 168.79 mm (Eq. 7)"}
knee_stop_angle:       {value: 0.0,   unit: rad,   note: "extension stop on the knee angle a2 - a22 (no hyperextension)"}
knee_stop_stiffness:   {value: 2000,  unit: N m/rad, note: "stiff one-sided spring of the stop (~35 N m/deg)"}
knee_stop_damping:     {value: 20,    unit: N m s/rad, note: "stop damping c_s, ramped in over stop_damping_depth"}
ankle_stiffness:       {value: 300,   unit: N m/rad, note: "passive foot about the ankle (MODEL.md: about 300 N m/rad; 0 = the paper's free foot)"}
ankle_damping:         {value: 2,     unit: N m s/rad, note: "MODEL.md default"}
ankle_neutral:         {value: 0.0,   unit: rad,   note: "foot perpendicular to the pylon (ankle angle b2 - a22 = 0)"}
ankle_range_lower:     {value: -0.35, unit: rad,   note: "plantarflexion limit, -20 deg"}
ankle_range_upper:     {value: 0.35,  unit: rad,   note: "dorsiflexion limit, +20 deg"}
ankle_stop_stiffness:  {value: 2000,  unit: N m/rad, note: "range stops"}
ankle_stop_damping:    {value: 10,    unit: N m s/rad, note: "range stops"}
stop_damping_depth:    {value: 0.017453, unit: rad, note: "d_s = 1 deg: every stop's damping ramps in over its first d_s of penetration, tau = max(0, k_s d + c_s min(d/d_s, 1) dd/dt), so the torque is continuous at stop entry (MODEL.md)"}
