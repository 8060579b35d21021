#!/usr/bin/env bash
# README command 1: set up, build, and run the main job on the bundled measured gait data.
# Outputs go to out/ (or $OUT): the prosthesis driven at the paper's k, c, the k/c fit and the fit
# with the cylinder's lower mount free.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
out=${OUT:-out}
bin=${BUILD_DIR:-build}/apps
mkdir -p "$out"
"${BUILD_DIR:-build}/generator/gaitgen" --out "$out/generated" models/double_pendulum.yaml models/free_rod.yaml \
  models/healthy.yaml models/prosthesis.yaml models/coupled.yaml | tee "$out/generator_summary.txt"
"$bin/prosthesis_sim" --k 20400 --c 1020 --cycles 10 --out "$out/prosthesis_paper_kc"
"$bin/fit_knee" --k-start 10200 --c-start 510 --out "$out/fit"
"$bin/fit_knee" --free k,c,cylinder_lower_offset --out "$out/fit_mount"
echo "main job done: figures and JSON in $out/ (prosthesis_paper_kc/knee.png, fit/fit.png, fit/fit.json, fit_mount/fit.png)"
