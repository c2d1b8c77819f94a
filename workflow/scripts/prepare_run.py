"""Rule prepare: `repose prepare` assembles the full run file of one run. A refinement run's
point is read from its round's plan (grid point j) or solution (the bounded calibration)."""
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job  # noqa: E402
from repose_workflow.refine_points import parse_run_id  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
mu_s, mu_r = p.static_friction, p.rolling_friction
if mu_s is None and snakemake.wildcards.stage == "after":
    sys.exit(f"prepare: after run {snakemake.wildcards.run_id}: its round's table has no such run "
             "(the round added nothing)")
if mu_s is None:
    _, kind, j, _ = parse_run_id(snakemake.wildcards.run_id)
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
for e in p.effects:
    cmd += ["--effect", e]
for s in p.set:
    cmd += ["--set", s]
job.log.run(cmd)  # repose prepare writes its output atomically
job.finish(seed=p.seed)
