"""Rule ledger: every simulation of the variety with its parameters, engine, cost and results."""
import csv
import json
import sys

import h5py

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output, sha256_file  # noqa: E402
from repose_workflow.refine_points import verification_points  # noqa: E402

OBSERVABLES = ["angle", "averaged_angle", "cone_angle", "heap_height", "heap_base_radius", "discharged_fraction",
               "fill_height", "bulk_density"]
COLUMNS = (["run_id", "stage", "container", "static_friction", "rolling_friction", "replicate",
            "seed", "root_group", "parameter", "delta", "effects", "engine_version", "git_commit", "stiffness_scale", "time_step",
            "clumps", "steps", "end_time", "stop_reason", "wall_time_s", "start_utc"]
           + OBSERVABLES + ["result_sha256"])


def attr(meta, key):
    v = meta.attrs.get(key)
    return v.decode() if isinstance(v, bytes) else v


job = Job(snakemake)
points = []
i = snakemake.input

def read(table):
    with open(table) as f:
        return list(csv.DictReader(f))


points = read(i.design) + read(i.verify_design)
# Each refinement round: its grid, then its verification at the round's solution.
for k, (design, solution) in enumerate(zip(i.refine_designs, i.refine_solutions), start=1):
    points += read(design)
    with open(solution) as f:
        cal = json.load(f)["calibration"]
    points += verification_points(snakemake.params.variety, k, (cal["x1"], cal["x2"]),
                                  snakemake.params.containers, snakemake.params.replicates)
for table in [i.loop_design] + list(i.after_designs):
    points += read(table)
if not (len(points) == len(i.results) == len(i.measurements)):
    sys.exit(f"ledger: {len(points)} runs in the design tables, {len(i.results)} results")
rows = []
for point, result, measurement in zip(points, i.results, i.measurements):
    if f"/{point['run_id']}/" not in result or f"/{point['run_id']}/" not in measurement:
        sys.exit(f"ledger: run {point['run_id']} and files {result}, {measurement} disagree")
    row = dict(point)
    with h5py.File(result, "r") as h:
        meta = h["meta"]
        for k in ("engine_version", "git_commit", "stiffness_scale", "time_step", "steps",
                  "end_time", "stop_reason", "wall_time_s", "start_utc"):
            row[k] = attr(meta, k)
        row["clumps"] = h["final/position"].shape[0]
    with open(measurement) as f:
        obs = json.load(f)["observables"]
    for k in OBSERVABLES:
        row[k] = obs[k]["value"] if k in obs else ""
    row["result_sha256"] = sha256_file(result)
    rows.append(row)
with atomic_output(snakemake.output.ledger) as f:
    w = csv.DictWriter(f, fieldnames=COLUMNS, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
job.log(f"{len(rows)} simulations")
job.finish()
