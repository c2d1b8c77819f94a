#!/usr/bin/env bash
# scripts/reproduce.sh's --proof, refused in a second before anything is installed, built or run:
# a proof file that does not exist (named as the path it resolved, from the caller's folder),
# --proof without a file, and --proof beside --with-proof (one makes a proof, the other shows one
# made). That the report then has the proof among its inputs was checked by a dry run
# (docs/workflow.md); the report's use of config synthetic_proof is test_synthetic_proof.sh's.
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
finish
