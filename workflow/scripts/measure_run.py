"""Rule measure: `repose measure` with the container's measure block (slice angle etc.); a loop
probe with --partial (docs/measurement.md)."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
job.log.run([snakemake.input.engine, "measure", snakemake.input.result, "--config",
             snakemake.input.container_config, "--out", snakemake.output.measurement]
            + (["--partial"] if snakemake.params.partial else []))
job.finish()
