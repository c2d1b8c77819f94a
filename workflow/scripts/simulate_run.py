"""Rule simulate: `repose simulate`, its progress in the job's log; manifests for result.h5."""
import json
import os
import re
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402
from repose_workflow import run_history  # noqa: E402

job = Job(snakemake)
out_dir = os.path.dirname(snakemake.output.result)
# A job killed mid-run (a session's end, Ctrl-C) leaves the engine's temporary .NAME.tmp.PID
# (engine/common/src/io/atomic_file.cpp) beside its outputs, which repose audit reports as TEMPORARY.
# Snakemake gives this folder's outputs to this job alone, so any such file found now is stale
# (Job() has removed those of the declared outputs already; this also covers snapshots.xdmf).
for name in sorted(os.listdir(out_dir)):
    if re.fullmatch(r"\..+\.tmp\.[0-9]+", name):
        os.remove(os.path.join(out_dir, name))
        job.log(f"removed {name}, left by an earlier job that did not finish")
with open(snakemake.input.run) as f:
    run = json.load(f)
seed = run.get("seed")
cmd = [snakemake.input.engine, "simulate", snakemake.input.run, "--out", out_dir,
       "--threads", str(snakemake.threads)]
# The progress line counts against the time such runs usually stop at, from this results
# folder's ledger when it has one. The ledger is read, not declared as an input: it changes
# no result, and a simulation waiting for the ledger of simulations would be a cycle.
ledger = run_history.find_ledger(out_dir)
usual_end = run_history.usual_end_time(ledger, run.get("source", {}).get("container_name"))
if usual_end is not None:
    cmd += ["--expect-end", f"{usual_end:.3f}"]
    job.log(f"runs of this container usually stop at t = {usual_end:.3f} s ({ledger})")
job.log.run(cmd)
# The thread count sets the order in which forces are summed (docs/engine.md): a run is bit for
# bit reproducible only at the same count, so its manifest records it. It is not a param: runs
# made at another count are samples of the same model, and changing it re-runs nothing.
job.finish(seed=seed, extra={"threads": snakemake.threads},
           side_files=[os.path.join(out_dir, "snapshots.xdmf"), os.path.join(out_dir, "final.xdmf")])
