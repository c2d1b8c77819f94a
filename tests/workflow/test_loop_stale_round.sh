#!/usr/bin/env bash
# A results folder resumed under a changed method, where round 1 of the loop is remade and so
# moves rounds 2 and 3. An after-run's id is fixed by the config (<container>-after<k>-<replicate>)
# and its point is read from its round's design.csv, an input of its prepare job: the resume must
# remake rounds 2 and 3 and prepare each of their runs from its round's new table, under the same
# id, by Snakemake's own re-run test alone, and leave nothing to do. Three rounds, because a
# round's runs are planned from the table of the round before it, and round 3's from a table
# remade twice.
# Made-up discrepancies (as in test_loop_rounds.sh, which runs no simulation) and real runs of
# the smoke scale: three rounds of 2 runs a container, then again after round 1's step changes
# and every run's prepare settings with it (stop.max_time).
source "$(dirname "$0")/lib.sh"
scratch_setup
LOOP=$T/results/tiny/loop
mkdir -p "$LOOP/round2" "$LOOP/round3" "$LOOP/round4"
made_up_inputs() {  # the size_std step that round 1's discrepancy asks for
/usr/bin/python3 - "$LOOP" "$1" <<'PY'
import json, sys
loop, step = sys.argv[1], float(sys.argv[2])


def discrepancy(chi2):
    """A decision for size_std with its fitted step; round 1 takes it, round 2 (its runs judged
    worse, chi^2 9 against 5) goes half as far from the root, round 3 (round 2's runs kept, 4
    against 5) one more step from round 2."""
    fit = [("static_friction", 0.02, 0.01), ("rolling_friction", -0.01, 0.005),
           ("size_std", step, 0.1)]
    return {"inputs": {"alpha": 0.05},
            "chi_square": {"at_root": {"value": chi2, "dof": 2, "p": 0.01},
                           "after_refit": {"value": chi2, "dof": 0, "p": None,
                                           "calibration_parameters": 2}},
            "candidates": [{"parameter": "size_std", "augmented": {"parameters": [
                {"parameter": n, "change": c, "change_se": se} for n, c, se in fit]}}],
            "decision": {"outcome": "effect chosen", "chosen": "size_std", "verdict": "made up"}}


json.dump({"group": 2, "x1": 0.3, "x2": 0.05, "testable": True,
           "measured_pairs": [["acrylic_box", "angle"], ["aluminium_cylinder", "angle"]]},
          open(f"{loop}/root.json", "w"))
for name, chi2 in (("discrepancy.json", 5.0), ("round2/discrepancy.json", 9.0),
                   ("round3/discrepancy.json", 4.0), ("round4/discrepancy.json", 3.0)):
    json.dump(discrepancy(chi2), open(f"{loop}/{name}", "w"))
with open(f"{loop}/verify.csv", "w") as f:
    f.write("container,replicate,seed,angle\n")
    for c in ("acrylic_box", "aluminium_cylinder"):
        f.write(f"{c},1,10,23.0\n{c},2,11,24.0\n")
PY
}
printf 'results: %s/results\nloop:\n  rounds: 3\n  after_replicates: 2\n' "$T" > "$T/loop.yaml"
printf 'prepare:\n  set:\n    all: [insertions.0.batches=10, stop.max_time=5.5, output.snapshot_interval=0]\n' \
  > "$T/method.yaml"
run_loop() {  # extra config files appended
  "$SNAKEMAKE" "$LOOP/summary.json" --cores 2 --rerun-incomplete \
    --allowed-rules check_variety prepare simulate measure recalibrate round_runs loop_rounds loop_errors \
    --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/loop.yaml" "$@" 2>&1
}
points_of() {  # round $1's runs: id, mu_s, mu_r, effects, from its design.csv
/usr/bin/python3 - "$LOOP/round$1/design.csv" <<'PY'
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    print(r["run_id"], r["static_friction"], r["rolling_friction"], r["effects"])
PY
}
not_from_table() {  # round $1's runs whose run file was not prepared from its design.csv as it
  # is now (by the sha256 their manifest records for it)
/usr/bin/python3 - "$LOOP/round$1/design.csv" "$T/results/tiny/after" <<'PY'
import csv, hashlib, json, sys
table, after = sys.argv[1:]
now = hashlib.sha256(open(table, "rb").read()).hexdigest()
for r in csv.DictReader(open(table)):
    m = json.load(open(f"{after}/{r['run_id']}/run.json.manifest.json"))
    read = [i["sha256"] for i in m["inputs"] if i["path"].endswith(table[-len("round1/design.csv"):])]
    if read != [now]:
        print(r["run_id"], read)
PY
}
made_up_inputs 0.02
out=$(run_loop); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$LOOP/summary.json" ]; then
  fail "loop stale round: three rounds run" "rc=$rc: $(grep -m3 -i 'error\|exception' <<<"$out" | tr '\n' ' ')"
  finish
fi
old2=$(points_of 2)
old3=$(points_of 3)
# Round 1's step changes (size_std 0.02 -> 0.04), and so round 2's half step and round 3's step
# from it: their points, not their ids.
made_up_inputs 0.04
sleep 1
touch "$T/resumed"
out=$(run_loop "$T/method.yaml"); rc=$?
echo "$out" > "$WORK/loop_stale_round.log"  # Snakemake's account of the resume, kept
new2=$(points_of 2)
new3=$(points_of 3)
# Every run of rounds 1 to 3 prepared again after the resume, at its round's new point.
not_again=$(for k in 1 2 3; do tail -n +2 "$LOOP/round$k/design.csv" | cut -d, -f1; done | while read -r id; do
  [ "$T/results/tiny/logs/prepare/after/$id.log" -nt "$T/resumed" ] || echo "$id"; done)
theta2=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["added"]["theta"])' \
  "$LOOP/round2/recalibration.json" 2>&1)
if [ $rc -eq 0 ] && [ -s "$LOOP/summary.json" ] && [ "$LOOP/summary.json" -nt "$T/resumed" ] \
  && [ -n "$new2" ] && [ "$old2" != "$new2" ] && [ -n "$new3" ] && [ "$old3" != "$new3" ] \
  && [ "$(printf '%s\n' "$old2" "$old3" | cut -d' ' -f1)" = "$(printf '%s\n' "$new2" "$new3" | cut -d' ' -f1)" ] \
  && [ -z "$not_again" ] && [ "$theta2" = 0.02 ] \
  && [ -z "$(not_from_table 1)$(not_from_table 2)$(not_from_table 3)" ]; then
  pass "loop stale round: a resume that remakes round 1 moves rounds 2 and 3 and prepares their runs, same ids, at the new points"
else
  fail "loop stale round: a resume that remakes round 1 moves rounds 2 and 3 and prepares their runs, same ids, at the new points" \
    "rc=$rc, round 2 theta $theta2, not prepared again [$not_again], round 2 [$new2] prepared from another table [$(not_from_table 1 2>&1) $(not_from_table 2 2>&1) $(not_from_table 3 2>&1)]: $(grep -m3 -i 'error\|exception' <<<"$out" | tr '\n' ' ')"
fi
# Nothing is left to do: no run is planned again from a round's old table.
plan=$(run_loop "$T/method.yaml" -n)
if grep -q "Nothing to be done" <<<"$plan"; then
  pass "loop stale round: after the resume, nothing is left to do"
else
  fail "loop stale round: after the resume, nothing is left to do" "$(grep -A12 'Job stats' <<<"$plan" | tr '\n' ' ')"
fi
# A run file's manifest lists the round's table it read its point from, and no checkpoint.
id=$(head -1 <<<"$new2" | cut -d' ' -f1)
inputs=$(/usr/bin/python3 -c 'import json, sys; print(" ".join(i["path"] for i in json.load(open(sys.argv[1]))["inputs"]))' \
  "$T/results/tiny/after/$id/run.json.manifest.json" 2>&1)
if grep -q "acrylic_box.json" <<<"$inputs" && grep -q "loop/round2/design.csv" <<<"$inputs" \
  && ! grep -q "recalibration.json" <<<"$inputs"; then
  pass "loop stale round: a run file's manifest lists its round's design.csv, and no checkpoint"
else
  fail "loop stale round: a run file's manifest lists its round's design.csv, and no checkpoint" "$inputs"
fi
finish
