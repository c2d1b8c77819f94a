#!/usr/bin/env bash
# Runs every test: installs missing Debian packages, builds, runs the Catch2 unit tests and the
# bad-input corpus (tests/corpus) via CTest,
# the workflow's Python package's unit tests (pytest, tests/python), then the workflow tests
# (tests/workflow: snakemake --lint on a fresh clone, config rejection, the smoke pipeline end to
# end, engine-rebuild tracking, the report in headless Chromium, the audit, rule synthetic_proof
# on made-up summaries, the loop's rounds on made-up discrepancies and resumed over real runs,
# its discrepancy rules on a power-study draw's real inputs). The loop test on synthetic data,
# tests/workflow/test_loop.sh, is run on its own (docs/discrepancy.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD=${REPOSE_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; exit 1; }
cmake --build "$BUILD" -j"$(nproc)"
(cd "$BUILD" && ctest --output-on-failure -j"$(nproc)")
# The workflow's Python modules on their own (pytest, Debian's python3-pytest).
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/python
REPOSE_TEST_ENGINE=${REPOSE_TEST_ENGINE:-$PWD/$BUILD/repose} REPOSE_AUDIT=$PWD/$BUILD/repose \
  REPOSE_WORKFLOW_TEST_DIR=${REPOSE_WORKFLOW_TEST_DIR:-$PWD/$BUILD/workflow-test} \
  bash tests/workflow/run_all.sh
