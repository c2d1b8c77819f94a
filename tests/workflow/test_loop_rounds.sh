#!/usr/bin/env bash
# The loop's recalibration rounds on made-up discrepancies, in seconds (the loop test,
# test_loop.sh, takes these paths only when its data happen to lead there). Two rounds:
# round 1's step asks for size_std 0.5, beyond the candidate's limit of 0.3
# (config/loop_smoke.yaml), and must be clamped to 0.3 with the clamp recorded. Its unbounded
# step would take mu_s to 0.32; the step held in the box (augmented_in_box, as
# `repose discrepancy --step-box` writes it) stops at 0.31, and that is the one to take, with
# the bound recorded. Round 1's runs then fit the measured data worse than the verification
# did (chi^2 9 against 5), so its step is rejected and round 2 must go half as far from the
# root: mu_s 0.3 -> 0.305 (round 1: 0.31), mu_r 0.05 -> 0.045 (0.04), size_std 0.15 (0.3). If round 2's runs fit worse too (chi^2 7),
# the loop must report "repair rejected", add nothing, and give the model before as the model
# after; if they fit better (chi^2 4), round 2 is the model after, and round 1 is not kept.
# If instead one of round 1's runs left the box's angle unmeasured (a flat flank), round 1 is
# not judged (its discrepancy, made by the rule, says so without running the engine), not kept,
# and round 2 is the same half step. The round's table of runs leaves the cell blank and lists
# the flank in unmeasured.json.
# Raising loop.rounds to 3 then must add round 3 and leave rounds 1 and 2 as they are.
# Last, a damped round 3 anchored at a kept round 1 must take the larger se of rounds 1 and 2.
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
    added = r1["added"] or {}
    check(abs(added.get("theta", 0) - 0.3) < 1e-12
          and {"parameter": "size_std", "value": 0.5, "bound": 0.3} in r1["clamped"],
          "loop rounds: a step beyond the candidate's limit is clamped to it and recorded",
          f"added {r1['added']}, clamped {r1['clamped']}")
    check(bool(design1) and all(d["effects"] == "size_std=0.3" for d in design1),
          "loop rounds: round 1's runs are laid out at the clamped strength",
          [d.get("effects") for d in design1])
    check(r1.get("step") == "in the design box"
          and abs(added.get("static_friction", 0) - 0.31) < 1e-12
          and abs(added.get("static_friction_se", 1) - 0.0) < 1e-12
          and r1["held"] == [{"parameter": "static_friction", "bound": "upper", "value": 0.31,
                              "unbounded_change": 0.02}]
          and all(abs(float(d["static_friction"]) - 0.31) < 1e-12 for d in design1),
          "loop rounds: the step held in the design box is taken, and the bound recorded",
          {"step": r1.get("step"), "added": r1["added"], "held": r1.get("held")})
    a2 = r2["added"] or {}
    halfway = (abs(a2.get("static_friction", 0) - 0.305) < 1e-12
               and abs(a2.get("rolling_friction", 0) - 0.045) < 1e-12
               and abs(a2.get("theta", 0) - 0.15) < 1e-12)
    check(halfway and (r2["damped"] or {}).get("from_round") == 0
          and r2["start"]["x1"] == 0.3 and r2["start"]["theta"] == 0.0
          and "made the fit worse" in r2["damped"]["why"] and r2["stopped"] is None
          and bool(design2) and all(d["effects"] == "size_std=0.15" for d in design2)
          and all(float(d["static_friction"]) == a2["static_friction"] for d in design2),
          "loop rounds: round 1's runs fit worse, so round 2 goes half as far from the root",
          {"added": r2["added"], "damped": r2["damped"], "stopped": r2["stopped"]})
    # Round 2's point is a step of the line search between the root (no fit) and round 1's fit,
    # which held mu_s at the box's bound (its se 0): mu_s's se is unknown, not 0; the others
    # are round 1's.
    check("static_friction_se" in a2 and a2["static_friction_se"] is None
          and a2.get("rolling_friction_se") == 0.006 and a2.get("theta_se") == 0.12,
          "loop rounds: the damped round's standard errors are round 1's, and unknown for the "
          "mu_s it held at a bound", a2)
    check(s["outcome"] == "repair rejected" and s["added"] is None and s["kept_round"] is None
          and "Repair rejected" in s["verdict"] and "chi2 9, 7 against 5" in s["verdict"],
          "loop rounds: when the damped step fits worse too, the repair is rejected",
          {k: s[k] for k in ("outcome", "added", "kept_round", "verdict")})
    check(bool(rows) and all(r["after_mean"] == r["before_mean"] for r in rows),
          "loop rounds: after a rejected repair, the model after is the model before",
          [(r["before_mean"], r["after_mean"]) for r in rows])
elif scenario == "unmeasured":
    check({"parameter": "size_std", "bound": "upper", "value": 0.3, "unbounded_change": 0.5}
          in r1["held"] and r1["clamped"] == [] and abs((r1["added"] or {}).get("theta", 0) - 0.3) < 1e-12,
          "loop rounds: a strength held in its range by the step in the box is recorded as held, "
          "not clamped", {"held": r1["held"], "clamped": r1["clamped"], "added": r1["added"]})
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
# A damped step between two fits (as full-scale case a's round 3, between rounds 1 and 2, the
# second of which held mu_r at its bound) takes the larger of their standard errors, and for a
# parameter one of them held, the other's.
found=$(/usr/bin/python3 - <<'PY' 2>&1
import sys
sys.path.insert(0, "workflow/scripts")
from recalibration_chain import line_search_se
round1 = {"added": {"static_friction_se": 0.083, "rolling_friction_se": 0.013, "theta_se": 0.028},
          "held": []}
round2 = {"added": {"static_friction_se": 0.011, "rolling_friction_se": 0.0, "theta_se": 0.012},
          "held": [{"parameter": "rolling_friction", "bound": "lower", "value": 0.01}]}
got = line_search_se([round2, round1], "aspect_scale")
want = {"static_friction": 0.083, "rolling_friction": 0.013, "aspect_scale": 0.028}
print("ok" if got == want else got)
PY
)
if [ "$found" = ok ]; then
  pass "loop rounds: a damped step between two fits takes the larger of their standard errors"
else
  fail "loop rounds: a damped step between two fits takes the larger of their standard errors" "$found"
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
# A damped step whose anchor is a round, not the root: round 1's runs fit better than the
# verification (chi^2 4 against 5), so round 2 steps on from round 1 (unbounded: its se 0.01,
# 0.005, 0.1); round 2's runs fit worse (6 against 4), so round 3 goes half as far from round 1.
# Its se are the larger of rounds 1's and 2's, round 1's held mu_s counting for nothing:
# mu_s 0.01 (round 2's), mu_r 0.006 and size_std 0.12 (round 1's).
write_inputs 6.0
/usr/bin/python3 - "$LOOP" <<'PY'
import json, sys
path = f"{sys.argv[1]}/round2/discrepancy.json"
d = json.load(open(path))
d["chi_square"]["at_root"]["value"] = 4.0
json.dump(d, open(path, "w"))
PY
printf 'results: %s/results\nloop:\n  rounds: 3\n' "$T" > "$T/rounds.yaml"
out=$("$SNAKEMAKE" "$LOOP/round3/recalibration.json" --cores 1 --allowed-rules recalibrate \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1); rc=$?
found=$(/usr/bin/python3 - "$LOOP" <<'PY' 2>&1
import json, sys
r3 = json.load(open(f"{sys.argv[1]}/round3/recalibration.json"))
a = r3["added"] or {}
ok = ((r3["damped"] or {}).get("from_round") == 1 and a.get("static_friction_se") == 0.01
      and a.get("rolling_friction_se") == 0.006 and a.get("theta_se") == 0.12)
print("ok" if ok else {"damped": r3["damped"], "added": a})
PY
)
if [ $rc -eq 0 ] && [ "$found" = ok ]; then
  pass "loop rounds: a damped step anchored at round 1 takes the larger se of rounds 1 and 2"
else
  fail "loop rounds: a damped step anchored at round 1 takes the larger se of rounds 1 and 2" \
    "rc=$rc: $found $(grep -m2 -i 'error' <<<"$out" | tr '\n' ' ')"
fi
finish
