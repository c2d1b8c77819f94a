#!/usr/bin/env bash
# cmake/source_identity.cmake on a copy of the sources: an analysis-only change moves the source
# hash and neither the measurement nor the simulation hash; a measurement-only change moves the
# measurement hash and not the simulation hash (except the measure config parser, which the
# runs share); a simulation change moves all three and a toolchain change the last two. A
# measurement or simulation source that includes an analysis-only header, or a simulation source
# that includes a measurement header other than measure_config.hpp, stops the build, naming the
# file.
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
hashes() {  # prints "<source> <measurement> <simulation>", or the error of the script
  cmake -DSRC="$T" -DOUT="$T/out.cpp" -DTOOLCHAIN="$T/toolchain.txt" \
    -P "$T/cmake/source_identity.cmake" > "$T/log" 2>&1 || { echo "error"; return; }
  grep -o '"[0-9a-f]\{64\}"' "$T/out.cpp" | tr -d '"' | tr '\n' ' '
}
read -r src0 mea0 sim0 <<< "$(hashes)"
check "three 64-hex digests" '[ ${#src0} -eq 64 ] && [ ${#mea0} -eq 64 ] && [ ${#sim0} -eq 64 ]'

echo '// a change to the root solver' >> "$T/engine/src/analysis/root_solver.cpp"
echo '// and to the discrepancy command' >> "$T/engine/app/cmd_discrepancy.cpp"
read -r src1 mea1 sim1 <<< "$(hashes)"
check "analysis-only change: source hash moves" '[ "$src1" != "$src0" ]'
check "analysis-only change: measurement hash stays" '[ "$mea1" = "$mea0" ]'
check "analysis-only change: simulation hash stays" '[ "$sim1" = "$sim0" ]'

echo '// a change to the flank fit' >> "$T/engine/src/measure/flank_fit.cpp"
echo '// and to the measure command' >> "$T/engine/app/cmd_measure.cpp"
read -r src2 mea2 sim2 <<< "$(hashes)"
check "measurement-only change: source hash moves" '[ "$src2" != "$src1" ]'
check "measurement-only change: measurement hash moves" '[ "$mea2" != "$mea1" ]'
check "measurement-only change: simulation hash stays" '[ "$sim2" = "$sim1" ]'

# The measure block's parser validates container files when runs are prepared: shared.
echo '// a change to the measure config parser' >> "$T/engine/src/measure/measure_config.cpp"
read -r src3 mea3 sim3 <<< "$(hashes)"
check "shared measure config change: simulation hash moves" '[ "$sim3" != "$sim2" ]'
check "shared measure config change: measurement hash moves" '[ "$mea3" != "$mea2" ]'

echo '// a change to the normal force' >> "$T/engine/src/contact/hertz_normal.hpp"
read -r src4 mea4 sim4 <<< "$(hashes)"
check "simulation change: source hash moves" '[ "$src4" != "$src3" ]'
check "simulation change: measurement hash moves" '[ "$mea4" != "$mea3" ]'
check "simulation change: simulation hash moves" '[ "$sim4" != "$sim3" ]'

printf 'GNU 13\n' > "$T/toolchain.txt"
read -r src5 mea5 sim5 <<< "$(hashes)"
check "toolchain change: simulation hash moves" '[ "$sim5" != "$sim4" ]'
check "toolchain change: measurement hash moves" '[ "$mea5" != "$mea4" ]'
check "toolchain change: source hash stays" '[ "$src5" = "$src4" ]'

cp "$T/engine/src/measure/envelope.cpp" "$T/envelope.cpp.orig"
echo '#include "repose/analysis/sample_stats.hpp"' >> "$T/engine/src/measure/envelope.cpp"
out=$(hashes)
check "measurement source including an analysis header is refused" '[ "$out" = error ]'
check "the refusal names the file" \
  'grep -q "engine/src/measure/envelope.cpp: includes an analysis-only header" "$T/log"'
cp "$T/envelope.cpp.orig" "$T/engine/src/measure/envelope.cpp"

echo '#include "repose/measure/flank_fit.hpp"' >> "$T/engine/src/scenario/container.cpp"
out=$(hashes)
check "simulation source including a measurement header is refused" '[ "$out" = error ]'
check "that refusal names the file" \
  'grep -q "engine/src/scenario/container.cpp: includes a measurement header" "$T/log"'
[ "$failures" -eq 0 ]
