#!/usr/bin/env bash
# scripts/prove-loop.sh --judge, on made-up answers and loop summaries with no run behind them (as
# a case made in another folder, or kept without its runs, has): it must refuse while a case's
# summary is missing, naming the file and making nothing; then judge the two cases as one proof
# (an effect case that passes and a null case that passes: the whole passes) with rule
# synthetic_proof alone. Case x's variety file is made newer than its answer, so Snakemake would
# remake the answer (from synthetic runs that are absent) if the judge let any other rule run.
source "$(dirname "$0")/lib.sh"
scratch_setup
RES=$T/results
printf 'results: %s\nsynthetic:\n  cases:\n' "$RES" > "$T/judge.yaml"
printf '    - {name: tiny_synthetic_x, effect: size_std, theta: 0.25, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}\n' >> "$T/judge.yaml"
printf '    - {name: tiny_synthetic_y, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}\n' >> "$T/judge.yaml"
mkdir -p "$RES/synthetic/answers" "$RES/tiny_synthetic_x/loop" "$RES/tiny_synthetic_y/loop"
for c in x y; do
  effect=$([ $c = x ] && echo size_std || echo none)
  echo "{\"case\": \"tiny_synthetic_$c\", \"effect\": \"$effect\", \"theta\": 0.25, \"static_friction\": 0.3, \"rolling_friction\": 0.05}" \
    > "$RES/synthetic/answers/tiny_synthetic_$c.json"
done
mkdir -p "$RES/synthetic/varieties/tiny_synthetic_x"
echo 'container,observable,replicate,value' > "$RES/synthetic/varieties/tiny_synthetic_x/measured.csv"
touch -d '+1 minute' "$RES/synthetic/varieties/tiny_synthetic_x/measured.csv"
echo '{"outcome": "effect chosen", "chosen": "size_std", "added": {"effect": "size_std", "theta": 0.24},
  "verdict": "made up", "held_out_rms_normalised_error": {"before": 5.0, "after": 1.25, "ratio": 0.25},
  "chi_square_after_refit": {"value": 242.0, "dof": 6, "p": 0.00025}, "rounds": []}' \
  > "$RES/tiny_synthetic_x/loop/summary.json"
judge() {
  bash scripts/prove-loop.sh --judge --cores 1 --config config/smoke.yaml --config config/loop_smoke.yaml \
    --config config/synthetic_smoke.yaml --config "$WORK/test.yaml" --config "$T/judge.yaml" 2>&1
}
out=$(judge); rc=$?
if [ $rc -eq 2 ] && grep -qF "not made yet: $RES/tiny_synthetic_y/loop/summary.json (run it without --judge" <<<"$out" \
  && ! grep -q "tiny_synthetic_x/loop/summary.json" <<<"$out" && [ ! -e "$RES/synthetic/proof.json" ] \
  && ! grep -q '^== ' <<<"$out"; then
  pass "prove-loop --judge refuses a case whose loop is not done, naming its summary, and makes nothing"
else
  fail "prove-loop --judge refuses a case whose loop is not done" "rc=$rc: $(tail -5 <<<"$out")"
fi
echo '{"outcome": "residual within noise", "chosen": null, "added": null, "verdict": "made up",
  "held_out_rms_normalised_error": {"before": 0.9, "after": 0.9, "ratio": 1.0},
  "chi_square_after_refit": {"value": 8.9, "dof": 6, "p": 0.18}, "rounds": []}' \
  > "$RES/tiny_synthetic_y/loop/summary.json"
out=$(judge); rc=$?
# The jobs it ran, from Snakemake's job stats.
jobs=$(awk '/^job  /{t=1; next} t && $1 == "total" {exit} t && $1 !~ /^-/ {print $1 "=" $2}' <<<"$out" | tr '\n' ' ')
verdict=$(/usr/bin/python3 -c "
import json, sys
p = json.load(open(sys.argv[1]))
print(' '.join(f\"{c['case']}={c['pass']}\" for c in p['cases']), 'nulls=' + str(p['null_draws']['cases']),
      'all=' + str(p['pass']))" "$RES/synthetic/proof.json" 2>&1)
if [ $rc -eq 0 ] && [ "$jobs" = "synthetic_proof=1 " ] \
  && [ "$verdict" = "tiny_synthetic_x=True tiny_synthetic_y=True nulls=1 all=True" ] \
  && [ ! -e "$RES/tiny/synthetic" ]; then
  pass "prove-loop --judge judges both cases as one proof (the whole passes) with rule synthetic_proof alone"
else
  fail "prove-loop --judge judges both cases as one proof" "rc=$rc jobs='$jobs' verdict='$verdict': $(tail -8 <<<"$out")"
fi
finish
