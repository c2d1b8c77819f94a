"""Rule verify_design: the verification runs at every admissible root (seeds: design_points.py)."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import FIELDS, verify_points  # noqa: E402
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
p = snakemake.params
with open(snakemake.input.roots) as f:
    roots = json.load(f)
points = verify_points(p.variety, roots, p.containers, p.replicates)
with atomic_output(snakemake.output.table) as f:
    w = csv.DictWriter(f, fieldnames=FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
n_adm = sum(r["admissible"] for r in roots["roots"])
job.log(f"{len(roots['roots'])} root groups, {n_adm} admissible: {len(points)} verification runs")
job.finish()
