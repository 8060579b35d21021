#!/usr/bin/env bash
# Builds the two libFuzzer targets (model-description parser, gait CSV reader) with clang++ and
# AddressSanitizer + UndefinedBehaviorSanitizer, and runs each for FUZZ_SECONDS (default 60) on a
# copy of its seed corpus (fuzz/corpus/<target>/, never modified). Exits non-zero on a finding
# (crash, sanitizer report, leak, timeout); the reproducer is left in FUZZ_WORK (printed).
#
#   scripts/fuzz.sh                    # 60 s each
#   FUZZ_SECONDS=5 scripts/fuzz.sh     # CI smoke run
#
# Environment: FUZZ_SECONDS, FUZZ_BUILD (binaries, default build-fuzz), CXX (default clang++),
# FUZZ_WORK (working folder, default a new temp dir), FUZZ_JOBS (parallel jobs per target).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
seconds=${FUZZ_SECONDS:-60}
out=${FUZZ_BUILD:-build-fuzz}
cxx=${CXX:-clang++}
case "$cxx" in *clang*) ;; *) cxx=clang++ ;; esac  # libFuzzer needs clang

if ! command -v "$cxx" > /dev/null; then
  echo "fuzz.sh: $cxx not found; installing Debian's clang" >&2
  if [ "$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq clang; else sudo apt-get update -qq && sudo apt-get install -y -qq clang; fi
fi

mkdir -p "$out"
flags=(-g -O1 -std=c++17 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
       -fno-omit-frame-pointer -I"$root" -I"$root/generator" -DGAIT_SOURCE_DIR="\"$root\""
       -DGAIT_FUZZ_MODELS_DIR="\"$root/models\"")
[ -d /usr/include/eigen3 ] && flags+=(-I/usr/include/eigen3)

build() {  # name, sources..., -- libs...
  local name=$1; shift
  local srcs=() libs=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do srcs+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  libs=("$@")
  echo "fuzz.sh: building $out/$name" >&2
  "$cxx" "${flags[@]}" "${srcs[@]}" -o "$out/$name" "${libs[@]}"
}
build fuzz_description fuzz/fuzz_description.cpp generator/description.cpp generator/derivation.cpp \
  generator/cse.cpp -- $(pkg-config --libs ginac yaml-cpp)
build fuzz_gait_csv fuzz/fuzz_gait_csv.cpp runtime/signals/gait_data.cpp runtime/signals/csv_table.cpp runtime/support/parameters.cpp \
  runtime/support/shared_files.cpp -- \
  $(pkg-config --libs yaml-cpp)

work=${FUZZ_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/gait-fuzz.XXXXXX")}
mkdir -p "$work"
echo "fuzz.sh: working in $work ($seconds s per target)" >&2
# CLN (GiNaC's number library, not instrumented) keeps one small allocation per thrown parse
# error that LeakSanitizer reports as lost; only leaks inside libcln are suppressed.
printf 'leak:libcln.so\n' > "$work/lsan.supp"
export LSAN_OPTIONS="suppressions=$work/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
jobs=()
[ -n "${FUZZ_JOBS:-}" ] && jobs=(-jobs="$FUZZ_JOBS" -workers="$FUZZ_JOBS")
status=0
for target in description:fuzz_description gait_csv:fuzz_gait_csv; do
  corpus=${target%%:*}; bin=${target##*:}
  mkdir -p "$work/$corpus/corpus" "$work/$corpus/artifacts"
  cp fuzz/corpus/"$corpus"/* "$work/$corpus/corpus/"
  echo "fuzz.sh: running $bin" >&2
  set +e
  (cd "$work/$corpus" && TMPDIR="$work/$corpus" "$root/$out/$bin" -max_total_time="$seconds" -timeout=10 \
     -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$work/$corpus/artifacts/" \
     "${jobs[@]}" corpus > "$work/$corpus/log.txt" 2>&1)
  rc=$?
  set -e
  grep -E "^(stat::|#[0-9]+ +DONE)|Done [0-9]+ runs" "$work/$corpus/log.txt" | tail -8 >&2 || true
  if [ $rc -ne 0 ] || ls "$work/$corpus/artifacts/"* > /dev/null 2>&1; then
    echo "fuzz.sh: FINDING in $bin (exit $rc): log $work/$corpus/log.txt, reproducers:" >&2
    ls "$work/$corpus/artifacts/" >&2 || true
    grep -m5 -E "ERROR|SUMMARY|runtime error" "$work/$corpus/log.txt" >&2 || true
    status=1
  else
    echo "fuzz.sh: $bin: no finding in $seconds s" >&2
  fi
done
exit $status
