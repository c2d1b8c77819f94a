#!/usr/bin/env bash
# Rule synthetic_proof judges each synthetic case's loop summary against its sealed answer
# (the loop test, test_loop.sh, runs it on real loop results; this checks its judgement on made-up
# summaries in seconds): a named effect with the held-out error cut to 0.4 passes, one cut only to
# 0.6 fails, and a case with no hidden effect is flagged when an effect was added while one that
# adds nothing passes; over the two null cases, one flagged is P = 1 - 0.95^2 under
# Binomial(2, 0.05), and their gate chi-squares pooled, 13.35 on 6 dof plus 9.48 on 5, are 22.83
# on 11 (p = 0.018676, the value of GSL's gsl_cdf_chisq_Q), so the null arm fails. Made up again
# with b cut to 0.8 of 2.0 and the gates at 10.0 and 4.0 (pooled 14.0 on 11, p = 0.232993), the
# proof passes with c still flagged: the null arm is judged as a whole. There c's gate is a
# bootstrap's, statistic 25.0 with p = 0.2 and 10.0 its chi^2(6) quantile: the pool adds the
# quantile (adding 25.0 would give 29.0 on 11, p = 0.0023, and fail).
# Then the smoke variety's report shows that proof when config synthetic_proof names it, and a
# file that is not a proof is refused naming the field.
source "$(dirname "$0")/lib.sh"
scratch_setup
SYN=$T/results/synthetic
mkdir -p "$SYN/answers"
cat > "$T/proof.yaml" <<EOF
results: $T/results
synthetic:
  cases:
    - {name: tiny_synthetic_a, effect: aspect_scale, theta: 0.3, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_synthetic_b, effect: size_std, theta: 0.25, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_synthetic_c, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
    - {name: tiny_synthetic_d, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}
EOF
write_summaries() {  # results root, scenario (first or second)
/usr/bin/python3 - "$@" <<'PY'
import json, os, sys
root, scenario = sys.argv[1:]
cases = {  # case: (hidden effect, what the loop found: outcome, chosen, added, before, after,
    #           the gate's chi-square after refit and its dof)
    "tiny_synthetic_a": ("aspect_scale", "effect chosen", "aspect_scale", True, 3.0, 1.2, 40.0, 6),
    "tiny_synthetic_b": ("size_std", "effect chosen", "size_std", True, 2.0, 1.2, 30.0, 6),
    "tiny_synthetic_c": ("none", "effect chosen", "cohesion", True, 3.0, 2.0, 13.35, 6),
    "tiny_synthetic_d": ("none", "residual within noise", None, False, 1.0, 1.0, 9.48, 5),
}
if scenario == "second":
    cases["tiny_synthetic_b"] = ("size_std", "effect chosen", "size_std", True, 2.0, 0.8, 30.0, 6)
    cases["tiny_synthetic_c"] = cases["tiny_synthetic_c"][:6] + (25.0, 6)
    cases["tiny_synthetic_d"] = cases["tiny_synthetic_d"][:6] + (4.0, 5)
# A bootstrap gate: its statistic is not chi-square(dof), its p's quantile is.
bootstrap = {("second", "tiny_synthetic_c"): {"p": 0.2, "p_method": "parametric bootstrap",
                                              "equivalent_chi_square": 10.0}}
for name, (effect, outcome, chosen, added, before, after, chi2, dof) in cases.items():
    with open(f"{root}/synthetic/answers/{name}.json", "w") as f:
        json.dump({"case": name, "effect": effect, "theta": 0.3 if effect != "none" else 0.0,
                   "static_friction": 0.3, "rolling_friction": 0.05}, f)
    os.makedirs(f"{root}/{name}/loop", exist_ok=True)
    with open(f"{root}/{name}/loop/summary.json", "w") as f:
        json.dump({"outcome": outcome, "chosen": chosen, "verdict": "made up",
                   "added": {"effect": chosen, "theta": 0.2} if added else None,
                   "held_out_rms_normalised_error": {"before": before, "after": after,
                                                     "ratio": after / before},
                   "chi_square_after_refit": {"value": chi2, "dof": dof, "p": None,
                                              **bootstrap.get((scenario, name), {})},
                   "rounds": []}, f)
PY
}
prove() {
  "$SNAKEMAKE" synthetic_proof --cores 1 --allowed-rules synthetic_proof \
    --configfile config/smoke.yaml config/synthetic_smoke.yaml "$WORK/test.yaml" "$T/proof.yaml" 2>&1
}
write_summaries "$T/results" first
out=$(prove); rc=$?
if [ $rc -ne 0 ] || [ ! -s "$SYN/proof.json" ]; then
  fail "synthetic_proof ran" "rc=$rc: $(tail -5 <<<"$out")"; finish
fi
verdicts=$(/usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1]))
print(' '.join(f\"{c['case']}={c['pass']}\" for c in p['cases']), 'all=' + str(p['pass']))" "$SYN/proof.json")
if [ "$verdicts" = "tiny_synthetic_a=True tiny_synthetic_b=False tiny_synthetic_c=False tiny_synthetic_d=True all=False" ]; then
  pass "synthetic_proof: ratio 0.4 passes, 0.6 fails, an effect added to null data fails, none added passes"
else
  fail "synthetic_proof" "verdicts $verdicts"
fi
rate=$(/usr/bin/python3 -c "
import json, sys
n = json.load(open(sys.argv[1]))['null_draws']
g = n['pooled_gate_chi_square']
print(n['cases'], n['flagged'], round(n['p_at_least_flagged'], 12), n['consistent_with_alpha'],
      round(g['value'], 6), g['dof'], f\"{g['p']:.5g}\", g['cases'], n['pass'])" "$SYN/proof.json")
if [ "$rate" = "2 ['tiny_synthetic_c'] 0.0975 True 22.83 11 0.018676 2 False" ]; then
  pass "synthetic_proof: null draws counted (1 of 2 flagged, P = 0.0975) and pooled (22.83 on 11 dof, p = 0.018676): the null arm fails"
else
  fail "synthetic_proof null draws" "$rate"
fi
# Per effect, the draws passed and the exact 95 % interval of the rate: a passes its one draw
# (0.025 to 1, since 0.025 = q^1), b fails its one (0 to 0.975); a normal approximation would
# give 1 to 1 and 0 to 0.
rates=$(/usr/bin/python3 -c "
import json, sys
e = json.load(open(sys.argv[1]))['effects']
print(' '.join(f\"{k}={v['pass']}/{v['draws']}:{v['rate_interval_95'][0]:.4f}-{v['rate_interval_95'][1]:.4f}\"
               for k, v in sorted(e.items())))" "$SYN/proof.json" 2>&1)
[ "$rates" = "aspect_scale=1/1:0.0250-1.0000 size_std=0/1:0.0000-0.9750" ] \
  && grep -q "aspect_scale: 1 of 1 draw pass (95 % Clopper–Pearson interval of the rate 0.025 to 1.000)" "$SYN/proof.html" \
  && pass "synthetic_proof: per effect the draws passed and the Clopper-Pearson interval (1 of 1: 0.025 to 1; 0 of 1: 0 to 0.975), on the page too" \
  || fail "synthetic_proof rates" "$rates"
FAILS="The proof fails: 1 of 2 hidden effects named and repaired; the null arm (2 draws) fails"
# The page is the report's section: the same headline, pooled chi^2 and figure, plus the verdicts.
[ -s "$SYN/proof.html" ] && [ -s "$SYN/proof.png" ] && grep -q "FAIL" "$SYN/proof.html" \
  && grep -q "<strong class=bad>$FAILS</strong>" "$SYN/proof.html" \
  && grep -q "pooled: 22.83 on 11" "$SYN/proof.html" && grep -q "The loop's verdicts" "$SYN/proof.html" \
  && grep -q 'src="data:image/png;base64,' "$SYN/proof.html" \
  && pass "synthetic_proof: figure, and a page with the report's section and the verdicts" \
  || fail "synthetic_proof page" "$(grep -o '<h1>.\{0,300\}' "$SYN/proof.html" | head -2)"
# The smoke variety's report shows a proof that the config names (config synthetic_proof),
# re-running the report alone: to the smoke config, which has no synthetic cases, the proof is a
# plain input, never remade. Then the report is put back as the later tests expect it.
[ -s "$R/report/index.html" ] || { fail "report with proof" "needs the smoke results"; finish; }
HTML=$R/report/index.html
smoke --config synthetic_proof="$SYN/proof.json" > "$T/report.log" 2>&1; rc=$?
# The jobs it ran besides the target rule "all", from Snakemake's job stats.
jobs=$(awk '/^job  /{t=1; next} t && $1 == "total" {exit} t && $1 != "all" && $1 !~ /^-/ {print $1 "=" $2}' \
  "$T/report.log" | tr '\n' ' ')
reported=$(/usr/bin/python3 -c "
import json, sys
m = json.load(open(sys.argv[1] + '.manifest.json'))
print(any(i['path'].endswith('/synthetic/proof.json') for i in m['inputs']))" "$HTML" 2>&1)
if [ $rc -eq 0 ] && [ "$jobs" = "report=1 " ] \
   && grep -q "<strong class=bad>$FAILS</strong>" "$HTML" && grep -q "pooled: 22.83 on 11" "$HTML" \
   && grep -q 'alt="synthetic proof" src="data:image/png;base64,' "$HTML" && [ "$reported" = True ]; then
  pass "report: shows the named proof (1 of 2 effects, null arm fails, pooled 22.83 on 11 dof, figure), one job, proof in its manifest"
else
  fail "report with proof" "rc=$rc, jobs: $jobs, proof in manifest: $reported; $(grep -o '<h2 id="synthetic".\{0,300\}' "$HTML" | head -2)"
fi
printf '{"schema": "something else"}' > "$T/not_proof.json" && cp "$SYN/proof.png" "$T/proof.png"
out=$(smoke --dry-run --config synthetic_proof="$T/not_proof.json" 2>&1); rc=$?
[ $rc -ne 0 ] && grep -q "config error in the command line (--config): field 'synthetic_proof': .*is not a proof of rule synthetic_proof" <<<"$out" \
  && pass "report: a file that is no proof is refused, naming --config and the field" \
  || fail "report with a wrong proof" "rc=$rc: $(tail -3 <<<"$out")"
smoke > "$T/restore.log" 2>&1 && grep -q "No synthetic proof is shown" "$HTML" \
  && pass "report: without synthetic_proof the section says how to make one" \
  || fail "report restored" "$(tail -5 "$T/restore.log")"
# The second made-up set: every effect case passes and the null arm too, though c is flagged.
write_summaries "$T/results" second
out=$(prove); rc=$?
second=$(/usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1]))
n, g = p['null_draws'], p['null_draws']['pooled_gate_chi_square']
print(' '.join(f\"{c['case']}={c['pass']}\" for c in p['cases']), n['flagged'], round(g['value'], 6),
      g['dof'], f\"{g['p']:.6g}\", 'effects=' + str(p['effect_cases_pass']), 'null=' + str(n['pass']),
      'all=' + str(p['pass']))" "$SYN/proof.json" 2>&1)
if [ $rc -eq 0 ] && [ "$second" = "tiny_synthetic_a=True tiny_synthetic_b=True tiny_synthetic_c=False tiny_synthetic_d=True ['tiny_synthetic_c'] 14.0 11 0.232993 effects=True null=True all=True" ] \
   && grep -q "<strong class=ok>The proof passes: 2 of 2 hidden effects named and repaired; the null arm (2 draws) passes</strong>" "$SYN/proof.html" \
   && grep -q "FLAGGED</b> no significant residual" "$SYN/proof.html"; then
  pass "synthetic_proof: with 1 of 2 null draws flagged and the pooled gate at p = 0.23, the proof passes (c listed as flagged)"
else
  fail "synthetic_proof, second set" "rc=$rc: $second"
fi
finish
