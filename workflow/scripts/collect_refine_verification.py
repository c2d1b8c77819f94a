"""Rule refine_verification: round k's point simulated in both containers against the measured
means, in the columns of verification.csv (collect_verification.py), root_group = k."""
import csv
import json
import math
import os
import statistics
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output  # noqa: E402
from repose_workflow.refine_points import parse_run_id  # noqa: E402

job = Job(snakemake)
p = snakemake.params
k = int(snakemake.wildcards.round)
with open(snakemake.input.solution) as f:
    calibration = json.load(f)["calibration"]
x1, x2 = calibration["x1"], calibration["x2"]
measured = {}
with open(snakemake.input.measured) as f:
    for r in csv.DictReader(f):
        if r["observable"] == p.response:
            measured.setdefault(r["container"], []).append(float(r["value"]))

runs = []
for path in snakemake.input.measurements:
    folder = os.path.dirname(path)
    run_id = os.path.basename(folder)
    with open(os.path.join(folder, "run.json")) as f:
        run = json.load(f)
    own = [r for r in run["interactions"] if r["pair"][0] == r["pair"][1]][0]
    if (own["static_friction"], own["rolling_friction"]) != (x1, x2):
        sys.exit(f"{folder}/run.json: made at ({own['static_friction']}, "
                 f"{own['rolling_friction']}), but round {k}'s solution is ({x1}, {x2}): a stale "
                 "run; run the workflow again")
    with open(path) as f:
        value = json.load(f)["observables"][p.response]["value"]
    container = next(c for c in sorted(p.containers, key=len, reverse=True)
                     if run_id.startswith(f"{c}-"))
    runs.append({"run_id": run_id, "container": container, "static_friction": x1,
                 "rolling_friction": x2, "replicate": parse_run_id(run_id)[3],
                 "seed": run["seed"], p.response: value})
with atomic_output(snakemake.output.runs) as f:
    cols = ["run_id", "container", "static_friction", "rolling_friction", "replicate", "seed",
            p.response]
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(runs)

cols = ["root_group", "static_friction", "rolling_friction", "container", "n", "simulated_mean",
        "simulated_sd", "simulated_se", "measured_mean", "measured_sd", "measured_n", "error",
        "relative_error_percent", "error_uncertainty"]
summary = []
for c in p.containers:
    vals = [r[p.response] for r in runs if r["container"] == c]
    meas = measured[c]
    n, mean = len(vals), statistics.fmean(vals)
    sd = statistics.stdev(vals) if n > 1 else float("nan")
    mm, ms = statistics.fmean(meas), statistics.stdev(meas)
    err = mean - mm
    u = math.sqrt((sd * sd / n if n > 1 else float("nan")) + ms * ms / len(meas))
    summary.append({"root_group": k, "static_friction": x1, "rolling_friction": x2,
                    "container": c, "n": n, "simulated_mean": mean, "simulated_sd": sd,
                    "simulated_se": sd / math.sqrt(n) if n > 1 else float("nan"),
                    "measured_mean": mm, "measured_sd": ms, "measured_n": len(meas),
                    "error": err, "relative_error_percent": 100 * err / mm,
                    "error_uncertainty": u})
with atomic_output(snakemake.output.summary) as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(summary)
job.log(f"round {k}: {len(runs)} verification runs at ({x1:.4f}, {x2:.4f})")
job.finish()
