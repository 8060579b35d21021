# Subject scaling (runtime/walker/subject_body.hpp; walk, find_gait, search_gait --subject): the
# healthy leg's and trunk's segment lengths, masses and inertias from a person's height H and
# intact-equivalent body mass M, by D. A. Winter, Biomechanics and Motor Control of Human Movement,
# 4th ed., Wiley 2009, Table 4.1 (segment length / height, segment mass / body mass, centre of mass
# / segment length from the proximal end, radius of gyration about the centre of mass / segment
# length). The default body of models/healthy.yaml is this table at the reference subject below
# (MODEL.md "Body parameters").
reference_height:       {value: 1.75,   unit: m,  note: "the default subject of MODEL.md 'Body parameters'"}
reference_body_mass:    {value: 70,     unit: kg, note: "the default subject's (intact) body mass, MODEL.md 'Body parameters'"}
trunk_mass_fraction:    {value: 0.678,  unit: "1", note: "head-arms-trunk mass / M, Winter Table 4.1 (a point mass at the hip in this model)"}
thigh_length_fraction:  {value: 0.245,  unit: "1", note: "thigh (hip to knee) / H, Winter Table 4.1 (Fig. 4.1 segment lengths)"}
shank_length_fraction:  {value: 0.246,  unit: "1", note: "leg (knee to ankle) / H, Winter Table 4.1"}
foot_length_fraction:   {value: 0.152,  unit: "1", note: "foot length (heel to toe) / H, Winter Table 4.1"}
thigh_mass_fraction:    {value: 0.100,  unit: "1", note: "thigh mass / M, Winter Table 4.1"}
shank_mass_fraction:    {value: 0.0465, unit: "1", note: "leg mass / M, Winter Table 4.1"}
foot_mass_fraction:     {value: 0.0145, unit: "1", note: "foot mass / M, Winter Table 4.1"}
thigh_com_fraction:     {value: 0.433,  unit: "1", note: "thigh centre of mass from the hip / thigh length, Winter Table 4.1"}
shank_com_fraction:     {value: 0.433,  unit: "1", note: "leg centre of mass from the knee / leg length, Winter Table 4.1"}
thigh_gyration_fraction: {value: 0.323, unit: "1", note: "thigh radius of gyration about its centre of mass / thigh length, Winter Table 4.1"}
shank_gyration_fraction: {value: 0.302, unit: "1", note: "leg radius of gyration about its centre of mass / leg length, Winter Table 4.1"}
foot_gyration_fraction: {value: 0.475,  unit: "1", note: "foot radius of gyration about its centre of mass / foot length, Winter Table 4.1 (the centre of mass is the model's heel-toe midpoint)"}
# The residual thigh (stump) at the reference subject (MODEL.md 'Body parameters'), scaled with
# the subject: its mass with M, its centre of mass with the thigh length, its inertia with M L^2.
stump_mass:             {value: 4.2,    unit: kg, note: "MODEL.md, at the reference subject"}
stump_com:              {value: 0.15,   unit: m,  note: "from the hip, MODEL.md, at the reference subject"}
stump_inertia:          {value: 0.06,   unit: kg m^2, note: "about its centre of mass, MODEL.md, at the reference subject"}
# What a subject file may hold: outside these bounds it is refused (a typo such as 175 for 1.75 m).
height_min:             {value: 1.2,    unit: m,  note: "Winter's table describes adults; shorter is refused"}
height_max:             {value: 2.2,    unit: m,  note: "taller is refused"}
body_mass_min:          {value: 30,     unit: kg, note: "measured body mass (with the prosthesis) below this is refused"}
body_mass_max:          {value: 200,    unit: kg, note: "above this is refused"}
