"""Rule solve: `repose solve`, the root groups of both surfaces at the measured means."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
p = snakemake.params
cmd = [snakemake.input.engine, "solve"]
for name, fit in zip(p.containers, snakemake.input.fits):
    cmd += ["--fit", f"{name}={fit}"]
cmd += ["--measured", snakemake.input.measured, "--observable", p.observable,
        "--admissible-x1-max", repr(p.admissible_x1_max),
        "--design-box", ",".join(repr(v) for v in p.design_box), "--out", snakemake.output.roots]
job.log.run(cmd)
job.finish()
