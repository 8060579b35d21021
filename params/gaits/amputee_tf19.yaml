# TF19's amputee-like periodic gait (docs/amputees.md section 3): TF19's body (1.60 m, 59 kg) and
# record pair (imported by import_strides), the single-axis knee at TF19's fitted constants with
# its weight-activated stance control, the CPG found by search_gait against both sides, the state
# refined by find_gait.
model:     {text: prosthesis_single_axis}
params:    {text: docs/results/amputee_tf19/params}
cpg:       {text: cpg_tf19.yaml}
state:     {text: docs/results/amputee_tf19/gait/fixed_point_state.json}
reference: {text: docs/results/amputee_tf19/records/TF19}
