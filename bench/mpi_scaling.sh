#!/usr/bin/env bash
# Scaling of the apps over MPI ranks against threads, in one run on this machine (docs/mpi.md):
#   1. a k sweep of the driven prosthesis, 40 points x 60 cycles (period_sweep);
#   2. a 2-D map k x hip_y_scale, 6 x 6 points x 60 cycles, for the per-point cost;
#   3. find_gait's swarm, 10 particles x 3 iterations (40 evaluations), and its stability
#      Jacobian (47 strides at the fixed-point tolerances).
# Each on 1 and 2 threads and on 1 and 2 MPI ranks (mpirun -np N), wall times from the apps' own
# logs and report.json. usage: bench/mpi_scaling.sh [build dir] (default build)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seconds_of_sweep() { sed -n 's/.* points computed in \([0-9.]*\) s .*/\1/p' "$1"; }
variants=("threads 1" "threads 2" "ranks 1" "ranks 2")
launch() {  # launch <variant> <command...>
  local kind=${1% *} n=${1#* }
  shift
  if [ "$kind" = threads ]; then "$@" --threads "$n"; else mpirun -np "$n" "$@"; fi
}

parts=${SCALING_PARTS:-sweep map swarm}  # a subset may be chosen, e.g. SCALING_PARTS=swarm
echo "what,variant,wall_s"
for v in "${variants[@]}"; do
  [[ $parts == *sweep* ]] || break
  d="$tmp/sweep_${v// /_}"
  launch "$v" "$build/apps/period_sweep" --param k --from 20400 --to 12000 --points 40 --no-figures --out "$d" > /dev/null 2> "$d.log"
  echo "k sweep 40 x 60 cycles,$v,$(seconds_of_sweep "$d.log")"
done
for v in "${variants[@]}"; do
  [[ $parts == *map* ]] || break
  d="$tmp/map_${v// /_}"
  launch "$v" "$build/apps/period_sweep" --param k --from 20400 --to 12000 --points 6 --param2 hip_y_scale --from2 1.0 \
    --to2 1.1 --points2 6 --no-figures --out "$d" > /dev/null 2> "$d.log"
  echo "map 6 x 6 x 60 cycles,$v,$(seconds_of_sweep "$d.log")"
done
for v in "${variants[@]}"; do
  [[ $parts == *swarm* ]] || break
  d="$tmp/gait_${v// /_}"
  launch "$v" "$build/apps/find_gait" --particles 10 --iterations 3 --seed 3 --refine-iterations 0 --max-strides 1 \
    --out "$d" > /dev/null 2> "$d.log" || true  # (not converged: no refinement iterations)
  swarm=$(sed -n 's/.*swarm: .* in \([0-9.]*\) s on .*/\1/p' "$d.log")
  jacobian=$(/usr/bin/python3 -c "import json,sys; print(round(json.load(open(sys.argv[1]))['stability']['wall_seconds'], 2))" "$d/report.json")
  echo "swarm 10 x 3,$v,$swarm"
  echo "stability Jacobian (47 strides),$v,$jacobian"
done
