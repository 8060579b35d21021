#!/usr/bin/env bash
# Recompute every committed result and compare it with the committed files at the tolerances of
# its quantities (scripts/reproduce_results.py; the results and their commands: scripts/results.yaml).
#   scripts/reproduce_results.sh --list | --check NAME... | --update NAME... | --check --all
set -euo pipefail
cd "$(dirname "$0")/.."
exec python3 scripts/reproduce_results.py "$@"
