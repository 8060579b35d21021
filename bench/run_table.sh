#!/usr/bin/env bash
# Every benchmark of the README's performance table, one after the other in one run, into one log
# (README "Performance"). usage: bench/run_table.sh [build dir] > table.log   (about 15 min)
set -u
build=$(cd "${1:-build}" && pwd)
cd "$(dirname "$0")/.."
bench=$build/bench
models=(models/double_pendulum.yaml models/free_rod.yaml models/healthy.yaml models/prosthesis.yaml models/coupled.yaml)
generate() { for _ in 1 2 3; do /usr/bin/time -f "gaitgen, 5 models: %e s" "$build/generator/gaitgen" -q --out "$(mktemp -d)" "${models[@]}"; done; }
aggregates=(--benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
echo "== generator"; generate
echo "== kernels against MuJoCo"; "$bench/mujoco/bench_mujoco" "${aggregates[@]}"
echo "== kernels"; "$bench/bench_kernels" --benchmark_filter='coupled' "${aggregates[@]}"
echo "== right-hand sides"; "$bench/bench_runtime" --benchmark_filter='Rhs|Walker' "${aggregates[@]}"
echo "== ten prosthesis cycles"; "$bench/bench_runtime" --benchmark_filter=Ten
echo "== one stride"; "$bench/bench_walk" --benchmark_filter=CoupledStride
echo "== the stride's levers"; "$bench/bench_walk" --benchmark_filter=StrideLevers --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
echo "== stability Jacobian"; "$bench/bench_walk" --benchmark_filter=StabilityJacobian
echo "== knee fit"; "$bench/bench_runtime" --benchmark_filter=KneeFit
echo "== swarm"; "$bench/bench_walk" --benchmark_filter=Swarm
echo "== sweep"; "$bench/bench_sweep" --points=200
echo "== generator again (the machine's speed over the run)"; generate
