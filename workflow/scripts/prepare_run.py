"""Rule prepare: `repose prepare` assembles the full run file of one run. A refinement run's
point is read from its round's plan (grid point j) or solution (the bounded calibration); an
after-run's point and effects from its recalibration round's design.csv."""
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402
from repose_workflow.loop_points import design_row  # noqa: E402
from repose_workflow.refine_points import parse_run_id  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
mu_s, mu_r = p.static_friction, p.rolling_friction
effects = list(p.effects)
run_id = snakemake.wildcards.run_id
if snakemake.wildcards.stage == "after":
    row = design_row(i.point_source, run_id)
    if row is None:
        sys.exit(f"prepare: {i.point_source} has no run {run_id}: its round added nothing")
    if row["seed"] != p.seed:
        sys.exit(f"prepare: {i.point_source}: run {run_id} has seed {row['seed']}, the workflow "
                 f"gives it {p.seed}: the table was made by another workflow")
    mu_s, mu_r = row["static_friction"], row["rolling_friction"]
    effects = [e for e in row["effects"].split(";") if e]
    job.log(f"point ({mu_s!r}, {mu_r!r}), effects {effects} from {i.point_source}")
elif mu_s is None:
    _, kind, j, _ = parse_run_id(run_id)
    with open(i.point_source) as f:
        source = json.load(f)
    if kind == "g":
        mu_s, mu_r = source["grid"][j - 1]
    else:
        mu_s, mu_r = source["calibration"]["x1"], source["calibration"]["x2"]
    job.log(f"point ({mu_s!r}, {mu_r!r}) from {i.point_source}")
cmd = [snakemake.input.engine, "prepare", "--variety", p.variety_dir, "--container", i.container_config,
       "--materials", i.materials, "--engine", i.engine_defaults,
       "--static-friction", repr(float(mu_s)), "--rolling-friction", repr(float(mu_r)),
       "--seed", str(p.seed), "--out", snakemake.output.run]
for e in effects:
    cmd += ["--effect", e]
for s in p.set:
    cmd += ["--set", s]
job.log.run(cmd)  # repose prepare writes its output atomically
job.finish(seed=p.seed)
