"""Rule refine_solve: `repose solve` on round k's local surfaces, its bounded calibration held
inside the round's window (and the admissible region)."""
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
p = snakemake.params
with open(snakemake.input.plan) as f:
    window = ",".join(repr(float(v)) for v in json.load(f)["window"])
cmd = [snakemake.input.engine, "solve"]
for name, fit in zip(p.containers, snakemake.input.fits):
    cmd += ["--fit", f"{name}={fit}"]
cmd += ["--measured", snakemake.input.measured, "--observable", p.observable,
        "--admissible-x1-max", repr(p.admissible_x1_max), "--design-box", window,
        "--window", window, "--alpha", repr(p.alpha), "--draws", str(p.draws),
        "--out", snakemake.output.solution]
job.log.run(cmd)
job.finish()
