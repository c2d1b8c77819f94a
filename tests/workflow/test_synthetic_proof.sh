#!/usr/bin/env bash
# Rule synthetic_proof judges each synthetic case's loop summary against its sealed answer
# (the loop test, test_loop.sh, runs it on real loop results; this checks its judgement on made-up
# summaries in seconds): a named effect with the held-out error cut to 0.4 passes, one cut only to
# 0.6 fails, and a case with no hidden effect fails when an effect was added; over the null cases,
# one flagged of one is P = alpha = 0.05 under Binomial(1, alpha).
source "$(dirname "$0")/lib.sh"
scratch_setup
SYN=$T/results/synthetic
mkdir -p "$SYN/answers"
printf 'results: %s/results\n' "$T" > "$T/proof.yaml"
/usr/bin/python3 - "$T/results" <<'PY'
import json, os, sys
root = sys.argv[1]
cases = {  # case: (hidden effect, what the loop found: outcome, chosen, added, before, after)
    "tiny_synthetic_a": ("aspect_scale", "effect chosen", "aspect_scale", True, 3.0, 1.2),
    "tiny_synthetic_b": ("size_std", "effect chosen", "size_std", True, 2.0, 1.2),
    "tiny_synthetic_c": ("none", "effect chosen", "cohesion", True, 3.0, 2.0),
}
for name, (effect, outcome, chosen, added, before, after) in cases.items():
    with open(f"{root}/synthetic/answers/{name}.json", "w") as f:
        json.dump({"case": name, "effect": effect, "theta": 0.3 if effect != "none" else 0.0,
                   "static_friction": 0.3, "rolling_friction": 0.05}, f)
    os.makedirs(f"{root}/{name}/loop", exist_ok=True)
    with open(f"{root}/{name}/loop/summary.json", "w") as f:
        json.dump({"outcome": outcome, "chosen": chosen, "verdict": "made up",
                   "added": {"effect": chosen, "theta": 0.2} if added else None,
                   "held_out_rms_normalised_error": {"before": before, "after": after,
                                                     "ratio": after / before},
                   "rounds": []}, f)
PY
out=$("$SNAKEMAKE" synthetic_proof --cores 1 --allowed-rules synthetic_proof \
  --configfile config/smoke.yaml config/synthetic_smoke.yaml "$WORK/test.yaml" "$T/proof.yaml" 2>&1); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$SYN/proof.json" ]; then
  fail "synthetic_proof ran" "rc=$rc: $(tail -5 <<<"$out")"; finish
fi
verdicts=$(/usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1]))
print(' '.join(f\"{c['case']}={c['pass']}\" for c in p['cases']), 'all=' + str(p['pass']))" "$SYN/proof.json")
if [ "$verdicts" = "tiny_synthetic_a=True tiny_synthetic_b=False tiny_synthetic_c=False all=False" ]; then
  pass "synthetic_proof: ratio 0.4 passes, 0.6 fails, an effect added to null data fails"
else
  fail "synthetic_proof" "verdicts $verdicts"
fi
rate=$(/usr/bin/python3 -c "
import json, sys
n = json.load(open(sys.argv[1]))['null_draws']
print(n['cases'], n['flagged'], round(n['p_at_least_flagged'], 12), n['consistent_with_alpha'])" "$SYN/proof.json")
if [ "$rate" = "1 ['tiny_synthetic_c'] 0.05 True" ]; then
  pass "synthetic_proof: null draws counted (1 of 1 flagged, P = 0.05 at alpha 0.05)"
else
  fail "synthetic_proof null draws" "$rate"
fi
[ -s "$SYN/proof.html" ] && grep -q "FAIL" "$SYN/proof.html" && [ -s "$SYN/proof.png" ] \
  && pass "synthetic_proof: page and figure written" || fail "synthetic_proof page" "missing"
finish
