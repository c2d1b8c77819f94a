#!/usr/bin/env bash
# The loop's recalibration rounds on made-up discrepancies, in seconds (the loop test,
# test_loop.sh, takes these paths only when its data happen to lead there): round 1's step asks
# for size_std 0.5, beyond the candidate's limit of 0.3 (config/loop_smoke.yaml), and must be
# clamped to 0.3 with the clamp recorded; round 1's runs then fit the measured data worse than
# the verification did (chi^2 9 against 5), so round 2 must stop, and the loop must report
# "repair rejected", add nothing, and give the model before as the model after.
source "$(dirname "$0")/lib.sh"
scratch_setup
printf 'results: %s/results\n' "$T" > "$T/rounds.yaml"
LOOP=$T/results/tiny/loop
mkdir -p "$LOOP/round1" "$LOOP/round2"
/usr/bin/python3 - "$LOOP" <<'PY'
import json, sys
loop = sys.argv[1]


def discrepancy(chi2, chosen):
    """What the rules read of a discrepancy.json: the chi^2 as it stands and the decision."""
    aug = {"parameters": [{"parameter": "static_friction", "change": 0.02, "change_se": 0.01},
                          {"parameter": "rolling_friction", "change": -0.01, "change_se": 0.005},
                          {"parameter": "size_std", "change": 0.5, "change_se": 0.1}]}
    return {"inputs": {"alpha": 0.05},
            "chi_square": {"at_root": {"value": chi2, "dof": 2, "p": 0.01},
                           "after_refit": {"value": chi2, "dof": 0, "p": None,
                                           "calibration_parameters": 2}},
            "candidates": [{"parameter": "size_std", "augmented": aug}],
            "decision": {"outcome": "effect chosen", "chosen": chosen, "verdict": "made up"}}


json.dump({"group": 2, "x1": 0.3, "x2": 0.05, "testable": True}, open(f"{loop}/root.json", "w"))
json.dump(discrepancy(5.0, "size_std"), open(f"{loop}/discrepancy.json", "w"))
json.dump(discrepancy(9.0, "size_std"), open(f"{loop}/round2/discrepancy.json", "w"))
for name, angle in (("verify.csv", 23.0), ("round1/runs.csv", 30.0)):
    with open(f"{loop}/{name}", "w") as f:
        f.write("container,replicate,seed,angle\n")
        for c in ("acrylic_box", "aluminium_cylinder"):
            for k, jitter in enumerate((-0.5, 0.0, 0.5)):
                f.write(f"{c},{k + 1},{k + 10},{angle + jitter}\n")
PY
out=$("$SNAKEMAKE" "$LOOP/summary.json" --cores 1 --allowed-rules recalibrate loop_errors \
  --configfile config/smoke.yaml config/loop_smoke.yaml "$WORK/test.yaml" "$T/rounds.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$LOOP/summary.json" ]; then
  fail "loop rounds ran" "rc=$rc: $(tail -5 <<<"$out")"; finish
fi
checks=$(/usr/bin/python3 - "$LOOP" 2>&1 <<'PY'
import csv, json, sys
loop = sys.argv[1]
r1 = json.load(open(f"{loop}/round1/recalibration.json"))
r2 = json.load(open(f"{loop}/round2/recalibration.json"))
s = json.load(open(f"{loop}/summary.json"))
rows = list(csv.DictReader(open(f"{loop}/before_after.csv")))
design = list(csv.DictReader(open(f"{loop}/round1/design.csv")))


failed = 0


def check(ok, name, found):
    global failed
    failed += not ok
    print(("PASS " if ok else "FAIL ") + name + ("" if ok else f": {found}"))


added = r1["added"] or {}
check(abs(added.get("theta", 0) - 0.3) < 1e-12
      and {"parameter": "size_std", "value": 0.5, "bound": 0.3} in r1["clamped"],
      "loop rounds: a step beyond the candidate's limit is clamped to it and recorded",
      f"added {r1['added']}, clamped {r1['clamped']}")
check(bool(design) and all(d["effects"] == "size_std=0.3" for d in design),
      "loop rounds: round 1's runs are laid out at the clamped strength",
      [d.get("effects") for d in design])
check(r2["added"] is None and "made the fit worse" in (r2["stopped"] or ""),
      "loop rounds: round 2 stops when round 1's runs fit worse", r2["stopped"])
check(s["outcome"] == "repair rejected" and s["added"] is None and s["kept_round"] is None
      and "Repair rejected" in s["verdict"],
      "loop rounds: a repair that fits worse than the model before is rejected",
      {k: s[k] for k in ("outcome", "added", "kept_round")})
check(bool(rows) and all(r["after_mean"] == r["before_mean"] for r in rows),
      "loop rounds: after a rejected repair, the model after is the model before",
      [(r["before_mean"], r["after_mean"]) for r in rows])
sys.exit(1 if failed else 0)
PY
); rc=$?
echo "$checks"
if [ $rc -ne 0 ]; then
  FAILED=$((FAILED + 1))
  # run_all.sh counts FAIL lines: a check script that crashed printed none.
  grep -q '^FAIL' <<<"$checks" \
    || fail "loop rounds checks" "the check script failed: $(tail -2 <<<"$checks")"
fi
finish
