#!/usr/bin/env bash
# Nothing is stuck after kill -9: the smoke workflow is killed (the whole process group, as a
# machine's end or the OOM killer would) while the engine runs a simulation, while a Python rule
# draws a figure, and at a random moment; each time
# the documented resume (scripts/unlock-stale.sh with the run's arguments, then the same
# command) completes, and `repose audit` then passes with no temporary left and no hand work.
source "$(dirname "$0")/lib.sh"
AUDIT=${REPOSE_AUDIT:-$REPO/build/repose}
[ -s "$R/runs.csv" ] || { fail "kill drill" "needs the smoke results (test_smoke_pipeline.sh)"; finish; }
ARGS=(--profile workflow/profiles/smoke --configfile config/smoke.yaml "$WORK/test.yaml")

# Starts the workflow in its own process group, waits until `pattern` matches a process (or
# `delay` seconds pass, for a random kill) and kills the group with SIGKILL. Prints what it hit.
start_and_kill() {
  local pattern=$1 delay=${2:-}
  setsid "$SNAKEMAKE" "${ARGS[@]}" "${EXTRA[@]}" > "$LOG" 2>&1 &
  local leader=$! hit=""
  for _ in $(seq 600); do
    if [ -n "$pattern" ] && pgrep -f -- "$pattern" > /dev/null; then hit="$pattern"; sleep 0.5; break; fi
    if [ -n "$delay" ] && [ "$(ps -o etimes= -p "$leader" | tr -d ' ' | grep . || echo 0)" -ge "$delay" ]; then
      hit="after ${delay} s: $(pgrep -af -- 'repose simulate|scripts/tmp|\.py' | grep -v pgrep | head -1 | cut -c1-80)"
      break
    fi
    kill -0 "$leader" 2>/dev/null || break
    sleep 0.2
  done
  kill -9 -- "-$leader" 2>/dev/null
  wait "$leader" 2>/dev/null
  echo "$hit"
}
unlock() { SNAKEMAKE=$SNAKEMAKE bash scripts/unlock-stale.sh "${ARGS[@]}" >> "$LOG" 2>&1; }
# The documented resume after kill -9, then the audit.
resume_and_audit() {
  local name=$1
  if ! unlock; then
    fail "$name" "unlock-stale.sh failed: $(tail -3 "$LOG")"; return
  fi
  if ! "$SNAKEMAKE" "${ARGS[@]}" "${EXTRA[@]}" >> "$LOG" 2>&1; then
    fail "$name" "the resume failed: $(grep -m3 -iE 'error|exception' "$LOG")"; return
  fi
  local out rc
  out=$("$AUDIT" audit "$R" 2>&1); rc=$?
  if [ $rc -ne 0 ] || grep -q "^TEMPORARY" <<<"$out"; then
    fail "$name" "audit after the resume: rc=$rc $(grep -m3 -vE '^audit ' <<<"$out")"
  else
    pass "$name: resumed with unlock-stale.sh and the same command; $(tail -1 <<<"$out")"
  fi
}

# Each drill asks for a little work (--forcerun): the fill-height check (one simulation) and the
# heap figure (a Python rule, which only the report reads), so that the resume is short. The
# resume is the same command again, as documented: the plain command would not do after a
# killed --forcerun, since Snakemake deleted the forced job's outputs when it started it and
# does not remake a missing intermediate file (heaps.png) while what was made from it (the
# report) is up to date.
# 1. Inside the engine: the fill's simulation is running when the group dies.
LOG=$WORK/kill-drill-engine.log
EXTRA=(--forcerun fill_height)
hit=$(start_and_kill "repose simulate .*/checks/fill-")
[ -n "$hit" ] || fail "kill in the engine" "the fill-height simulation was not seen running"
resume_and_audit "kill -9 inside the engine"

# 2. Inside a Python rule: the heap figure is being drawn (matplotlib, a few seconds).
LOG=$WORK/kill-drill-python.log
EXTRA=(--forcerun figure_heaps)
hit=$(start_and_kill "plot_heaps")
[ -n "$hit" ] || fail "kill in a Python rule" "figure_heaps was not seen running"
resume_and_audit "kill -9 inside a Python rule"

# 3. At a random moment of a run that makes both again.
LOG=$WORK/kill-drill-random.log
EXTRA=(--forcerun fill_height figure_heaps)
delay=$((2 + RANDOM % 14))
hit=$(start_and_kill "" "$delay")
echo "(random kill $hit)"
resume_and_audit "kill -9 at a random moment ($delay s)"
finish
