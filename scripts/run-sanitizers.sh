#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer: builds the engine library, the repose binary
# and the unit tests in their own folder (default build-asan; REPOSE_NATIVE off, so the build
# does not depend on the CPU), then runs the unit tests and the bad-input corpus
# (tests/corpus) against that binary. Any finding stops the process that made it
# (-fno-sanitize-recover=all) with exit code 86, which fails the test that ran it.
#
#   bash scripts/run-sanitizers.sh [-j N]        # N parallel jobs (default: nproc)
#
# Not part of scripts/run-tests.sh: it builds the engine and the tests once more, instrumented,
# and runs them several times slower.
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS=$(nproc)
if [ "${1:-}" = "-j" ] && [ -n "${2:-}" ]; then JOBS=$2; fi
BUILD=${REPOSE_SANITIZE_BUILD_DIR:-build-asan}
SAN="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
# -O1 -g: readable stacks at a fraction of -O0's run time.
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREPOSE_NATIVE=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer $SAN" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g -fno-omit-frame-pointer $SAN" \
  -DCMAKE_EXE_LINKER_FLAGS="$SAN" > "$BUILD.configure.log" 2>&1 \
  || { cat "$BUILD.configure.log"; exit 1; }
t0=$(date +%s)
cmake --build "$BUILD" -j"$JOBS" --target repose repose_tests
t1=$(date +%s)
# Leaks are reported too; a finding exits 86 so that no test mistakes it for its own exit code.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:exitcode=86:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:exitcode=86}
status=0
# The unit tests (the corpus test too would run Snakemake's config checks, which do not run the
# engine: it runs below without them).
(cd "$BUILD" && ctest --output-on-failure -j"$JOBS" -E '^(input_corpus|source_identity)$') \
  || status=1
/usr/bin/python3 tests/corpus/run_corpus.py --engine "$BUILD/repose" --exclude w- || status=1
t2=$(date +%s)
echo "run-sanitizers: build $((t1 - t0)) s, tests $((t2 - t1)) s, $([ $status -eq 0 ] \
  && echo 'no finding' || echo 'FAILED')"
exit $status
