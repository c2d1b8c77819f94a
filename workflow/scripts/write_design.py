"""Rule design: the full factorial with run ids and seeds (design_points.py documents the seed)."""
import csv
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import FIELDS, design_points  # noqa: E402
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
points = design_points(snakemake.params.variety, snakemake.params.design)
with atomic_output(snakemake.output.table) as f:
    w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
job.log(f"{len(points)} runs")
job.finish()
