#!/usr/bin/env bash
# cmake/source_identity.cmake on a copy of the sources: an analysis-only change moves the source
# hash and not the simulation hash; a simulation change or a toolchain change moves both; a
# simulation source that includes an analysis-only header stops the build, naming the file.
set -u
SRC=$(cd "$(dirname "$0")/../.." && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cp -r "$SRC/engine" "$SRC/cmake" "$SRC/CMakeLists.txt" "$T/"
printf 'GNU 12\n' > "$T/toolchain.txt"
failures=0
check() {  # name, condition
  if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi
}
hashes() {  # prints "<source> <simulation>", or the error of the script
  cmake -DSRC="$T" -DOUT="$T/out.cpp" -DTOOLCHAIN="$T/toolchain.txt" \
    -P "$T/cmake/source_identity.cmake" > "$T/log" 2>&1 || { echo "error"; return; }
  grep -o '"[0-9a-f]\{64\}"' "$T/out.cpp" | tr -d '"' | tr '\n' ' '
}
read -r src0 sim0 <<< "$(hashes)"
check "two 64-hex digests" '[ ${#src0} -eq 64 ] && [ ${#sim0} -eq 64 ]'

echo '// a change to the root solver' >> "$T/engine/src/analysis/root_solver.cpp"
echo '// and to the discrepancy command' >> "$T/engine/app/cmd_discrepancy.cpp"
read -r src1 sim1 <<< "$(hashes)"
check "analysis-only change: source hash moves" '[ "$src1" != "$src0" ]'
check "analysis-only change: simulation hash stays" '[ "$sim1" = "$sim0" ]'

echo '// a change to the normal force' >> "$T/engine/src/contact/hertz_normal.hpp"
read -r src2 sim2 <<< "$(hashes)"
check "simulation change: source hash moves" '[ "$src2" != "$src1" ]'
check "simulation change: simulation hash moves" '[ "$sim2" != "$sim1" ]'

printf 'GNU 13\n' > "$T/toolchain.txt"
read -r src3 sim3 <<< "$(hashes)"
check "toolchain change: simulation hash moves" '[ "$sim3" != "$sim2" ]'
check "toolchain change: source hash stays" '[ "$src3" = "$src2" ]'

echo '#include "repose/analysis/sample_stats.hpp"' >> "$T/engine/src/measure/envelope.cpp"
out=$(hashes)
check "simulation source including an analysis header is refused" '[ "$out" = error ]'
check "the refusal names the file" \
  'grep -q "engine/src/measure/envelope.cpp: includes an analysis-only header" "$T/log"'
[ "$failures" -eq 0 ]
