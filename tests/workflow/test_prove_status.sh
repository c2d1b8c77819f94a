#!/usr/bin/env bash
# scripts/prove-loop.sh --status on a made-up results folder, in a second: for each case it must
# count what is on disk (synthetic, design, verification, loop and after-runs), give the loop's
# outcome where it has run, and the proof's verdict with the cases it judged and those it did not (a
# proof made with --case judges only some); and it must run nothing. --case keeps only
# the named cases and refuses one the configs lack.
source "$(dirname "$0")/lib.sh"
scratch_setup
RES=$T/results
printf 'results: %s\nsynthetic:\n  cases:\n' "$RES" > "$T/status.yaml"
for c in tiny_synthetic_x tiny_synthetic_y; do
  printf '    - {name: %s, effect: none, static_friction: 0.3, rolling_friction: 0.05, replicates: 4}\n' \
    "$c" >> "$T/status.yaml"
done
mkrun() { mkdir -p "$RES/$1" && : > "$RES/$1/result.h5"; }
for k in 1 2 3; do mkrun "tiny/synthetic/tiny_synthetic_x-acrylic_box-$k"; done
mkrun tiny/synthetic/tiny_synthetic_y-acrylic_box-1
mkdir -p "$RES/synthetic/answers" && echo '{}' > "$RES/synthetic/answers/tiny_synthetic_x.json"
for k in 1 2 3 4 5; do mkrun "tiny_synthetic_x/runs/acrylic_box-s0.100-r0.010-$k"; done
mkrun tiny_synthetic_x/verify/acrylic_box-root1-1
mkrun tiny_synthetic_x/loop/acrylic_box-root1-size_std-1
mkrun tiny_synthetic_x/after/acrylic_box-after1-1
mkrun tiny_synthetic_x/after/acrylic_box-after1-2
mkdir -p "$RES/tiny_synthetic_x/loop"
echo '{"outcome": "effect chosen", "held_out_rms_normalised_error": {"before": 4.0946, "after": 1.0}}' \
  > "$RES/tiny_synthetic_x/loop/summary.json"
out=$(bash scripts/prove-loop.sh --status --config config/smoke.yaml --config config/loop_smoke.yaml \
  --config config/synthetic_smoke.yaml --config "$T/status.yaml" 2>&1); rc=$?
want_x="tiny_synthetic_x: data made (3 runs); design runs 5 of 36; verification runs 1; loop runs 1 + 2 after; loop done: effect chosen, held-out RMS error/sd 4.09 -> 1"
want_y="tiny_synthetic_y: data not made yet (1 runs); design runs 0 of 36; verification runs 0; loop runs 0 + 0 after; loop not done"
if [ $rc -eq 0 ] && grep -qxF "$want_x" <<<"$out" && grep -qxF "$want_y" <<<"$out" \
  && grep -qxF "proof: not judged yet ($RES/synthetic/proof.json)" <<<"$out"; then
  pass "prove-loop --status counts each case's runs and gives the loop's outcome"
else
  fail "prove-loop --status counts each case's runs and gives the loop's outcome" "rc=$rc: $out"
fi
echo '{"pass": true, "cases": [{"case": "tiny_synthetic_x"}]}' > "$RES/synthetic/proof.json"
out=$(bash scripts/prove-loop.sh --status --config config/smoke.yaml --config config/loop_smoke.yaml \
  --config config/synthetic_smoke.yaml --config "$T/status.yaml" 2>&1)
if grep -qxF "proof: PASS ($RES/synthetic/proof.json): judged tiny_synthetic_x; not judged: tiny_synthetic_y" <<<"$out" \
  && ! grep -q '^== ' <<<"$out" \
  && [ ! -e "$RES/synthetic/varieties" ] && [ ! -e "$RES/tiny_synthetic_y/runs" ]; then
  pass "prove-loop --status gives the proof's verdict, the cases it judged and those it did not, and runs nothing"
else
  fail "prove-loop --status gives the proof's verdict and the cases it judged" "$out"
fi
out=$(bash scripts/prove-loop.sh --status --config config/smoke.yaml --config config/loop_smoke.yaml \
  --config config/synthetic_smoke.yaml --config "$T/status.yaml" --case tiny_synthetic_y 2>&1); rc=$?
if [ $rc -eq 0 ] && grep -qxF "$want_y" <<<"$out" && ! grep -q '^tiny_synthetic_x' <<<"$out"; then
  pass "prove-loop --case keeps only the named case"
else
  fail "prove-loop --case keeps only the named case" "rc=$rc: $out"
fi
out=$(bash scripts/prove-loop.sh --status --config config/smoke.yaml --config config/loop_smoke.yaml \
  --config config/synthetic_smoke.yaml --config "$T/status.yaml" --case tiny_synthetic_z 2>&1); rc=$?
if [ $rc -eq 2 ] && grep -qF -- "--case tiny_synthetic_z: no such case" <<<"$out" \
  && grep -qF "$T/status.yaml" <<<"$out"; then
  pass "prove-loop --case refuses a case the configs lack, naming it and the files"
else
  fail "prove-loop --case refuses a case the configs lack, naming it and the files" "rc=$rc: $out"
fi
out=$(bash scripts/prove-loop.sh --status --bogus 2>&1); rc=$?
if [ $rc -eq 2 ] && grep -q "unknown argument '--bogus'" <<<"$out"; then
  pass "prove-loop refuses an unknown argument, naming it"
else
  fail "prove-loop refuses an unknown argument, naming it" "rc=$rc: $out"
fi
finish
