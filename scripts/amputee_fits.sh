#!/usr/bin/env bash
# The knee fits on real prosthetic knees (docs/amputees.md): every subject of a stride table is
# imported (import_strides), then fit_knee runs on its prosthetic side with the four-bar knee
# (k, c; k, c and the cylinder's lower mount) and the single-axis knee (k, c; k, c and its axis'
# alignment; k, c, alignment and the spring's neutral angle; k, c on stance and on swing alone),
# and the k, c fits and the single-axis
# knee's largest fit again on records imported with the stride time +-10 % and the sound heel
# strike +-5 % of the cycle. Then scripts/amputee_table.py writes the tables.
#
#   scripts/amputee_fits.sh [OUT] [SUBJECT,...]      (default out/amputees, every subject of the table)
# STRIDES, SUBJECTS: the tables (default the bundled data/amputee/...); BUILD_DIR: the build (build).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/amputees}
strides=${STRIDES:-data/amputee/hood2020_strides.csv}
subjects_table=${SUBJECTS:-data/amputee/subjects.csv}
bin=${BUILD_DIR:-build}/apps
codes=${2:-$(tail -n +2 "$subjects_table" | cut -d, -f1 | paste -sd, -)}
mkdir -p "$out"
"$bin/import_strides" --strides "$strides" --subjects "$subjects_table" --subject "$codes" --out "$out/records"
fit() {  # fit <record folder> <code> <fit folder> <model> <free> [more fit_knee options]
  local dir=$1 code=$2 dest=$3 model=$4 free=$5
  shift 5
  echo "== $code $model --free $free -> $dest" >&2
  "$bin/fit_knee" --data "$dir/$code.csv" --events "$dir/$code""_events.csv" --subject "$dir/$code.subject.yaml" \
    --model "$model" --free "$free" --validation-cycle 0 --landscape 0 --out "$dest" "$@" > "$dest.log" 2>&1 ||
    echo "fit failed: see $dest.log" >&2
}
for code in ${codes//,/ }; do
  mkdir -p "$out/fits/$code"
  fit "$out/records" "$code" "$out/fits/$code/four_bar_kc" prosthesis k,c
  fit "$out/records" "$code" "$out/fits/$code/four_bar_kc_mount" prosthesis k,c,cylinder_lower_offset
  fit "$out/records" "$code" "$out/fits/$code/single_axis_kc" prosthesis_single_axis k,c
  fit "$out/records" "$code" "$out/fits/$code/single_axis_kc_alignment" prosthesis_single_axis k,c,knee_alignment_offset
  fit "$out/records" "$code" "$out/fits/$code/single_axis_kc_alignment_neutral" prosthesis_single_axis \
    k,c,knee_alignment_offset,knee_neutral
  # Stance and swing alone: does one constant k, c serve both (a microprocessor knee changes it)?
  fit "$out/records" "$code" "$out/fits/$code/single_axis_kc_window_0_50" prosthesis_single_axis k,c --fit-window 0,50
  fit "$out/records" "$code" "$out/fits/$code/single_axis_kc_window_55_100" prosthesis_single_axis k,c --fit-window 55,100
  # Sensitivity to what the records lack: the stride time and the sound heel strike.
  T=$(awk -F'[:,]' '/^stride_time:/ {print $3}' "$out/records/$code.subject.yaml")
  phase=$(awk -F'[:,]' '/^contralateral_heel_strike:/ {print $3}' "$out/records/$code.subject.yaml")
  for variant in "stride_time_minus10 --stride-time $(python3 -c "print($T*0.9)")" \
                 "stride_time_plus10 --stride-time $(python3 -c "print($T*1.1)")" \
                 "contralateral_minus5 --contralateral-phase $(python3 -c "print($phase-5)")" \
                 "contralateral_plus5 --contralateral-phase $(python3 -c "print($phase+5)")"; do
    set -- $variant
    name=$1
    shift
    "$bin/import_strides" --strides "$strides" --subjects "$subjects_table" --subject "$code" --out "$out/variants/$name" "$@" > /dev/null
    fit "$out/variants/$name" "$code" "$out/fits/$code/four_bar_kc_$name" prosthesis k,c --no-profiles
    fit "$out/variants/$name" "$code" "$out/fits/$code/single_axis_kc_$name" prosthesis_single_axis k,c --no-profiles
    fit "$out/variants/$name" "$code" "$out/fits/$code/single_axis_kc_alignment_neutral_$name" prosthesis_single_axis \
      k,c,knee_alignment_offset,knee_neutral --no-profiles
  done
done
# The figures docs/amputees.md shows, named <code>_<fit>.png beside the tables.
for code in ${codes//,/ }; do
  for f in four_bar_kc_mount single_axis_kc single_axis_kc_alignment_neutral; do
    [ -f "$out/fits/$code/$f/fit.png" ] && cp "$out/fits/$code/$f/fit.png" "$out/${code}_$f.png"
  done
done
python3 scripts/amputee_table.py "$out" > "$out/fit_table.md"
echo "wrote $out/fit_table.md" >&2
