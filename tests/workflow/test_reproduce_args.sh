#!/usr/bin/env bash
# scripts/reproduce.sh's --proof, refused in a second before anything is installed, built or run:
# a proof file that does not exist (named as the path it resolved, from the caller's folder),
# --proof without a file, and --proof beside --with-proof (one makes a proof, the other shows one
# made). Then, as a dry run of the paper's workflow (`-- -pn`: -n in a cluster of short flags, as
# argparse reads it; it installs what is missing and builds the engine, as CI has), a made-up
# proof given with --proof is among the inputs of rule report, nothing is made and nothing
# audited; the report's use of config synthetic_proof is test_synthetic_proof.sh's.
source "$(dirname "$0")/lib.sh"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
check() {  # name, wanted message, arguments...
  local name=$1 want=$2; shift 2
  out=$(cd "$T" && bash "$REPO/scripts/reproduce.sh" "$@" 2>&1); rc=$?
  if [ $rc -eq 2 ] && grep -qxF "$want" <<<"$out" && ! grep -q "install-deps\|Building\|snakemake" <<<"$out"; then
    pass "reproduce.sh refuses $name, before installing or building"
  else
    fail "reproduce.sh refuses $name" "rc=$rc: $out"
  fi
}
check "a --proof file that does not exist, naming it" \
  "reproduce.sh: --proof $T/no-proof.json: no such file" --proof no-proof.json
check "--proof without a file" "reproduce.sh: --proof needs a file" --proof
echo '{}' > "$T/proof.json"
check "--proof beside --with-proof" \
  "reproduce.sh: --with-proof makes a proof, --proof shows one made: give one" --with-proof --proof "$T/proof.json"
echo '{"schema": "repose.synthetic_proof/2", "pass": true, "cases": []}' > "$T/proof.json"
: > "$T/proof.png"
made_before=$(ls -d "$REPO/results/longdan5" 2>/dev/null)
out=$(cd "$T" && bash "$REPO/scripts/reproduce.sh" --proof proof.json -- -pn 2>&1); rc=$?
report_inputs=$(grep -A1 "^rule report:" <<<"$out" | grep "^ *input:")
if [ $rc -eq 0 ] && grep -qF "$T/proof.json" <<<"$report_inputs" && grep -qF "$T/proof.png" <<<"$report_inputs" \
  && grep -qxF "reproduce.sh: a dry run: nothing made, nothing audited" <<<"$out" \
  && [ "$(ls -d "$REPO/results/longdan5" 2>/dev/null)" = "$made_before" ]; then
  pass "reproduce.sh --proof FILE -- -pn: the proof is among rule report's inputs; nothing made or audited"
else
  fail "reproduce.sh --proof FILE -- -pn" "rc=$rc report inputs '${report_inputs:0:300}': $(tail -5 <<<"$out")"
fi
finish
