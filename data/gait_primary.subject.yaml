# Subject measurements that match the model to the bundled record (data/README.md, "Caveats").
subject_thigh_length: {value: 0.405, unit: m, note: "GTRO to LEK marker line, 0.405 +- 0.004 m"}
subject_shank_length: {value: 0.442, unit: m, note: "LEK to LM marker line, 0.442 +- 0.005 m"}
belt_speed:           {value: 0.970, unit: m/s, note: "estimated from stance-foot markers, +-0.03 m/s"}
stance_penetration:   {value: 0.003, unit: m, note: "target mean (between extremes) sole penetration of a straight prosthetic leg over stance; sets the hip offset (MODEL.md item 1b)"}
body_mass:            {value: 67.2,  unit: kg,  note: "subject 7 of van den Bogert et al. 2013 (data/README.md); the force plate is in body weights of this mass"}
