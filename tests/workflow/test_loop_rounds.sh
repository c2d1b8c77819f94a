#!/usr/bin/env bash
# The loop's recalibration rounds through Snakemake, on made-up discrepancies, in seconds: rules
# recalibrate (rounds 1 and 2), round_discrepancy, round_runs, loop_rounds and loop_errors
# chained as the workflow chains them, to the loop's summary. How a round steps, is clamped,
# held, damped or stopped is recalibration.py's, tested on its own in
# tests/python/test_recalibration.py on these same inputs; here, what the chain of rules makes
# of it. Round 1's runs fit the measured data worse than the verification did (chi^2 9 against
# 5), so round 2 must go half as far from the root: mu_s 0.3 -> 0.305 (round 1: 0.31 held in the
# design box), mu_r 0.045, size_std 0.15 (round 1: clamped to its limit 0.3). If round 2's runs
# fit worse too (chi^2 7), the loop must report "repair rejected", add nothing, and give the
# model before as the model after; if they fit better (chi^2 4), round 2 is the model after, and
# round 1 is not kept. If instead one of round 1's runs left the box's angle unmeasured (a flat
# flank), round 1 is not judged (its discrepancy, made by rule round_discrepancy, says so without
# running the engine), not kept, and round 2 is the same half step. Rule round_runs stops on a
# run made with another seed under its id, and leaves a blank cell for a flank not measured.
# Raising loop.rounds to 3 then must add round 3 and leave rounds 1 and 2 as they are.
source "$(dirname "$0")/lib.sh"
scratch_setup
printf 'results: %s/results\nloop:\n  rounds: 2\n' "$T" > "$T/rounds.yaml"
LOOP=$T/results/tiny/loop
mkdir -p "$LOOP/round1" "$LOOP/round2" "$LOOP/round3"
write_inputs() {  # chi^2 of round 2's runs; "held": the step in the box holds size_std at 0.3
/usr/bin/python3 - "$LOOP" "$1" "${2:-}" <<'PY'
import json, sys
loop, chi2_round2, held_strength = sys.argv[1], float(sys.argv[2]), sys.argv[3] == "held"


def discrepancy(chi2, chosen, in_box=False):
    """What the rules read of a discrepancy.json: the chi^2 as it stands and the decision."""
    aug = {"parameters": [{"parameter": "static_friction", "change": 0.02, "change_se": 0.01},
                          {"parameter": "rolling_friction", "change": -0.01, "change_se": 0.005},
                          {"parameter": "size_std", "change": 0.5, "change_se": 0.1}]}
    cand = {"parameter": "size_std", "augmented": aug}
    if in_box:
        cand["augmented_in_box"] = {"box": [0.1, 0.31, 0.01, 0.09], "parameters": [
            {"parameter": "static_friction", "change": 0.01, "change_se": 0.0, "at_bound": "upper"},
            {"parameter": "rolling_friction", "change": -0.01, "change_se": 0.006, "at_bound": None},
            {"parameter": "size_std", "change": 0.5, "change_se": 0.12, "at_bound": None}]}
        if held_strength:  # as `repose discrepancy --strength-range size_std=0,0.3` writes it
            cand["augmented_in_box"]["parameters"][2].update(change=0.3, at_bound="upper")
            cand["augmented_in_box"]["strength_range"] = {"lower": 0.0, "upper": 0.3, "from": 0.0}
    return {"inputs": {"alpha": 0.05},
            "chi_square": {"at_root": {"value": chi2, "dof": 2, "p": 0.01},
                           "after_refit": {"value": chi2, "dof": 0, "p": None,
                                           "calibration_parameters": 2}},
            "candidates": [cand],
            "decision": {"outcome": "effect chosen", "chosen": chosen, "verdict": "made up"}}


json.dump({"group": 2, "x1": 0.3, "x2": 0.05, "testable": True,
           "measured_pairs": [["acrylic_box", "angle"], ["aluminium_cylinder", "angle"]]},
          open(f"{loop}/root.json", "w"))
json.dump(discrepancy(5.0, "size_std", in_box=True), open(f"{loop}/discrepancy.json", "w"))
json.dump(discrepancy(9.0, "size_std"), open(f"{loop}/round2/discrepancy.json", "w"))
json.dump(discrepancy(chi2_round2, "size_std"), open(f"{loop}/round3/discrepancy.json", "w"))
for name, angle in (("verify.csv", 23.0), ("round1/runs.csv", 30.0), ("round2/runs.csv", 26.0)):
    with open(f"{loop}/{name}", "w") as f:
        f.write("container,replicate,seed,angle\n")
        for c in ("acrylic_box", "aluminium_cylinder"):
            for k, jitter in enumerate((-0.5, 0.0, 0.5)):
                f.write(f"{c},{k + 1},{k + 10},{angle + jitter}\n")
PY
}
run_rounds() {
  rm -f "$LOOP/summary.json" "$LOOP/before_after.csv"
  "$SNAKEMAKE" "$LOOP/summary.json" --cores 1 --allowed-rules recalibrate loop_rounds loop_errors \
    --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1
}
check_rounds() {  # scenario: worse or better
/usr/bin/python3 - "$LOOP" "$1" 2>&1 <<'PY'
import csv, json, sys
loop, scenario = sys.argv[1:]
r1 = json.load(open(f"{loop}/round1/recalibration.json"))
r2 = json.load(open(f"{loop}/round2/recalibration.json"))
s = json.load(open(f"{loop}/summary.json"))
rows = list(csv.DictReader(open(f"{loop}/before_after.csv")))
design1 = list(csv.DictReader(open(f"{loop}/round1/design.csv")))
design2 = list(csv.DictReader(open(f"{loop}/round2/design.csv")))
failed = 0


def check(ok, name, found):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else f": {found}"))


if scenario == "worse":
    a2 = r2["added"] or {}
    halfway = (abs(a2.get("static_friction", 0) - 0.305) < 1e-12
               and abs(a2.get("rolling_friction", 0) - 0.045) < 1e-12
               and abs(a2.get("theta", 0) - 0.15) < 1e-12)
    check(halfway and (r2["damped"] or {}).get("from_round") == 0
          and (r1["added"] or {}).get("theta") == 0.3
          and [d["run_id"] for d in design1] == [f"{c}-after1-{k}" for c in
                                                 ("acrylic_box", "aluminium_cylinder")
                                                 for k in (1, 2, 3)]
          and bool(design2) and all(d["effects"] == "size_std=0.15" for d in design2),
          "loop rounds: round 1's runs fit worse, so rule recalibrate's round 2 goes half as far "
          "from the root",
          {"added": r2["added"], "damped": r2["damped"], "ids": [d["run_id"] for d in design1]})
    check(s["outcome"] == "repair rejected" and s["added"] is None and s["kept_round"] is None
          and "Repair rejected" in s["verdict"] and "chi2 9, 7 against 5" in s["verdict"],
          "loop rounds: when the damped step fits worse too, the repair is rejected",
          {k: s[k] for k in ("outcome", "added", "kept_round", "verdict")})
    check(bool(rows) and all(r["after_mean"] == r["before_mean"] for r in rows),
          "loop rounds: after a rejected repair, the model after is the model before",
          [(r["before_mean"], r["after_mean"]) for r in rows])
elif scenario == "unmeasured":
    nj = s["rounds"][0].get("not_judged") or {}
    check(s["rounds"][0]["kept"] is False and s["rounds"][0]["chi_square_of_runs"] is None
          and "held_out_rms_normalised_error" not in s["rounds"][0]
          and "held_out_rms_normalised_error" in s["rounds"][1]
          and [u["run_id"] for u in nj.get("unmeasured", [])] == ["acrylic_box-after1-2"]
          and "flat bed" in nj.get("why", ""),
          "loop rounds: a round whose runs left a measured observable unmeasured is not judged, "
          "and not kept", s["rounds"][0])
    a2 = r2["added"] or {}
    check((r2["damped"] or {}).get("from_round") == 0 and "not judged" in r2["damped"]["why"]
          and abs(a2.get("static_friction", 0) - 0.305) < 1e-12
          and abs(a2.get("theta", 0) - 0.15) < 1e-12,
          "loop rounds: after a round not judged, the next goes half as far from its anchor",
          {"added": r2["added"], "damped": r2["damped"]})
    check(s["kept_round"] == 2 and [r["kept"] for r in s["rounds"]] == [False, True],
          "loop rounds: a damped round measured in full and fitting better is kept",
          {"kept_round": s["kept_round"], "kept": [r["kept"] for r in s["rounds"]]})
else:
    check(s["outcome"] == "effect chosen" and s["kept_round"] == 2
          and abs((s["added"] or {}).get("theta", 0) - 0.15) < 1e-12
          and [r["kept"] for r in s["rounds"]] == [False, True],
          "loop rounds: a damped step that fits better is kept, the rejected one before it is not",
          {k: s[k] for k in ("outcome", "kept_round", "added")} | {"kept": [r["kept"] for r in s["rounds"]]})
    check(bool(rows) and all(abs(float(r["after_mean"]) - 26.0) < 1e-9 for r in rows
                             if r["observable"] == "angle"),
          "loop rounds: the model after is the damped round's runs",
          [(r["observable"], r["after_mean"]) for r in rows])
sys.exit(1 if failed else 0)
PY
}
# Round 1's runs, one of which left the box's angle unmeasured (a flat flank): its discrepancy
# is made by the rule itself, from round_runs' unmeasured.json, and must say "not judged"
# without running the engine (there are no sensitivity runs or surfaces here to run it on).
# An observable the variety did not measure, left out too, must not count.
not_judged_inputs() {
/usr/bin/python3 - "$LOOP" <<'PY'
import json, os, sys
loop = sys.argv[1]
os.remove(f"{loop}/round2/discrepancy.json")
json.dump({"round": 1, "unmeasured": [
    {"run_id": "acrylic_box-after1-2", "container": "acrylic_box", "replicate": 2,
     "field": "x+", "observables": ["angle"],
     "reason": "the fitted slope does not descend: indistinguishable from a flat bed"},
    {"run_id": "acrylic_box-after1-3", "container": "acrylic_box", "replicate": 3,
     "field": "x+", "observables": ["angle_x1"], "reason": "not in measured.csv"}]},
    open(f"{loop}/round1/unmeasured.json", "w"))
with open(f"{loop}/sensitivity.csv", "w") as f:
    f.write("parameter,delta,container,replicate,seed,angle\nbase,0,acrylic_box,1,10,23\n")
for c in ("acrylic_box", "aluminium_cylinder"):
    os.makedirs(f"{loop}/fit/{c}", exist_ok=True)
    open(f"{loop}/fit/{c}/angle.json", "w").write("{}\n")
PY
  "$SNAKEMAKE" "$LOOP/round2/discrepancy.json" --cores 1 --allowed-rules recalibrate round_discrepancy \
    --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1
}
for scenario in worse better unmeasured; do
  write_inputs "$([ $scenario = worse ] && echo 7.0 || echo 4.0)" \
    "$([ $scenario = unmeasured ] && echo held)"
  if [ $scenario = unmeasured ]; then
    out=$(not_judged_inputs); rc=$?
    if [ $rc -ne 0 ] || [ ! -s "$LOOP/round2/discrepancy.json" ]; then
      fail "loop rounds: round 1's runs not all measured give a discrepancy 'not judged'" \
        "rc=$rc: $(tail -5 <<<"$out")"; continue
    fi
  fi
  out=$(run_rounds); rc=$?
  if [ $rc -ne 0 ] || [ ! -s "$LOOP/summary.json" ]; then
    fail "loop rounds ran ($scenario)" "rc=$rc: $(tail -5 <<<"$out")"; continue
  fi
  checks=$(check_rounds $scenario); rc=$?
  echo "$checks"
  if [ $rc -ne 0 ]; then
    FAILED=$((FAILED + 1))
    # run_all.sh counts FAIL lines: a check script that crashed printed none.
    grep -q '^FAIL' <<<"$checks" \
      || fail "loop rounds checks ($scenario)" "the check script failed: $(tail -2 <<<"$checks")"
  fi
done
# A run kept from another point under the same id must stop the round's table, not be read as
# this round's: round 1's runs made up with the seeds of the design, then one with another.
/usr/bin/python3 - "$LOOP" "$T/results/tiny" <<'PY'
import csv, json, os, sys
loop, results = sys.argv[1:]
for i, p in enumerate(csv.DictReader(open(f"{loop}/round1/design.csv"))):
    d = f"{results}/after/{p['run_id']}"
    os.makedirs(d, exist_ok=True)
    json.dump({"seed": int(p["seed"]) + (1 if i == 0 else 0)}, open(f"{d}/run.json", "w"))
    json.dump({"observables": {"angle": {"value": 30.0}}}, open(f"{d}/measurement.json", "w"))
PY
out=$("$SNAKEMAKE" "$LOOP/round1/runs.csv" --cores 1 --allowed-rules round_runs --forcerun round_runs \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] && grep -q "run.json: field 'seed'" <<<"$out" && grep -q "stale run" <<<"$out"; then
  pass "loop rounds: a run made with another seed under the same id stops the round's table"
else
  fail "loop rounds: a run made with another seed under the same id stops the round's table" \
    "rc=$rc: $(grep -m2 -i 'seed\|error' <<<"$out" | tr '\n' ' ')"
fi
# The same runs made with the design's seeds, one of them with its box flank x+ left
# unmeasured (`repose measure --partial`): the round's table has the blank cell, and
# unmeasured.json names the run, the flank, the observables and the reason.
/usr/bin/python3 - "$LOOP" "$T/results/tiny" <<'PY'
import csv, json, sys
loop, results = sys.argv[1:]
for i, p in enumerate(csv.DictReader(open(f"{loop}/round1/design.csv"))):
    d = f"{results}/after/{p['run_id']}"
    json.dump({"seed": int(p["seed"])}, open(f"{d}/run.json", "w"))
    m = {"observables": {"angle": {"value": 30.0}, "fill_height": {"value": 0.05}}}
    if i == 0:
        m = {"observables": {"fill_height": {"value": 0.05}}, "unmeasured": [
            {"field": "x+", "observables": ["angle", "angle_x1"], "reason": "flat bed"}]}
    json.dump(m, open(f"{d}/measurement.json", "w"))
PY
out=$("$SNAKEMAKE" "$LOOP/round1/runs.csv" --cores 1 --allowed-rules round_runs --forcerun round_runs \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1); rc=$?
found=$(/usr/bin/python3 - "$LOOP" <<'PY' 2>&1
import csv, json, sys
loop = sys.argv[1]
first = next(csv.DictReader(open(f"{loop}/round1/design.csv")))
u = json.load(open(f"{loop}/round1/unmeasured.json"))
rows = list(csv.DictReader(open(f"{loop}/round1/runs.csv")))
ok = (u["unmeasured"] == [{"run_id": first["run_id"], "container": first["container"],
                           "replicate": int(first["replicate"]), "field": "x+",
                           "observables": ["angle", "angle_x1"], "reason": "flat bed"}]
      and rows[0]["angle"] == "" and all(r["angle"] == "30.0" for r in rows[1:]))
print("ok" if ok else f"{u} {[r['angle'] for r in rows]}")
PY
)
if [ $rc -eq 0 ] && [ "$found" = ok ]; then
  pass "loop rounds: a run's unmeasured flank leaves a blank cell and is listed in unmeasured.json"
else
  fail "loop rounds: a run's unmeasured flank leaves a blank cell and is listed in unmeasured.json" \
    "rc=$rc: $found $(grep -m2 -i 'error' <<<"$out" | tr '\n' ' ')"
fi
# One more round allowed on the same folder: only round 3 is new (the others stay, runs and all).
printf 'results: %s/results\nloop:\n  rounds: 3\n' "$T" > "$T/rounds.yaml"
plan=$("$SNAKEMAKE" "$LOOP/summary.json" -n --cores 1 --allowed-rules recalibrate loop_rounds loop_errors \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1)
remade=$(awk '/^(checkpoint|rule) /{r=$2} /wildcards: round=/{if (r == "recalibrate:") print $2}' \
  <<<"$plan" | sort | tr '\n' ' ')
if [ "$remade" = "round=3 " ]; then
  pass "loop rounds: raising loop.rounds adds the new round and remakes none before it"
else
  fail "loop rounds: raising loop.rounds adds the new round and remakes none before it" \
    "recalibrate would run for: ${remade:-nothing} $(grep -m3 'reason:' <<<"$plan" | tr '\n' ' ')"
fi
finish
