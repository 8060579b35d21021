# The human-like periodic gait (the default of walk and find_gait; docs/walker.md): the four-bar
# knee, the default body, compared with the bundled able-bodied record.
model:  {text: prosthesis}
params: {text: params}
cpg:    {text: cpg_human.yaml}
state:  {text: params/human_gait_state.json}
