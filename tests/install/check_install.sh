#!/usr/bin/env bash
# The installed tree (ctest Install.RelocatablePrefixProgramsPackageAndModule):
#   1. cmake --install into a scratch prefix, then the prefix moved elsewhere (nothing may point
#      back into the build or source tree);
#   2. the programs, run from a folder of their own, find the shared files (the default record,
#      a named gait's files) and name no path of the build machine in --help or their outputs;
#   3. a tiny external CMake project finds the package, links the runtime and evaluates a kernel;
#   4. the Python module imports from the prefix's platlib, and from a virtual environment
#      installed into with `cmake --install build --prefix v` without PYTHONPATH.
# Usage: check_install.sh BUILD_DIR SOURCE_DIR PYTHON
set -euo pipefail
build=$(cd "$1" && pwd)
source_dir=$(cd "$2" && pwd)
python=$3
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "check_install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$scratch/first" > "$scratch/install.log" || fail "cmake --install failed: $(tail -3 "$scratch/install.log")"
mv "$scratch/first" "$scratch/moved"
prefix=$scratch/moved
cd "$scratch"  # not the source tree: the programs must find their files from their own location

# 2. Programs.
"$prefix/bin/prosthesis_sim" --cycles 2 --out "$scratch/sim" > sim.log 2>&1 || fail "prosthesis_sim: $(tail -3 sim.log)"
grep -q "knee angle RMS difference" sim.log || fail "prosthesis_sim printed no RMS"
"$prefix/bin/walk" --gait amputee_tf19 --strides 1 --quiet --out "$scratch/walk" > walk.log 2>&1 ||
  fail "walk --gait amputee_tf19 (its files from the installed share folder): $(tail -3 walk.log)"
for app in walk fit_knee prosthesis_sim import_strides write_mjcf; do
  if "$prefix/bin/$app" --help | grep -F -e "$source_dir" -e "$build"; then fail "$app --help names the build machine's tree"; fi
done
if grep -r -l -F -e "$source_dir" -e "$build" "$scratch/sim" "$scratch/walk"; then fail "an output names the build machine's tree"; fi
if grep -r -l -F -e "$source_dir" -e "$build" "$prefix" --exclude-dir=include --exclude='*.cmake'; then
  fail "an installed file names the build machine's tree"
fi

# 3. An external project against the package.
cmake -S "$source_dir/tests/install/consumer" -B "$scratch/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > consumer.log 2>&1 || fail "configuring the consumer: $(tail -5 consumer.log)"
cmake --build "$scratch/consumer" -j 2 >> consumer.log 2>&1 || fail "building the consumer: $(tail -5 consumer.log)"
GAIT_SHARE_DIR="$prefix/share/gaitgen" "$scratch/consumer/consumer" || fail "the consumer failed"

# 4. Python, if the module was built.
if ls "$build"/python/gaitgen*.so > /dev/null 2>&1; then
  platlib=$("$python" -c "import os, sysconfig; print(os.path.relpath(sysconfig.get_path('platlib'), sysconfig.get_path('data')))")
  module=$(ls "$prefix/$platlib"/gaitgen*.so 2> /dev/null) || fail "no module in $prefix/$platlib"
  PYTHONPATH="$prefix/$platlib" "$python" -c "
import gaitgen
r = gaitgen.simulate_prosthesis(cycles=2)
assert r['outcome'] == 'completed', r['outcome']
print('module', gaitgen.__file__, 'RMS', round(r['rms_deg'], 3))" || fail "the installed module failed"
  "$python" -m venv --without-pip --system-site-packages "$scratch/venv"
  cmake --install "$build" --prefix "$scratch/venv" > "$scratch/venv_install.log" || fail "install into the venv failed"
  env -u PYTHONPATH "$scratch/venv/bin/python" -c "
import gaitgen, sys
assert gaitgen.__file__.startswith(sys.prefix), gaitgen.__file__
r = gaitgen.simulate_prosthesis(cycles=2)
print('venv module', gaitgen.__file__, 'RMS', round(r['rms_deg'], 3))" || fail "the module in the venv failed"
fi
echo "check_install: the installed tree works from a moved prefix, for programs, the package and Python"
