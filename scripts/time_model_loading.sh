#!/usr/bin/env bash
# From an edited description to the first prosthesis_sim result, and the cached rerun (README tour
# step 5): a fresh copy of models/prosthesis.yaml with link AB 2 mm longer, an empty model cache,
# then prosthesis_sim --model on it twice (10 cycles, the default). Prints both wall times.
# Usage: scripts/time_model_loading.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sed 's/^  l_AB:   {value: 0.0225,/  l_AB:   {value: 0.0245,/' models/prosthesis.yaml > "$scratch/long_ab.yaml"
grep -q 'l_AB:   {value: 0.0245,' "$scratch/long_ab.yaml"
run() {
  local start end
  start=$(date +%s.%N)
  "$build/apps/prosthesis_sim" --model "$scratch/long_ab.yaml" --cache "$scratch/cache" --out "$scratch/$1" > /dev/null 2> "$scratch/$1.err"
  end=$(date +%s.%N)
  awk "BEGIN { print $end - $start }"
}
first=$(run first)
cached=$(run cached)
grep -q compiling "$scratch/first.err" || { echo "the first run did not compile" >&2; exit 1; }
if grep -q compiling "$scratch/cached.err"; then echo "the cached run compiled" >&2; exit 1; fi
printf 'edit to first result (generate, compile, simulate 10 cycles): %.2f s\ncached rerun: %.2f s\n' "$first" "$cached"
