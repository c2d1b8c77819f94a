"""Rule simulate: `repose simulate`, its progress in the job's log; manifests for result.h5."""
import json
import os
import re
import sys

sys.path.insert(0, snakemake.scriptdir)
from provenance import Job  # noqa: E402

job = Job(snakemake)
out_dir = os.path.dirname(snakemake.output.result)
# A job killed mid-run (a session's end, Ctrl-C) leaves the engine's temporary .NAME.tmp.PID
# (engine/src/io/atomic_file.cpp) beside its outputs, which repose audit reports as TEMPORARY.
# Snakemake gives this folder's outputs to this job alone, so any such file found now is stale
# (Job() has removed those of the declared outputs already; this also covers snapshots.xdmf).
for name in sorted(os.listdir(out_dir)):
    if re.fullmatch(r"\..+\.tmp\.[0-9]+", name):
        os.remove(os.path.join(out_dir, name))
        job.log(f"removed {name}, left by an earlier job that did not finish")
job.log.run([snakemake.input.engine, "simulate", snakemake.input.run, "--out", out_dir,
             "--threads", str(snakemake.threads)])
with open(snakemake.input.run) as f:
    seed = json.load(f).get("seed")
# The thread count sets the order in which forces are summed (docs/engine.md): a run is bit for
# bit reproducible only at the same count, so its manifest records it. It is not a param: runs
# made at another count are samples of the same model, and changing it re-runs nothing.
job.finish(seed=seed, extra={"threads": snakemake.threads},
           side_files=[os.path.join(out_dir, "snapshots.xdmf")])
