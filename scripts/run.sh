#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on the bundled measured gait data.
# Outputs go to out/ (or $OUT): the prosthesis driven at the paper's k, c, the k/c fit, the fit
# with the cylinder's lower mount free, the single-axis knee's fit and the table comparing the knees.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
out=${OUT:-out}
bin=${BUILD_DIR:-build}/apps
mkdir -p "$out"
"${BUILD_DIR:-build}/generator/gaitgen" --out "$out/generated" models/double_pendulum.yaml models/free_rod.yaml \
  models/healthy.yaml models/prosthesis.yaml models/prosthesis_single_axis.yaml models/coupled.yaml | tee "$out/generator_summary.txt"
"$bin/prosthesis_sim" --k 20400 --c 1020 --cycles 10 --out "$out/prosthesis_paper_kc"
"$bin/fit_knee" --k-start 10200 --c-start 510 --out "$out/fit"
"$bin/fit_knee" --free k,c,cylinder_lower_offset --out "$out/fit_mount"
# The single-axis knee from the lower minimum that its fit from the default start finds on its
# profile (that fit stops at RMS 9.2 deg and prints this --start).
"$bin/fit_knee" --model prosthesis_single_axis --start knee_stiffness=0.617,knee_damping=0.330 --out "$out/fit_single_axis"
python3 scripts/compare_knees.py "$out/fit" "$out/fit_mount" "$out/fit_single_axis" | tee "$out/knee_comparison.md"
echo "main job done: figures and JSON in $out/ (prosthesis_paper_kc/knee.png, fit/fit.png, fit/fit.json, fit_mount/fit.png, fit_single_axis/fit.png, knee_comparison.md)"
