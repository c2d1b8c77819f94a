"""Rule check_variety: `repose variety check`; its output is the engine's own summary."""
import os
import subprocess
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
p = snakemake.params
cmd = [snakemake.input.engine, "variety", "check", p.variety_dir, "--materials", snakemake.input.materials]
job.log(" ".join(cmd))
r = subprocess.run(cmd, capture_output=True, text=True)
job.log.f.write(r.stdout + r.stderr)
if r.returncode != 0:
    sys.exit(f"variety {p.variety_dir} is not valid:\n{r.stderr.strip()}")
with atomic_output(snakemake.output.report) as f:
    # Warnings (a volume scale calibrated for another shapes file) belong in the summary too.
    f.write(r.stdout + r.stderr)
job.finish()
