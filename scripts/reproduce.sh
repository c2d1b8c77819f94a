#!/usr/bin/env bash
# The full reproduction on a fresh Debian machine: installs the missing Debian packages, builds
# the engine, runs the workflow with the paper's design (config/paper.yaml) and audits the result.
#   bash scripts/reproduce.sh [--variety NAME] [--cores N] [--build-only]
#                             [--with-proof | --proof FILE] [-- SNAKEMAKE ARGS...]   (-n: a dry run)
# The report lands in results/<variety>/report/index.html. --with-proof first runs the loop's
# proof on synthetic data (scripts/prove-loop.sh, full scale: about 8.5 h more on 2 cores,
# resumable) and the report then shows its verdicts. --proof FILE shows a proof already made
# (a proof.json of rule synthetic_proof, e.g. judged case by case with prove-loop.sh --judge)
# and runs none. (It has its own option because a second --config among the Snakemake arguments
# would replace this script's, and with it the variety and the engine.)
set -euo pipefail
HERE=$(pwd)
cd "$(dirname "$0")/.."
VARIETY=longdan5
CORES=$(nproc)
BUILD_ONLY=0
WITH_PROOF=0
PROOF_FILE=
EXTRA=()
while [ $# -gt 0 ]; do
  case "$1" in
    --variety) VARIETY=$2; shift 2 ;;
    --cores) CORES=$2; shift 2 ;;
    --build-only) BUILD_ONLY=1; shift ;;
    --with-proof) WITH_PROOF=1; shift ;;
    --proof)
      [ $# -ge 2 ] || { echo "reproduce.sh: --proof needs a file" >&2; exit 2; }
      case $2 in /*) PROOF_FILE=$2 ;; *) PROOF_FILE=$HERE/$2 ;; esac
      shift 2 ;;
    --) shift; EXTRA=("$@"); break ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "reproduce.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
if [ -n "$PROOF_FILE" ]; then
  [ "$WITH_PROOF" -eq 0 ] || { echo "reproduce.sh: --with-proof makes a proof, --proof shows one made: give one" >&2; exit 2; }
  [ -f "$PROOF_FILE" ] || { echo "reproduce.sh: --proof $PROOF_FILE: no such file" >&2; exit 2; }
fi
bash scripts/install-deps.sh
BUILD=${REPOSE_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release > "$BUILD.configure.log" 2>&1 || { cat "$BUILD.configure.log"; exit 1; }
# The engine alone: the unit tests (42 of the 115 files) are scripts/run-tests.sh's to build.
cmake --build "$BUILD" -j"$CORES" --target repose
[ "$BUILD_ONLY" -eq 1 ] && exit 0
# A dry run among the Snakemake arguments: the proof is dry-run too, and nothing is audited.
# Short flags cluster as argparse reads them (-np, -pn): letters up to the first one that takes
# a value (Snakemake 7.21's: C O P R T U c d j q s u w; -cn is -c n, no dry run).
is_dry_run() {
  case $1 in --dry-run | --dryrun) return 0 ;; --*) return 1 ;; -?*) ;; *) return 1 ;; esac
  local letters=${1#-} i c
  for ((i = 0; i < ${#letters}; i++)); do
    c=${letters:i:1}
    case $c in n) return 0 ;; [COPRTUcdjqsuw]) return 1 ;; esac
  done
  return 1
}
DRY=0
for a in "${EXTRA[@]}"; do
  if is_dry_run "$a"; then DRY=1; fi
done
PROOF=()
if [ "$WITH_PROOF" -eq 1 ]; then
  if [ $DRY -eq 1 ]; then
    bash scripts/prove-loop.sh --cores "$CORES" -- -n
  else
    bash scripts/prove-loop.sh --cores "$CORES"
  fi
  PROOF=(synthetic_proof=results/synthetic/proof.json)
fi
[ -z "$PROOF_FILE" ] || PROOF=(synthetic_proof="$PROOF_FILE")
# After a kill -9 (or a lost machine) Snakemake's lock stays and would stop this run with a
# LockException: lifted here when no Snakemake works in this folder any more (a live one's is
# kept, and stops us). --rerun-incomplete then remakes what the killed run left unfinished, and
# each job removes the temporaries a killed run of it left (docs/workflow.md).
if [ $DRY -eq 0 ]; then
  bash scripts/unlock-stale.sh --config variety="$VARIETY" engine="$BUILD/repose" "${PROOF[@]}"
  # How many simulations and about how long, from Snakemake's plan and this machine's ledger.
  /usr/bin/python3 scripts/estimate-cost.py --cores "$CORES" --results "results/$VARIETY" -- \
    --cores "$CORES" --config variety="$VARIETY" engine="$BUILD/repose" "${PROOF[@]}" "${EXTRA[@]}"
fi
# Debian's snakemake, so that its scripts run under /usr/bin/python3 with Debian's packages.
/usr/bin/snakemake --cores "$CORES" --config variety="$VARIETY" engine="$BUILD/repose" "${PROOF[@]}" \
  --rerun-incomplete --show-failed-logs "${EXTRA[@]}"
[ $DRY -eq 0 ] || { echo "reproduce.sh: a dry run: nothing made, nothing audited"; exit 0; }
"$BUILD/repose" audit "results/$VARIETY"
echo "report: results/$VARIETY/report/index.html"
