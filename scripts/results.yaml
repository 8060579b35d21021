# Every committed result and every result row of the README, with the command that makes it
# (scripts/reproduce_results.sh). Commands run from the repository root; {out} is the folder they
# write to (a scratch folder for --check). `folder` is the committed copy that --check compares
# with and --update replaces; a README row without committed files states its `expect`ed values
# instead, at the precision the README gives them. `cost` is on the 2-core development machine.
# `compare` lists the files compared (figures are regenerated, never compared); the tolerance of
# each quantity is the script's (scripts/reproduce_results.py, "Tolerances"). A result whose
# computation is chaotic in round-off (a stochastic search) is `sensitive`: it is recomputed and
# reported, not held to a tolerance; what it found is judged by the refinement that follows it.
results:
  - name: driven_prosthesis
    what: "README: the knee at the paper's k, c, last of 10 cycles, 13.7 deg RMS from the measured knee"
    command: build/apps/prosthesis_sim --k 20400 --c 1020 --cycles 10 --out {out}
    cost: 2 s
    expect:
      - {rms: knee.csv, columns: [knee_model_deg, knee_measured_deg], value: 13.7, within: 0.05, unit: deg}

  - name: knee_fit
    what: "README: k and c fitted on the bundled record: RMS 8.66 deg, k in its 95 % interval 10390-10900 N/m"
    command: build/apps/fit_knee --k-start 10200 --c-start 510 --out {out}
    cost: 20 s
    expect:
      - {json: fit.json, key: rms_deg, value: 8.66, within: 0.005, unit: deg}
      - {json: fit.json, key: parameters.hydraulic_stiffness.value, range: [10390, 10900], unit: N/m}
      - {json: fit.json, key: parameters.hydraulic_stiffness.identified, equals: true}
      - {json: fit.json, key: parameters.hydraulic_damping.identified, equals: false}

  - name: human_gait
    what: "README 'Periodic gait': the human-like gait's fixed point and multipliers (0.251)"
    command: build/apps/find_gait --start params/human_gait_start.json --out {out}
    folder: docs/results/gait_search
    cost: 30 s
    compare: [report.json, fixed_point_state.json, gait_quality.json, settle.csv]

  - name: human_gait_walk
    what: "README: the default gait walked 100 strides, its gait-quality report"
    command: build/apps/walk --strides 100 --out {out}
    folder: docs/results/gait_search/walk
    cost: 5 s
    compare: [gait_quality.json, summary.json, steps.csv]

  - name: gait_k
    what: "README: the gait followed through k = 20400..12000 N/m"
    command: build/apps/gait_continuation --start-state docs/results/gait_search/fixed_point_state.json --k 20400,19000,18000,17000,16000,15500,15000,14500,14000,13000,12000 --out {out}
    folder: docs/results/gait_k
    cost: 2 min
    compare: [continuation.csv]

  - name: amputee_fits
    what: "docs/amputees.md: the import and every fit on the five amputees, with the tables"
    command: scripts/amputee_fits.sh {out}
    folder: docs/results/amputees
    cost: 15 min
    compare: [fit_table.json]

  - name: amputee_tf19_gait
    what: "docs/amputees.md: TF19's gait refined and judged"
    command: build/apps/find_gait --params docs/results/amputee_tf19/params --cpg cpg_tf19.yaml --model prosthesis_single_axis --reference docs/results/amputee_tf19/records/TF19 --particles 0 --start docs/results/amputee_tf19/search_stage6/best_start.json --settle 10 --max-strides 100 --out {out}
    folder: docs/results/amputee_tf19/gait
    cost: 5 s
    compare: [report.json, fixed_point_state.json, gait_quality.json, settle.csv]

  - name: amputee_tf19_walk
    what: "README, docs/amputees.md: TF19's gait walked 100 strides against TF19's two sides"
    command: build/apps/walk --gait amputee_tf19 --strides 100 --out {out}
    folder: docs/results/amputee_tf19/walk
    cost: 5 s
    compare: [gait_quality.json, summary.json, steps.csv]

  - name: period_k_sweep
    what: "docs/results/period_doubling: the driven prosthesis's period over k, the project's foot"
    command: build/apps/period_sweep --param k --from 20400 --to 8000 --points 63 --c-over-k 0.05 --cycles 60 --transient 30 --out {out} --timeseries k=14000,k=15200,k=14000:hip_y_scale=1.06
    folder: docs/results/period_doubling/k_sweep
    cost: 40 s
    compare: [sweep.csv, summary.json]

  - name: period_offset_sweep
    what: "docs/results/period_doubling: period 1 to period 2 with the hip offset, k = 14000 N/m"
    command: build/apps/period_sweep --param hip_y_offset --from 0.040 --to 0.085 --points 10 --k 14000 --out {out}
    folder: docs/results/period_doubling/offset_sweep_k14000
    cost: 10 s
    compare: [sweep.csv, summary.json]

  - name: period_k_sweep_free_foot
    what: "docs/results/period_doubling: the paper's free foot over k (periods sensitive to round-off at listed points)"
    command: build/apps/period_sweep --param k --from 20400 --to 8000 --points 63 --params docs/results/period_doubling/params_free_foot --out {out} --timeseries k=11200,k=11200:hip_y_scale=1.06,k=11200:hip_y_scale=1.06:hip_y_offset=0.068378,k=19600,k=19600:hip_y_scale=1.06,k=20200,k=20400,k=10000,k=10400,k=14000,k=15200
    folder: docs/results/period_doubling/k_sweep_free_foot
    cost: 60 s
    compare: [sweep.csv]

  - name: period_grid_free_foot
    what: "docs/results/period_doubling: the period map over k and the hip scale, free foot"
    command: build/apps/period_sweep --param k --from 20400 --to 8000 --points 32 --param2 hip_y_scale --from2 1.0 --to2 1.08 --points2 5 --params docs/results/period_doubling/params_free_foot --out {out}
    folder: docs/results/period_doubling/grid_k_hip_y_scale_free_foot
    cost: 2 min
    compare: [sweep.csv]

  - name: human_gait_search
    what: "README: the human-like gait search, stage 1 (CMA-ES)"
    command: build/apps/search_gait --generations 150 --out {out}
    folder: docs/results/human_gait/search
    cost: 19 min
    sensitive: true
    compare: [report.json]

  - name: amputee_tf19_search_stage6
    what: "docs/amputees.md: the sixth stage of TF19's search, whose CPG the gait uses"
    command: build/apps/search_gait --params docs/results/amputee_tf19/params --cpg docs/results/amputee_tf19/search_stage5/cpg_human.yaml --start docs/results/amputee_tf19/search_stage5/best_start.json --space gait_search_space_tf19.yaml --model prosthesis_single_axis --reference docs/results/amputee_tf19/records/TF19 --sigma 0.04 --generations 150 --seed 38 --out {out}
    folder: docs/results/amputee_tf19/search_stage6
    cost: 11 min
    sensitive: true
    compare: [report.json]

  - name: design_tf19
    what: "docs/design.md: the prosthesis design study of TF19's knee (NSGA-II, 200 designs) and its 12 x 12 brute-force grid"
    command: build/apps/tune_prosthesis --gait amputee_tf19 --designs 200 --grid 12 --threads 2 --out {out}
    folder: docs/results/design_tf19
    cost: 14 min
    sensitive: true
    compare: [report.json]
