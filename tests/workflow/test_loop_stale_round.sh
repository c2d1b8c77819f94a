#!/usr/bin/env bash
# A results folder resumed under a changed method, where round 1 of the loop is remade and so
# moves rounds 2 and 3: their old runs must not be prepared. Snakemake 7.21 plans them from round
# 2's old design.csv (its recalibrate checkpoint is not yet known to be out of date when round
# 1's runs are planned), and before the fix it ran their prepare before remaking round 2 and
# stopped: "Rule parameter depends on checkpoint but checkpoint output is not defined as input
# file" (docs/workflow.md). Now a run of a loop stage waits for its checkpoint, its container
# comes from its id, and a run the remade round no longer has is dropped unprepared.
# Made-up discrepancies (as in test_loop_rounds.sh, which runs no simulation) and real runs of
# the smoke scale: three rounds of 2 runs a container, then again after round 1's step changes
# and every run's prepare settings with it (stop.max_time). Three, because round 3's old runs
# took a path of their own: Snakemake rebuilt round 3's runs.csv job from its cache, made from the
# old table, once round 3 was remade (docs/workflow.md, "A stale round's runs").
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
after_ids() {  # the run ids of round $1's design
  tail -n +2 "$LOOP/round$1/design.csv" | cut -d, -f1 | sort
}
made_up_inputs 0.02
out=$(run_loop); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$LOOP/summary.json" ]; then
  fail "loop stale round: three rounds run" "rc=$rc: $(grep -m3 -i 'error\|exception' <<<"$out" | tr '\n' ' ')"
  finish
fi
old2=$(after_ids 2)
old3=$(after_ids 3)
# Round 1's step changes (size_std 0.02 -> 0.04), and so round 2's half step, round 3's step
# from it, and their run ids.
made_up_inputs 0.04
touch "$T/resumed"
out=$(run_loop "$T/method.yaml"); rc=$?
echo "$out" > "$WORK/loop_stale_round.log"  # Snakemake's account of the resume, kept
new2=$(after_ids 2)
new3=$(after_ids 3)
# An old run of round 2 or 3 that the remade round has not: prepared again is the bug.
stale=$(comm -23 <(printf "%s\n" "$old2" "$old3" | sort) <(printf "%s\n" "$new2" "$new3" | sort) | while read -r id; do
  [ "$T/results/tiny/logs/prepare/after/$id.log" -nt "$T/resumed" ] && echo "$id"; done)
theta2=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["added"]["theta"])' \
  "$LOOP/round2/recalibration.json" 2>&1)
if [ $rc -eq 0 ] && [ -s "$LOOP/summary.json" ] && [ "$LOOP/summary.json" -nt "$T/resumed" ] \
  && [ -n "$new2" ] && [ "$old2" != "$new2" ] && [ -n "$new3" ] && [ "$old3" != "$new3" ] \
  && [ -z "$stale" ] && [ "$theta2" = 0.02 ]; then
  pass "loop stale round: a resume that remakes round 1 remakes rounds 2 and 3 and prepares none of their old runs"
else
  fail "loop stale round: a resume that remakes round 1 remakes rounds 2 and 3 and prepares none of their old runs" \
    "rc=$rc, round 2 theta $theta2, old runs prepared again [$stale]: $(grep -m3 -i 'error\|exception' <<<"$out" | tr '\n' ' ')"
fi
# The checkpoint only orders prepare: a run file's manifest lists what made it, not the checkpoint.
id=$(head -1 <<<"$new2")
inputs=$(/usr/bin/python3 -c 'import json, sys; print(" ".join(i["path"] for i in json.load(open(sys.argv[1]))["inputs"]))' \
  "$T/results/tiny/after/$id/run.json.manifest.json" 2>&1)
if grep -q "acrylic_box.json" <<<"$inputs" && ! grep -q "recalibration.json" <<<"$inputs"; then
  pass "loop stale round: a run file's manifest does not list the checkpoint it waited for"
else
  fail "loop stale round: a run file's manifest does not list the checkpoint it waited for" "$inputs"
fi
finish
