# Constants of the import of time-normalised strides (apps/import_strides, runtime/signals/stride_import.hpp).
# The segment lengths per height are the subject scaling's (anthropometry.yaml: D. A. Winter,
# Biomechanics and Motor Control of Human Movement, 4th ed., Wiley 2009, Table 4.1).
ankle_height_per_height:  {value: 0.039, unit: "1", note: "ankle above the sole, Winter Table 4.1 (the model's foot has none; the reconstruction's sole does)"}
heel_share:               {value: 0.25,  unit: "1", note: "heel-to-ankle share of the foot length, the model's r_f (models/healthy.yaml)"}
hip_harmonics:            {value: 8,     unit: "1", note: "Fourier harmonics of the reconstructed hip height and forward position (the drive's own count)"}
contralateral_search_min: {value: 30,    unit: "%", note: "earliest other-side heel strike considered, % of the prosthetic cycle"}
contralateral_search_max: {value: 70,    unit: "%", note: "latest"}
stance_penetration:       {value: 0.003, unit: m,   note: "written to each subject file: the driven prosthesis' hip offset (as data/gait_primary.subject.yaml)"}
