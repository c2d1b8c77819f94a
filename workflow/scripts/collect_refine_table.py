"""Rule refine_table: one row per run inside round k's window (the tidy table `repose fit`
reads, docs/analysis.md), from every run made so far. A run's point is read from its own run
file (the corn-corn interaction), not from a design table, so a run counts where it was made."""
import csv
import json
import os
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

KEYS = ["run_id", "container", "static_friction", "rolling_friction", "replicate", "seed"]

job = Job(snakemake)
with open(snakemake.input.plan) as f:
    plan = json.load(f)
if plan["status"] != "refine":
    sys.exit(f"{snakemake.input.plan}: round {plan['round']} is not a refinement round")
x1lo, x1hi, x2lo, x2hi = plan["window"]


def inside(lo, x, hi):
    slack = 1e-9 * max(1.0, abs(hi - lo))
    return lo - slack <= x <= hi + slack


rows, units = [], {}
for path in snakemake.input.measurements:
    folder = os.path.dirname(path)
    with open(os.path.join(folder, "run.json")) as f:
        run = json.load(f)
    own = [r for r in run["interactions"] if r["pair"][0] == r["pair"][1]]
    if len(own) != 1:
        sys.exit(f"{folder}/run.json: field 'interactions': expected one kernel-kernel pair")
    mu_s, mu_r = own[0]["static_friction"], own[0]["rolling_friction"]
    if not (inside(x1lo, mu_s, x1hi) and inside(x2lo, mu_r, x2hi)):
        continue
    with open(path) as f:
        observables = json.load(f)["observables"]
    run_id = os.path.basename(folder)
    container = next(c for c in sorted(snakemake.config["design"]["containers"], key=len,
                                       reverse=True) if run_id.startswith(f"{c}-"))
    row = {"run_id": run_id, "container": container, "static_friction": mu_s,
           "rolling_friction": mu_r, "replicate": run_id.rsplit("-", 1)[1], "seed": run["seed"]}
    for name, o in observables.items():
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
job.log(f"round {plan['round']}: {len(rows)} of {len(snakemake.input.measurements)} runs inside "
        f"the window {plan['window']}")
job.finish(extra={"units": units})
