# Passive limits of the healthy joints (MODEL.md "Healthy-limb drive: CPG", last paragraphs): a
# real knee's ligaments stop hyperextension and a real ankle has a range. They act in the coupled
# model (runtime/walker/coupled_gait.cpp) in addition to the CPG torques, with the stop law of every
# joint stop: tau = max(0, k_s d + c_s min(d/d_s, 1) dd/dt), d the penetration past the limit.
knee_stop_angle:      {value: 0.0,      unit: rad,       note: "extension stop on the healthy knee angle a1 - a11 (no hyperextension)"}
knee_stop_stiffness:  {value: 2000,     unit: N m/rad,   note: "= the prosthetic knee stop (params/prosthesis.yaml), MODEL.md"}
knee_stop_damping:    {value: 20,       unit: N m s/rad, note: "= the prosthetic knee stop"}
ankle_range_lower:    {value: -0.523599, unit: rad,      note: "plantarflexion limit of the ankle angle b1 - a11, -30 deg (MODEL.md)"}
ankle_range_upper:    {value: 0.436332, unit: rad,       note: "dorsiflexion limit, +25 deg (MODEL.md)"}
ankle_stop_stiffness: {value: 2000,     unit: N m/rad,   note: "= the prosthetic ankle's range stops"}
ankle_stop_damping:   {value: 10,       unit: N m s/rad, note: "= the prosthetic ankle's range stops"}
stop_damping_depth:   {value: 0.017453, unit: rad,       note: "d_s = 1 deg, as params/prosthesis.yaml"}
