"""Rule round_runs: the runs of one recalibration round, wide, in the form `repose discrepancy`
reads a verification (container, replicate, seed, one column per observable; a blank cell:
the observable does not exist for that run, or `repose measure --partial` left it out), and
unmeasured.json: every observable a run left out, with the reason its measurement gave. A
round with one that the variety measured is not judged (run_discrepancy.py)."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import made_as_designed  # noqa: E402
from repose_workflow.loop_points import read_points  # noqa: E402
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402

job = Job(snakemake)
rows, unmeasured = [], []
for point, path in zip(read_points(snakemake.input.design), snakemake.input.measurements):
    if f"/{point['run_id']}/" not in path:
        sys.exit(f"round_runs: run {point['run_id']} and file {path} disagree")
    made_as_designed(point, path, "round_runs")
    with open(path) as f:
        measurement = json.load(f)
    rows.append((point, {k: v["value"] for k, v in measurement["observables"].items()}))
    for u in measurement.get("unmeasured", []):
        unmeasured.append({"run_id": point["run_id"], "container": point["container"],
                           "replicate": int(point["replicate"]), "field": u["field"],
                           "observables": u["observables"], "reason": u["reason"]})
names = sorted({k for _, obs in rows for k in obs})
with atomic_output(snakemake.output.table) as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["container", "replicate", "seed"] + names)
    for q, obs in rows:
        w.writerow([q["container"], q["replicate"], q["seed"]]
                   + [repr(obs[k]) if k in obs else "" for k in names])
write_json(snakemake.output.unmeasured, {"round": int(snakemake.wildcards.round),
                                         "unmeasured": unmeasured})
job.log(f"round {snakemake.wildcards.round}: {len(rows)} runs, observables {', '.join(names)}")
for u in unmeasured:
    job.log(f"not measured: {u['run_id']} {u['field']} ({', '.join(u['observables'])}): "
            f"{u['reason']}")
job.finish()
