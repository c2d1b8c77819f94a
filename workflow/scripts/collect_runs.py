"""Rule collect_runs: one row per design run (docs/analysis.md's runs.csv), every observable a
column; a container's row leaves the other container's observables empty."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

KEYS = ["run_id", "container", "static_friction", "rolling_friction", "replicate", "seed"]

job = Job(snakemake)
with open(snakemake.input.design) as f:
    design = list(csv.DictReader(f))
if len(design) != len(snakemake.input.measurements):
    sys.exit(f"{snakemake.input.design}: {len(design)} runs but "
             f"{len(snakemake.input.measurements)} measurements")
rows, units = [], {}
for point, path in zip(design, snakemake.input.measurements):
    if f"/{point['run_id']}/" not in path:
        sys.exit(f"design order and measurement {path} disagree at {point['run_id']}")
    with open(path) as f:
        obs = json.load(f)["observables"]
    row = {k: point[k] for k in KEYS}
    for name, o in obs.items():
        row[name] = o["value"]
        units[name] = o["unit"]
    rows.append(row)
first = ["angle"] if "angle" in units else []
columns = KEYS + first + sorted(k for k in units if k not in first)
with atomic_output(snakemake.output.table) as f:
    w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({c: r.get(c, "") for c in columns})
job.log(f"{len(rows)} runs, observables: {', '.join(columns[len(KEYS):])}")
job.finish(extra={"units": units})
