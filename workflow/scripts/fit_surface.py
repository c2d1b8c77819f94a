"""Rule fit: `repose fit` for one container (quadratic surface, lack of fit, ANOVA)."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
job.log.run([snakemake.input.engine, "fit", "--table", snakemake.input.table, "--container",
             snakemake.wildcards.container_name, "--response", snakemake.params.response,
             "--out", snakemake.output.fit])
job.finish()
