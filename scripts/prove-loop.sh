#!/usr/bin/env bash
# The proof of the loop on synthetic data (docs/discrepancy.md), end to end: makes the measured
# data of every case of a synthetic config, calibrates each case as a variety (the loop
# included), then judges them against their sealed answers (rule synthetic_proof).
#   bash scripts/prove-loop.sh [--config FILE]... [--cores N] [-- SNAKEMAKE ARGS...]
# The config files are merged in order over config/paper.yaml; the default is
# config/synthetic_paper.yaml (the full scale: some 550 runs, some 10 h of a 2-core machine). A
# second call carries on where the first stopped. The verdicts land in
# <results>/synthetic/proof.html and proof.json. A rebuilt engine with the same simulation digest
# (docs/workflow.md) keeps every run made so far; a run killed midway leaves a lock that the next
# call lifts.
set -euo pipefail
cd "$(dirname "$0")/.."
CONFIGS=()
CORES=$(nproc)
EXTRA=()
while [ $# -gt 0 ]; do
  case "$1" in
    --config|--cores) [ $# -ge 2 ] || { echo "prove-loop.sh: $1 needs a value" >&2; exit 2; } ;;&
    --config) CONFIGS+=("$2"); shift 2 ;;
    --cores) CORES=$2; shift 2 ;;
    --) shift; EXTRA=("$@"); break ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "prove-loop.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#CONFIGS[@]} -gt 0 ] || CONFIGS=(config/synthetic_paper.yaml)
for f in "${CONFIGS[@]}"; do
  [ -f "$f" ] || { echo "prove-loop.sh: no config file '$f'" >&2; exit 2; }
done
# The cases and the results folder, as Snakemake will merge the files (mappings key by key).
read -r RESULTS CASES < <(/usr/bin/python3 -c "import sys, yaml
def merge(a, b):
    for k, v in b.items():
        a[k] = merge(a.get(k, {}), v) if isinstance(v, dict) and isinstance(a.get(k), dict) else v
    return a
c = {}
for f in ['config/paper.yaml'] + sys.argv[1:]:
    merge(c, yaml.safe_load(open(f)) or {})
print(c['results'], ' '.join(x['name'] for x in c.get('synthetic', {}).get('cases', [])))" \
  "${CONFIGS[@]}")
[ -n "${CASES:-}" ] || { echo "prove-loop.sh: ${CONFIGS[*]}: no synthetic.cases" >&2; exit 2; }
bash scripts/reproduce.sh --build-only --cores "$CORES"
BUILD=${REPOSE_BUILD_DIR:-build}
# A run killed with the session leaves Snakemake's lock behind; with no Snakemake working in
# this folder any more, the lock is stale and is lifted (a live one is left to stop us).
if [ -n "$(ls -A .snakemake/locks 2>/dev/null)" ]; then
  here=$(pwd -P) live=0
  for pid in $(pgrep -f snakemake || true); do
    [ "$pid" != $$ ] && [ "$(readlink "/proc/$pid/cwd" 2>/dev/null)" = "$here" ] && live=1
  done
  if [ $live -eq 0 ]; then
    echo "== lifting the stale lock of a killed run"
    /usr/bin/snakemake --unlock --cores 1 --configfile "${CONFIGS[@]}" \
      --config engine="$BUILD/repose" > /dev/null
  fi
fi
smk() {  # target, then config pairs
  local target=$1; shift
  /usr/bin/snakemake "$target" --cores "$CORES" --configfile "${CONFIGS[@]}" --rerun-incomplete \
    --show-failed-logs "${EXTRA[@]}" --config engine="$BUILD/repose" "$@"
}
echo "== synthetic data for: $CASES"
smk synthetic_data
for case in $CASES; do
  echo "== calibrating $case ($(date -u +%H:%M))"
  smk all varieties_dir="$RESULTS/synthetic/varieties" variety="$case"
done
echo "== judging the cases against their answers"
smk synthetic_proof
echo "proof: $RESULTS/synthetic/proof.html (the report shows it: bash scripts/reproduce.sh --with-proof)"
