#!/usr/bin/env bash
# README command 2: set up, build, and run the whole test suite (ctest). .ci/run calls this.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
build_dir=$(cd "${BUILD_DIR:-build}" && pwd)
# The JUnit file lets .ci/run check which tests skipped (.ci/check_skips.py).
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" --timeout 900 --output-junit "$build_dir/ctest-junit.xml"
