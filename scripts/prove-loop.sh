#!/usr/bin/env bash
# The proof of the loop on synthetic data (docs/discrepancy.md), end to end: makes the measured
# data of every case of a synthetic config, calibrates each case as a variety (the loop
# included), then judges them against their sealed answers (rule synthetic_proof).
#   bash scripts/prove-loop.sh [--config FILE]... [--case NAME]... [--cores N] [-- SNAKEMAKE ARGS...]
#   bash scripts/prove-loop.sh [--config FILE]... [--case NAME]... --status   (how far; runs nothing)
#   bash scripts/prove-loop.sh [--config FILE]... [--case NAME]... --judge    (the proof alone)
# The config files are merged in order over config/paper.yaml; the default is
# config/synthetic_paper.yaml (the full scale: 546 runs, about 8.5 h of a 2-core machine). A
# second call carries on where the first stopped. The verdicts land in
# <results>/synthetic/proof.html and proof.json. A rebuilt engine with the same simulation digest
# (docs/workflow.md) keeps every run made so far; a run killed midway leaves a lock that the next
# call lifts. --case keeps only the named cases of the configs: their data, calibrations and a
# proof.json that judges them alone. The cases share no run (seeds are functions of the names),
# so a case made alone is the same as in the whole, and a proof too long for one sitting can be
# made a case at a time. --judge runs rule synthetic_proof alone, on the answers and loop summaries
# as they are: cases made a case at a time (in one results folder, or brought together from
# several) are judged as one proof, and nothing upstream is remade, so a folder whose runs were
# left out (studies/full-scale-proof/evidence) can be judged too. A case not made yet stops it, named.
set -euo pipefail
cd "$(dirname "$0")/.."
CONFIGS=()
CORES=$(nproc)
EXTRA=()
STATUS=0
JUDGE=0
ONLY=()
while [ $# -gt 0 ]; do
  case "$1" in
    --config|--cores|--case) [ $# -ge 2 ] || { echo "prove-loop.sh: $1 needs a value" >&2; exit 2; } ;;&
    --config) CONFIGS+=("$2"); shift 2 ;;
    --cores) CORES=$2; shift 2 ;;
    --case) ONLY+=("$2"); shift 2 ;;
    --status) STATUS=1; shift ;;
    --judge) JUDGE=1; shift ;;
    --) shift; EXTRA=("$@"); break ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "prove-loop.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#CONFIGS[@]} -gt 0 ] || CONFIGS=(config/synthetic_paper.yaml)
for f in "${CONFIGS[@]}"; do
  [ -f "$f" ] || { echo "prove-loop.sh: no config file '$f'" >&2; exit 2; }
done
# The cases and the results folder, as Snakemake will merge the files (mappings key by key).
# With --case, the kept cases are written to a config of their own, merged last.
OVERLAY=
if [ ${#ONLY[@]} -gt 0 ]; then
  OVERLAY=$(mktemp --suffix=.yaml)
  trap 'rm -f "$OVERLAY"' EXIT
fi
read -r RESULTS DESIGN_RUNS CASES < <(/usr/bin/python3 -c "import sys, yaml
def merge(a, b):
    for k, v in b.items():
        a[k] = merge(a.get(k, {}), v) if isinstance(v, dict) and isinstance(a.get(k), dict) else v
    return a
overlay, only, files = sys.argv[1], sys.argv[2].split(), sys.argv[3:]
c = {}
for f in ['config/paper.yaml'] + files:
    merge(c, yaml.safe_load(open(f)) or {})
cases = c.get('synthetic', {}).get('cases', [])
if only:
    names = [x['name'] for x in cases]
    for n in only:
        if n not in names:
            sys.exit(f'prove-loop.sh: --case {n}: no such case in synthetic.cases of {\" \".join(files)}'
                     f' (there: {\" \".join(names) or \"none\"})')
    cases = [x for x in cases if x['name'] in only]
    with open(overlay, 'w') as out:
        # In the configs' key order: Snakemake compares params as text, so a sorted copy of a
        # case would make its answer's params differ from the whole config's.
        yaml.safe_dump({'synthetic': {'cases': cases}}, out, sort_keys=False)
d = c['design']
print(c['results'], len(d['static_friction']) * len(d['rolling_friction']) * d['replicates']
      * len(d['containers']), ' '.join(x['name'] for x in cases))" \
  "$OVERLAY" "${ONLY[*]:-}" "${CONFIGS[@]}") || exit 2
[ -z "$OVERLAY" ] || CONFIGS+=("$OVERLAY")
[ -n "${CASES:-}" ] || { echo "prove-loop.sh: ${CONFIGS[*]}: no synthetic.cases" >&2; exit 2; }
if [ $STATUS -eq 1 ]; then  # what is on disk, case by case: runs made, the loop's outcome
  /usr/bin/python3 - "$RESULTS" "$DESIGN_RUNS" "$CASES" <<'PY'
import glob, json, os, sys
results, design_runs, cases = sys.argv[1], sys.argv[2], sys.argv[3].split()
def runs(pattern):
    return len(glob.glob(os.path.join(results, pattern, "result.h5")))
def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        sys.exit(f"prove-loop.sh --status: {path}: not readable JSON ({e})")
proof = os.path.join(results, "synthetic", "proof.json")
for case in cases:
    made = os.path.exists(os.path.join(results, "synthetic", "answers", f"{case}.json"))
    line = [f"{case}: data {'made' if made else 'not made yet'} "
            f"({runs(f'*/synthetic/{case}-*')} runs)",
            f"design runs {runs(f'{case}/runs/*')} of {design_runs}", f"verification runs {runs(f'{case}/verify/*')}",
            f"loop runs {runs(f'{case}/loop/*')} + {runs(f'{case}/after/*')} after"]
    summary = os.path.join(results, case, "loop", "summary.json")
    if os.path.exists(summary):
        s = load(summary)
        h = s.get("held_out_rms_normalised_error") or {}
        line.append(f"loop done: {s['outcome']}, held-out RMS error/sd "
                    + " -> ".join(f"{h[k]:.3g}" for k in ("before", "after") if h.get(k) is not None))
    else:
        line.append("loop not done")
    print("; ".join(line))
if os.path.exists(proof):
    # A proof judges the cases it was made with, which need not be these (--case, --judge).
    p = load(proof)
    judged = [c.get("case") for c in p.get("cases", [])]
    left = [c for c in cases if c not in judged]
    print(f"proof: {'PASS' if p.get('pass') else 'FAIL'} ({proof}): judged {' '.join(judged) or 'none'}"
          + (f"; not judged: {' '.join(left)}" if left else ""))
else:
    print(f"proof: not judged yet ({proof})")
PY
  exit 0
fi
if [ $JUDGE -eq 1 ]; then
  missing=()
  for case in $CASES; do
    for f in "$RESULTS/synthetic/answers/$case.json" "$RESULTS/$case/loop/summary.json"; do
      [ -f "$f" ] || missing+=("$f")
    done
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "prove-loop.sh --judge: not made yet: ${missing[*]} (run it without --judge to make them)" >&2
    exit 2
  fi
fi
bash scripts/reproduce.sh --build-only --cores "$CORES"
BUILD=${REPOSE_BUILD_DIR:-build}
# A run killed with the session leaves Snakemake's lock behind; with no Snakemake working in
# this folder any more, the lock is stale and is lifted (a live one is left to stop us).
bash scripts/unlock-stale.sh --configfile "${CONFIGS[@]}" --config engine="$BUILD/repose"
smk() {  # target, then config pairs
  local target=$1; shift
  /usr/bin/snakemake "$target" --cores "$CORES" --configfile "${CONFIGS[@]}" --rerun-incomplete \
    --show-failed-logs "${EXTRA[@]}" "${ALLOWED[@]}" --config engine="$BUILD/repose" "$@"
}
ALLOWED=()
if [ $JUDGE -eq 1 ]; then
  echo "== judging the cases against their answers, as their loops left them"
  ALLOWED=(--allowed-rules synthetic_proof)  # the rest are files, never remade
  smk synthetic_proof
  echo "proof: $RESULTS/synthetic/proof.html"
  exit 0
fi
echo "== synthetic data for: $CASES"
smk synthetic_data
for case in $CASES; do
  echo "== calibrating $case ($(date -u +%H:%M))"
  smk all varieties_dir="$RESULTS/synthetic/varieties" variety="$case"
done
echo "== judging the cases against their answers"
smk synthetic_proof
echo "proof: $RESULTS/synthetic/proof.html (the report shows it: bash scripts/reproduce.sh --with-proof)"
