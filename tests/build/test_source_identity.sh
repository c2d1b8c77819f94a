#!/usr/bin/env bash
# The engine's digests (engine/CMakeLists.txt, cmake/source_identity.cmake) on a configured copy of
# the sources: a calibration-only change moves the source digest and neither the measurement nor
# the simulation digest; a measurement-only change moves the measurement digest and not the
# simulation one; the measure block's parser, which prepare shares, moves both; a DEM change, or
# a new DEM file, moves the simulation digest and not the measurement one; a toolchain change
# moves both and not the source digest. And the layering that makes the lists complete: a DEM
# source that includes a measurement or calibration header does not compile, nor a measurement
# source that includes a calibration header.
set -u
SRC=$(cd "$(dirname "$0")/../.." && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
cp -r "$SRC/engine" "$SRC/cmake" "$SRC/CMakeLists.txt" "$T/"
B="$T/build"
failures=0
check() {  # name, condition
  if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; failures=$((failures + 1)); fi
}
configure() {
  cmake -S "$T" -B "$B" -DCMAKE_BUILD_TYPE=Release -DREPOSE_TESTS=OFF > "$T/configure.log" 2>&1
}
hashes() {  # prints "<source> <measurement> <simulation>", or "error"
  cmake --build "$B" --target repose_source_identity > "$T/log" 2>&1 || { echo "error"; return; }
  grep -o '"[0-9a-f]\{64\}"' "$B/generated/source_identity.cpp" | tr -d '"' | tr '\n' ' '
}
compiles() {  # object target of engine/<part>/src/<file>.cpp without .cpp, e.g. dem/src/run/x
  make -C "$B/engine" "$1.o" > "$T/compile.log" 2>&1
}
configure || { cat "$T/configure.log"; exit 1; }
read -r src0 mea0 sim0 <<< "$(hashes)"
check "three 64-hex digests" '[ ${#src0} -eq 64 ] && [ ${#mea0} -eq 64 ] && [ ${#sim0} -eq 64 ]'

echo '// a change to the root solver' >> "$T/engine/calib/src/analysis/root_solver.cpp"
echo '// and to the discrepancy command' >> "$T/engine/app/cmd_discrepancy.cpp"
echo '// and to the audit' >> "$T/engine/audit/src/audit/audit_tree.cpp"
read -r src1 mea1 sim1 <<< "$(hashes)"
check "calibration-only change: source digest moves" '[ "$src1" != "$src0" ]'
check "calibration-only change: measurement digest stays" '[ "$mea1" = "$mea0" ]'
check "calibration-only change: simulation digest stays" '[ "$sim1" = "$sim0" ]'

echo '// a change to the flank fit' >> "$T/engine/measure/src/measure/flank_fit.cpp"
echo '// and to the measure command' >> "$T/engine/app/cmd_measure.cpp"
read -r src2 mea2 sim2 <<< "$(hashes)"
check "measurement-only change: measurement digest moves" '[ "$mea2" != "$mea1" ]'
check "measurement-only change: simulation digest stays" '[ "$sim2" = "$sim1" ]'

echo '// a change to the measure config parser' >> \
  "$T/engine/measure_config/src/measure/measure_config.cpp"
read -r src3 mea3 sim3 <<< "$(hashes)"
check "measure block parser change: simulation digest moves" '[ "$sim3" != "$sim2" ]'
check "measure block parser change: measurement digest moves" '[ "$mea3" != "$mea2" ]'

echo '// a change to the normal force' >> "$T/engine/dem/src/contact/normal_hertz.hpp"
read -r src4 mea4 sim4 <<< "$(hashes)"
check "DEM change: simulation digest moves" '[ "$sim4" != "$sim3" ]'
check "DEM change: measurement digest stays" '[ "$mea4" = "$mea3" ]'

echo '// a contact model of its own' > "$T/engine/dem/src/contact/rolling_new.hpp"
configure
read -r src5 mea5 sim5 <<< "$(hashes)"
check "a new DEM file: simulation digest moves" '[ "$sim5" != "$sim4" ]'

echo 'extra line' >> "$B/generated/toolchain.txt"
read -r src6 mea6 sim6 <<< "$(hashes)"
check "toolchain change: simulation digest moves" '[ "$sim6" != "$sim5" ]'
check "toolchain change: measurement digest moves" '[ "$mea6" != "$mea5" ]'
check "toolchain change: source digest stays" '[ "$src6" = "$src5" ]'

obj=dem/src/run/stop_criterion
check "a DEM source compiles as it is" 'compiles $obj'
cp "$T/engine/$obj.cpp" "$T/orig.cpp"
echo '#include "repose/measure/flank_fit.hpp"' >> "$T/engine/$obj.cpp"
check "a DEM source including a measurement header does not compile" '! compiles $obj'
check "the compiler names the header" 'grep -q "repose/measure/flank_fit.hpp" "$T/compile.log"'
cp "$T/orig.cpp" "$T/engine/$obj.cpp"
echo '#include "repose/discrepancy/analysis.hpp"' >> "$T/engine/$obj.cpp"
check "a DEM source including a calibration header does not compile" '! compiles $obj'
cp "$T/orig.cpp" "$T/engine/$obj.cpp"
obj=measure/src/measure/flank_fit
echo '#include "repose/analysis/sample_stats.hpp"' >> "$T/engine/$obj.cpp"
check "a measurement source including a calibration header does not compile" '! compiles $obj'
[ "$failures" -eq 0 ]
