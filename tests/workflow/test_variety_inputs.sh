#!/usr/bin/env bash
# Every file of the variety folder that a run reads is a tracked input: the smoke variety names
# its shapes file kernels.json (not shapes.json), and an edit to it re-schedules the simulations
# and makes `repose audit` name it; an edit to measured.csv re-schedules the solve, not the
# simulations, and is named by the audit. A file named outside the variety folder stops the workflow at parse time, naming
# variety.json and the field.
source "$(dirname "$0")/lib.sh"
AUDIT=${REPOSE_AUDIT:-$REPO/build/repose}
[ -s "$R/runs.csv" ] || { fail "variety inputs" "needs the smoke results (test_smoke_pipeline.sh)"; finish; }
VDIR=tests/data/varieties/tiny
SHAPES=$VDIR/$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["shapes"])' "$VDIR/variety.json")
[ "$SHAPES" = "$VDIR/kernels.json" ] || fail "variety inputs" "the smoke variety names $SHAPES, expected kernels.json"
mkdir -p "$WORK/variety-orig"
cp -p "$SHAPES" "$VDIR/measured.csv" "$VDIR/variety.json" "$WORK/variety-orig/"
restore() { cp -p "$WORK/variety-orig/"* "$VDIR/"; }
trap restore EXIT

# One sphere of the first template 20 % larger.
/usr/bin/python3 - "$SHAPES" <<'EDIT'
import json, sys
j = json.load(open(sys.argv[1]))
j["templates"][0]["spheres"][0][3] *= 1.2
json.dump(j, open(sys.argv[1], "w"), indent=1)
EDIT
smoke --dry-run > "$WORK/variety-shapes.log" 2>&1
n_sim=$(jobs_of simulate "$WORK/variety-shapes.log")
n_check=$(jobs_of check_variety "$WORK/variety-shapes.log")
n_fill=$(jobs_of fill_height "$WORK/variety-shapes.log")
if [ "$n_sim" -ge 18 ] && [ "$n_check" -eq 1 ] && [ "$n_fill" -eq 1 ]; then
  pass "an edited shapes file (named by variety.json) re-schedules check_variety, the fill-height check and $n_sim simulations"
else
  fail "shapes edit" "expected check_variety, fill_height and >= 18 simulate jobs, got $n_check, $n_fill and $n_sim"
fi
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "^STALE .*input tests/data/varieties/tiny/kernels.json changed" <<<"$out"; then
  pass "audit names the edited shapes file as the changed input of what was made from it (exit $rc)"
else
  fail "shapes audit" "rc=$rc: $(grep -m3 . <<<"$out")"
fi
restore

# One measured angle changed: the solve re-runs; the simulations, which do not read it, do not.
/usr/bin/python3 - "$VDIR/measured.csv" <<'EDIT'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
rows[0]["value"] = f"{float(rows[0]['value']) + 0.5:.2f}"
w = csv.DictWriter(open(sys.argv[1], "w", newline=""), fieldnames=list(rows[0]))
w.writeheader(); w.writerows(rows)
EDIT
smoke --dry-run > "$WORK/variety-measured.log" 2>&1
n_solve=$(jobs_of solve "$WORK/variety-measured.log")
n_sim=$(jobs_of simulate "$WORK/variety-measured.log")
n_prep=$(jobs_of prepare "$WORK/variety-measured.log")
n_check=$(jobs_of check_variety "$WORK/variety-measured.log")
if [ "$n_solve" -ge 1 ] && [ "$n_sim" -eq 0 ] && [ "$n_prep" -eq 0 ] && [ "$n_check" -eq 0 ]; then
  pass "an edited measured.csv re-schedules the solve and no simulation"
else
  fail "measured edit" "expected a solve job and no check_variety/prepare/simulate, got solve $n_solve, check $n_check, prepare $n_prep, simulate $n_sim"
fi
out=$("$AUDIT" audit "$R" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "^STALE .*input tests/data/varieties/tiny/measured.csv changed" <<<"$out" \
  && pass "audit names the edited measured.csv as the changed input" \
  || fail "measured audit" "rc=$rc: $(grep -m3 . <<<"$out")"
restore

# A shapes file outside the variety folder: refused at parse time, nothing run.
for bad in "../kernels.json" "/etc/hostname" "."; do
  /usr/bin/python3 - "$VDIR/variety.json" "$bad" <<'EDIT'
import json, sys
j = json.load(open(sys.argv[1]))
j["shapes"] = sys.argv[2]
json.dump(j, open(sys.argv[1], "w"), indent=1)
EDIT
  out=$(smoke --dry-run 2>&1); rc=$?
  if [ $rc -ne 0 ] && grep -q "variety.json: field 'shapes'" <<<"$out" && ! grep -q "^rule " <<<"$out"; then
    pass "shapes '$bad' refused at parse time naming variety.json and the field"
  else
    fail "shapes '$bad'" "rc=$rc: $(grep -m3 -i "error\|variety" <<<"$out")"
  fi
  restore
done
finish
