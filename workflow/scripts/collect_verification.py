"""Rule collect_verification: simulated angle at each admissible root against the measured mean.

Per root group and container: mean and sample sd of the replicates, the standard error of the
mean, the measured mean and sd, the error (simulated - measured), its relative value, and the
error's standard uncertainty sqrt(s_sim^2/n_sim + s_meas^2/n_meas)."""
import csv
import json
import math
import statistics
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import made_as_designed  # noqa: E402
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
p = snakemake.params
with open(snakemake.input.design) as f:
    design = list(csv.DictReader(f))
with open(snakemake.input.roots) as f:
    roots = json.load(f)["roots"]
measured = {}
with open(snakemake.input.measured) as f:
    for r in csv.DictReader(f):
        if r["observable"] == p.response:
            measured.setdefault(r["container"], []).append(float(r["value"]))

runs = []
for point, path in zip(design, snakemake.input.measurements):
    if f"/{point['run_id']}/" not in path:
        sys.exit(f"verification design and measurement {path} disagree at {point['run_id']}")
    made_as_designed(point, path, "collect_verification")
    with open(path) as f:
        value = json.load(f)["observables"][p.response]["value"]
    runs.append({**point, p.response: value})

run_cols = list(design[0].keys()) + [p.response] if design else ["run_id", p.response]
with atomic_output(snakemake.output.runs) as f:
    w = csv.DictWriter(f, fieldnames=run_cols, lineterminator="\n")
    w.writeheader()
    w.writerows(runs)

cols = ["root_group", "static_friction", "rolling_friction", "container", "n", "simulated_mean",
        "simulated_sd", "simulated_se", "measured_mean", "measured_sd", "measured_n", "error",
        "relative_error_percent", "error_uncertainty"]
summary = []
groups = sorted({int(r["root_group"]) for r in runs})
for g in groups:
    for c in p.containers:
        vals = [r[p.response] for r in runs if int(r["root_group"]) == g and r["container"] == c]
        meas = measured[c]
        n, mean = len(vals), statistics.fmean(vals)
        sd = statistics.stdev(vals) if n > 1 else float("nan")
        mm, ms = statistics.fmean(meas), statistics.stdev(meas)
        err = mean - mm
        u = math.sqrt((sd * sd / n if n > 1 else float("nan")) + ms * ms / len(meas))
        summary.append({
            "root_group": g, "static_friction": roots[g - 1]["x1"], "rolling_friction": roots[g - 1]["x2"],
            "container": c, "n": n, "simulated_mean": mean, "simulated_sd": sd,
            "simulated_se": sd / math.sqrt(n) if n > 1 else float("nan"), "measured_mean": mm,
            "measured_sd": ms, "measured_n": len(meas), "error": err,
            "relative_error_percent": 100 * err / mm, "error_uncertainty": u,
        })
with atomic_output(snakemake.output.summary) as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(summary)
job.log(f"{len(runs)} verification runs, {len(groups)} admissible root groups")
job.finish()
