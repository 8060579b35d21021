# Foot-ground contact (MODEL.md "Foot-ground contact", paper TABLE 2), the same at every heel/toe.
contact_stiffness:    {value: 1.0e5, unit: N/m,   note: "K_N, Kelvin-Voigt stiffness (TABLE 2)"}
contact_damping:      {value: 20.0,  unit: N s/m, note: "chi_N, Kelvin-Voigt damping (TABLE 2)"}
friction_coefficient: {value: 0.6,   unit: "1",   note: "mu, Coulomb friction (TABLE 2)"}
smoothing_normal:     {value: 1.0e6, unit: 1/m,   note: "C1, arctan smoothing of the contact switch (TABLE 2)"}
smoothing_friction:   {value: 1.0e4, unit: s/m,   note: "C2, arctan smoothing of sgn(xc') (TABLE 2)"}
allow_adhesion:       {value: 0,     unit: "1",   note: "1 keeps the paper's unclipped F_N (pulls at lift-off); 0 clips it at 0"}
