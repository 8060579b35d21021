#!/usr/bin/env bash
# Installs every build and run dependency from Debian 12's archive (run as root).
set -euo pipefail
packages=(
  build-essential dpkg-dev xz-utils cmake pkg-config git  # dpkg-dev, xz-utils: apt-get source (CVODES, below)
  libeigen3-dev libsundials-dev libceres-dev libginac-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  libpagmo-dev  # CMA-ES for the human-like gait search (apps/search_gait)
  clang libclang-rt-14-dev  # libFuzzer targets (scripts/fuzz.sh; .ci/run runs them briefly)
  libmujoco-dev  # the independent check of M, h, N against MuJoCo (bench/mujoco; a ctest test)
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib  # the Python module gaitgen (python/)
  python3-yaml  # scripts/reproduce_results.py reads scripts/results.yaml
  python3-venv  # the module installed into a virtual environment (tests/install/check_install.sh)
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

# CVODES with optimisation, into deps/sundials (the build prefers it; CMakeLists.txt). Debian's
# libsundials 6.4.1 is compiled without optimisation (its rules file sets CMAKE_C_FLAGS, which
# drops dpkg's -O2), and CVODE's own step logic is a tenth of a walker stride. This is the same
# source (Debian's package, its patches applied) built -O3 for the baseline x86-64 (no FMA, no
# reassociation), so every result is the same to the last bit; only the time changes
# (docs/performance.md, "CVODE built with optimisation"). Skipped once built; if the source
# cannot be fetched the build falls back to the installed library, slower and with the same results.
repo=$(cd "$(dirname "$0")/.." && pwd)
sundials_version=$(dpkg-query -W -f='${Version}' libsundials-dev)
prefix="$repo/deps/sundials"
stamp="$prefix/built-from-$sundials_version"
if [ ! -f "$stamp" ]; then
  echo "install_deps: building CVODES $sundials_version from Debian's source with -O3 into deps/sundials" >&2
  sources=/etc/apt/sources.list.d/gait-deb-src.sources
  if ! grep -rqs '^Types:.*deb-src\|^deb-src' /etc/apt/sources.list /etc/apt/sources.list.d; then
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm bookworm-updates\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' > "$sources"
    apt-get update -qq
  fi
  work=$(mktemp -d)
  if (cd "$work" && apt-get source -qq "sundials=$sundials_version" > "$work/source.log" 2>&1); then
    src=$(find "$work" -maxdepth 1 -type d -name 'sundials-*' | head -n 1)
    rm -rf "$prefix"
    cmake -S "$src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$prefix" \
      -DCMAKE_INSTALL_LIBDIR=lib -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON -DCMAKE_POSITION_INDEPENDENT_CODE=ON \
      -DBUILD_ARKODE=OFF -DBUILD_CVODE=OFF -DBUILD_CVODES=ON -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF \
      -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_ENABLE_CXX=OFF -DEXAMPLES_INSTALL=OFF -DENABLE_MPI=OFF -DENABLE_OPENMP=OFF \
      -DBUILD_FORTRAN_MODULE_INTERFACE=OFF > "$work/build.log" 2>&1 &&
      cmake --build "$work/build" -j "$(nproc)" >> "$work/build.log" 2>&1 &&
      cmake --install "$work/build" >> "$work/build.log" 2>&1 ||
      { tail -n 30 "$work/build.log" >&2; echo "install_deps: building CVODES failed ($work/build.log)" >&2; exit 1; }
    touch "$stamp"
    rm -rf "$work"
  else
    echo "install_deps: could not fetch Debian's sundials source ($work/source.log); the build uses the installed," \
      "unoptimised libsundials (same results, slower)" >&2
  fi
fi
