"""Rule loop_tables: the verification runs at the loop's root (verify.csv) and the common-seed
sensitivity runs with their base rows (sensitivity.csv), wide, as `repose discrepancy` reads
them (docs/discrepancy.md). A blank cell: the observable does not exist for that run."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import made_as_designed  # noqa: E402
from repose_workflow.loop_points import read_points  # noqa: E402
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
i = snakemake.input
pairs = snakemake.params.pairs


short = []  # probes measured with --partial that left something out


def observables(path):
    with open(path) as f:
        m = json.load(f)
    for u in m.get("unmeasured", []):
        short.append(f"{path}: {u['field']} ({', '.join(u['observables'])} left blank): "
                     f"{u['reason']}")
    return {k: v["value"] for k, v in m["observables"].items()}


def rows_of(points, files):
    out = []
    for point, path in zip(points, files):
        if f"/{point['run_id']}/" not in path:
            sys.exit(f"loop_tables: run {point['run_id']} and file {path} disagree")
        made_as_designed(point, path, "loop_tables")
        out.append((point, observables(path)))
    return out


with open(i.root) as f:
    root = json.load(f)
group = root["label"]
verify = root["verification_runs"]
verify_rows = rows_of(verify, i.verify_measurements)
loop_rows = rows_of(read_points(i.loop_design), i.loop_measurements)
names = sorted({k for _, obs in verify_rows + loop_rows for k in obs})


def write(path, head, rows):
    with atomic_output(path) as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(head + names)
        for lead, obs in rows:
            w.writerow(lead + [repr(obs[k]) if k in obs else "" for k in names])


write(snakemake.output.verify, ["container", "replicate", "seed"],
      [([q["container"], q["replicate"], q["seed"]], obs) for q, obs in verify_rows])
sens = [(["base", 0, q["container"], q["replicate"], q["seed"]], obs)
        for q, obs in verify_rows if q["replicate"] <= pairs] if loop_rows else []
sens += [([q["parameter"], q["delta"], q["container"], q["replicate"], q["seed"]], obs)
         for q, obs in loop_rows]
write(snakemake.output.sensitivity, ["parameter", "delta", "container", "replicate", "seed"], sens)
job.log(f"{group}: {len(verify_rows)} verification runs, {len(loop_rows)} sensitivity "
        f"runs, observables {', '.join(names)}")
for line in short:
    job.log(f"not measured: {line}")
job.finish()
