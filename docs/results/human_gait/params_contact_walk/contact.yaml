# Contact constants found by the human-like gait search together with the CPG (apps/search_gait, docs/results/human_gait/search_contact/report.json): fitted through the walker to the measured vertical force.
# Foot-ground contact (MODEL.md "Foot-ground contact", paper TABLE 2), the same at every heel/toe.
contact_stiffness:    {value: 79035.315968320487, unit: N/m,   note: "human-like gait search (contact.yaml: 100000). K_N, Kelvin-Voigt stiffness (TABLE 2)"}
contact_damping:      {value: 804.78036084152166,  unit: N s/m, note: "human-like gait search (contact.yaml: 20). chi_N, Kelvin-Voigt damping (TABLE 2)"}
friction_coefficient: {value: 0.6,   unit: "1",   note: "mu, Coulomb friction (TABLE 2)"}
smoothing_normal:     {value: 1.0e6, unit: 1/m,   note: "C1, arctan smoothing of the contact switch (TABLE 2)"}
smoothing_friction:   {value: 1.0e4, unit: s/m,   note: "C2, arctan smoothing of sgn(xc') (TABLE 2)"}
allow_adhesion:       {value: 0,     unit: "1",   note: "1 keeps the paper's unclipped F_N (pulls at lift-off); 0 clips it at 0"}
