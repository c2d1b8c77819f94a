"""Rule loop_rounds: how many recalibration rounds the loop may take (loop.rounds), as a file.

Rule loop_errors reads it so that raising loop.rounds on a finished results folder reruns the
summary, and the summary's inputs then ask for the new round. As a param of loop_errors it would
not: Snakemake 7 does not compare the params of a job whose input waits on a checkpoint."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, write_json  # noqa: E402

job = Job(snakemake)
write_json(snakemake.output.rounds, {"rounds": snakemake.params.rounds})
job.log(f"the loop may take {snakemake.params.rounds} recalibration rounds")
job.finish()
