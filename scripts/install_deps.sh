#!/usr/bin/env bash
# Installs every build and run dependency from Debian 12's archive (run as root).
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libsundials-dev libceres-dev libginac-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  libpagmo-dev  # CMA-ES for the human-like gait search (apps/search_gait)
  clang libclang-rt-14-dev  # libFuzzer targets (scripts/fuzz.sh; .ci/run runs them briefly)
  libmujoco-dev  # the independent check of M, h, N against MuJoCo (bench/mujoco; a ctest test)
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib  # the Python module gaitgen (python/)
  libopenmpi-dev openmpi-bin  # the MPI back end of sweeps, swarms and Jacobians (runtime/support/distributed.hpp; mpirun tests)
  chromium  # headless, for the test that opens the animation page (walk, prosthesis_sim: animation.html)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install_deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
