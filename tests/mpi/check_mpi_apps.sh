#!/usr/bin/env bash
# The apps under MPI give the files of their threaded runs, byte for byte (ctest
# Mpi.AppsMatchTheirThreadedRuns; runtime/support/distributed.hpp):
#   1. a period sweep (16 points) on 3 ranks: sweep.csv and summary.json;
#   2. find_gait's swarm (8 particles, 2 iterations) and the stability Jacobian on 3 ranks:
#      swarm_journal.csv, the swarm's best and the Jacobian's eigenvalues in report.json;
#   3. search_gait's CMA-ES (3 runs x 1 generation x 5) on 3 ranks: search_journal.csv,
#      convergence.csv and the best walk in report.json;
#   4. a prosthesis design study (tune_prosthesis, 8 + 1 designs with short walks) on 3 ranks:
#      designs.csv;
#   5. a sweep whose rank 2 (a worker), then one whose rank 0 (the writer) is killed (SIGKILL) after
#      some points were recorded: the launcher ends the job, the file holds complete lines only,
#      and rerunning the command under MPI completes the same file as the threaded run, computing
#      only the missing points.
# usage: check_mpi_apps.sh <build dir> <mpirun>
set -Eeuo pipefail
# Open MPI starts ranks as root only when told to (CI runs as root).
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
build=$(cd "$1" && pwd)
mpirun=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
trap 'echo "FAILED (status $?): $BASH_COMMAND" >&2; cat "$tmp"/*.log >&2 2> /dev/null' ERR
on_ranks() { "$mpirun" --oversubscribe -np 3 "$@"; }
fail() { echo "FAILED: $*" >&2; exit 1; }

# 1. Period sweep.
# (the project's foot at k = 14000 N/m: period 1 up to a hip offset of about 80 mm, then not)
sweep=("$build/apps/period_sweep" --param hip_y_offset --from 0.060 --to 0.090 --points 16 --k 14000 --no-figures)
"${sweep[@]}" --threads 2 --out "$tmp/sweep_threads" > /dev/null 2> "$tmp/threads.log"
on_ranks "${sweep[@]}" --out "$tmp/sweep_mpi" > /dev/null 2> "$tmp/mpi.log"
grep -q "on 3 MPI ranks\|3 MPI ranks" "$tmp/mpi.log" || { cat "$tmp/mpi.log" >&2; fail "the MPI sweep's log does not say 3 MPI ranks served it"; }
cmp "$tmp/sweep_threads/sweep.csv" "$tmp/sweep_mpi/sweep.csv" || fail "sweep.csv differs between threads and 3 ranks"
cmp "$tmp/sweep_threads/summary.json" "$tmp/sweep_mpi/summary.json" || fail "summary.json differs between threads and 3 ranks"
periods=$(cut -d, -f13 "$tmp/sweep_mpi/sweep.csv" | tail -n +2 | sort | uniq -c | tr -s ' \n' ' ')
echo "sweep: sweep.csv and summary.json identical on 3 ranks and 2 threads (16 points; count, period:$periods)"

# 2. The swarm and the Jacobian of find_gait (no refinement iterations, a one-stride long run).
gait=("$build/apps/find_gait" --particles 8 --iterations 2 --seed 3 --refine-iterations 0 --max-strides 1)
# Without refinement iterations the swarm's best is no fixed point: find_gait exits 1 ("not
# converged", apps/find_gait.cpp), under threads and under MPI alike; any other status is a failure.
status_threads=0 status_mpi=0
"${gait[@]}" --threads 2 --out "$tmp/gait_threads" > /dev/null 2> "$tmp/gait_threads.log" || status_threads=$?
on_ranks "${gait[@]}" --out "$tmp/gait_mpi" > /dev/null 2> "$tmp/gait_mpi.log" || status_mpi=$?
[ "$status_threads" = 1 ] || { cat "$tmp/gait_threads.log" >&2; fail "find_gait on 2 threads exited $status_threads, not 1 (not converged)"; }
[ "$status_mpi" = 1 ] || { cat "$tmp/gait_mpi.log" >&2; fail "find_gait on 3 ranks exited $status_mpi, not 1 (not converged)"; }
grep -q "3 MPI ranks" "$tmp/gait_mpi.log" || { cat "$tmp/gait_mpi.log" >&2; fail "find_gait's log does not say 3 MPI ranks served it"; }
cmp "$tmp/gait_threads/swarm_journal.csv" "$tmp/gait_mpi/swarm_journal.csv" || fail "swarm_journal.csv differs"
/usr/bin/python3 - "$tmp/gait_threads/report.json" "$tmp/gait_mpi/report.json" <<'PY' || fail "report.json differs in the swarm or the stability"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
if a["refinement"]["converged"] or b["refinement"]["converged"]:
    sys.exit("the exit status 1 is not the documented 'not converged': refinement.converged is true")
for part, keys in (("swarm", ("best_cost", "best_eta", "history", "evaluations")),
                   ("stability", ("eigenvalues_re_im", "largest_modulus", "map_evaluations")),
                   ("refinement", ("fixed_point", "scaled_residual_norm"))):
    for k in keys:
        if a[part][k] != b[part][k]:
            sys.exit(f"{part}.{k}: {a[part][k]} vs {b[part][k]}")
print("find_gait: swarm journal, best particle, eigenvalues identical on 3 ranks and 2 threads")
PY

# 3. The CPG search (CMA-ES): its 3 runs on 3 ranks, each evaluation journaled by rank 0 as it is made.
search=("$build/apps/search_gait" --runs 3 --generations 1 --population 5 --seed 2)
"${search[@]}" --threads 2 --out "$tmp/search_threads" > /dev/null 2> "$tmp/search_threads.log"
on_ranks "${search[@]}" --out "$tmp/search_mpi" > /dev/null 2> "$tmp/search_mpi.log"
grep -q "on 3 MPI ranks" "$tmp/search_mpi.log" || { cat "$tmp/search_mpi.log" >&2; fail "search_gait's log does not say 3 MPI ranks served it"; }
cmp "$tmp/search_threads/search_journal.csv" "$tmp/search_mpi/search_journal.csv" || fail "search_journal.csv differs"
cmp "$tmp/search_threads/convergence.csv" "$tmp/search_mpi/convergence.csv" || fail "convergence.csv differs"
/usr/bin/python3 - "$tmp/search_threads/report.json" "$tmp/search_mpi/report.json" <<'PY' || fail "search_gait's report.json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for k in ("best_cost", "best_run", "best_walk", "evaluations", "free", "start_cost"):
    if a[k] != b[k]:
        sys.exit(f"{k}: {a[k]} vs {b[k]}")
print(f"search_gait: journal ({a['evaluations']} evaluations), convergence and best walk identical on 3 ranks and 2 threads")
PY

# 4. The design study: its designs shared by 3 ranks, each batch's results broadcast to all of them.
sed -e 's/^population: *{value: [0-9]*,/population: {value: 8,/' -e 's/^walk_strides: *{value: [0-9]*,/walk_strides: {value: 4,/' \
  "$build/share/gaitgen/params/design_study.yaml" > "$tmp/design_study.yaml"
tune=("$build/apps/tune_prosthesis" --gait amputee_tf19 --designs 8 --seed 2 --range k=70:95 --range c=5.5:8.2
      --settings "$tmp/design_study.yaml")
"${tune[@]}" --threads 2 --out "$tmp/tune_threads" > /dev/null 2> "$tmp/tune_threads.log"
on_ranks "${tune[@]}" --out "$tmp/tune_mpi" > /dev/null 2> "$tmp/tune_mpi.log"
grep -q "3 MPI ranks" "$tmp/tune_mpi.log" || { cat "$tmp/tune_mpi.log" >&2; fail "tune_prosthesis's log does not say 3 MPI ranks served it"; }
cmp "$tmp/tune_threads/designs.csv" "$tmp/tune_mpi/designs.csv" || fail "tune_prosthesis's designs.csv differs between 2 threads and 3 ranks"
echo "tune_prosthesis: designs.csv identical on 3 ranks and 2 threads ($(($(wc -l < "$tmp/tune_mpi/designs.csv") - 1)) designs)"

# 5. A killed rank (2, a worker; then 0, the rank that writes the file), then a rerun.
long_sweep=("$build/apps/period_sweep" --param hip_y_offset --from 0.060 --to 0.090 --points 30 --k 14000 --no-figures)
"${long_sweep[@]}" --threads 2 --out "$tmp/long_threads" > /dev/null 2> /dev/null
kill_and_resume() {
  local rank=$1 out="$tmp/long_mpi_$1"
  on_ranks "${long_sweep[@]}" --out "$out" > /dev/null 2> /dev/null &
  local launcher=$!
  local csv="$out/sweep.csv"
  for _ in $(seq 600); do  # until 6 points are recorded (at most 60 s)
    [ -f "$csv" ] && [ "$(wc -l < "$csv")" -gt 6 ] && break
    sleep 0.1
  done
  local victim=""
  for pid in $(pgrep -f "$out" || true); do
    if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then victim=$pid; fi
  done
  [ -n "$victim" ] || fail "no rank $rank process found to kill"
  kill -9 "$victim"
  if wait "$launcher"; then fail "the launcher reported success although rank $rank was killed"; fi
  local done_before=$(($(wc -l < "$csv") - 1))
  [ "$done_before" -lt 30 ] || fail "the run with rank $rank killed finished every point; nothing left to resume"
  # Complete lines only, each one of the threaded run's.
  while IFS= read -r line; do
    grep -qxF -- "$line" "$tmp/long_threads/sweep.csv" || fail "a line of the file left by killing rank $rank is not the threaded run's: $line"
  done < "$csv"
  [ -z "$(tail -c 1 "$csv")" ] || fail "the file left by killing rank $rank ends in a partial line"
  on_ranks "${long_sweep[@]}" --out "$out" > /dev/null 2> "$tmp/resume_$rank.log"
  grep -q "resumed from" "$tmp/resume_$rank.log" || fail "the rerun after killing rank $rank did not resume"
  grep -q "$done_before resumed" "$tmp/resume_$rank.log" || { cat "$tmp/resume_$rank.log" >&2; fail "the rerun did not resume the $done_before points on file"; }
  cmp "$tmp/long_threads/sweep.csv" "$csv" || fail "the resumed file differs from the threaded run's (rank $rank killed)"
  echo "killed rank $rank after $done_before of 30 points; the rerun completed the same file as 2 threads"
}
kill_and_resume 2
kill_and_resume 0
