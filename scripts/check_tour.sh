#!/usr/bin/env bash
# Runs every command of the README's ten-minute tour (the ```sh blocks between <!-- tour --> and
# <!-- /tour -->) in order and fails on the first that fails, naming it. ctest runs it
# (Readme.TourCommandsRun) against the build it belongs to:
#   scripts/check_tour.sh [build dir, default build]
# The commands run as written, from a scratch folder that links the repository's models/, data/,
# params/, docs/ and examples/ and the build folder as build/, so their outputs (out/tour/...) go to the
# scratch folder and the working tree is left as it was.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
readme="$root/README.md"
work=$(mktemp -d "${TMPDIR:-/tmp}/gait_tour.XXXXXX")
trap 'rm -rf "$work"' EXIT
for d in models data params docs examples; do ln -s "$root/$d" "$work/$d"; done
ln -s "$build" "$work/build"
awk '/^<!-- tour -->$/ {on = 1; next}
     /^<!-- \/tour -->$/ {on = 0}
     on && /^```sh$/ {block = 1; next}
     block && /^```$/ {block = 0; next}
     on && block' "$readme" > "$work/tour.txt"
total=$(grep -c . "$work/tour.txt" || true)
if [ "$total" -eq 0 ]; then
  echo "check_tour: no commands between <!-- tour --> and <!-- /tour --> in $readme" >&2
  exit 1
fi
cd "$work"
n=0
while IFS= read -r command; do
  [ -n "$command" ] || continue
  n=$((n + 1))
  echo "tour $n/$total: $command"
  start=$SECONDS
  if ! bash -euo pipefail -c "$command" > "$work/output.txt" 2>&1 < /dev/null; then
    echo "check_tour: README tour command $n failed: $command" >&2
    tail -n 20 "$work/output.txt" >&2
    exit 1
  fi
  echo "  ok ($((SECONDS - start)) s)"
done < "$work/tour.txt"
echo "check_tour: all $n commands of the README tour ran"
