#!/usr/bin/env bash
# Runs the workflow tests in order (the smoke pipeline first feeds the later ones) and prints
# "N passed, M failed" over all their PASS/FAIL lines. Exit 0 only if none failed.
cd "$(dirname "$0")"
# test_loop.sh (closing the loop on synthetic data) is not in the list: it passes, but takes
# about 75 min of the 2-core machine, more than CI should (docs/discrepancy.md, "Status").
TESTS=(test_lint.sh test_config_rejection.sh test_refine_plan.sh test_stale_lock.sh test_smoke_pipeline.sh test_variety_inputs.sh test_fill_height.sh test_engine_rebuild.sh test_report_chromium.sh test_paraview.sh test_audit.sh test_kill_resume.sh test_synthetic_proof.sh test_loop_rounds.sh test_loop_stale_round.sh test_loop_discrepancy.sh test_prove_status.sh test_prove_judge.sh test_reproduce_args.sh test_keep_evidence.sh)
log=$(mktemp)
for t in "${TESTS[@]}"; do
  echo "== $t"
  bash "$t" 2>&1 | tee -a "$log"
done
p=$(grep -c '^PASS' "$log"); f=$(grep -c '^FAIL' "$log")
rm -f "$log"
echo "$p passed, $f failed"
[ "$f" -eq 0 ] && [ "$p" -gt 0 ]
