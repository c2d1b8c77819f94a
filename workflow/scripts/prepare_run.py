"""Rule prepare: `repose prepare` assembles the full run file of one design or verify point."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from provenance import Job  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
cmd = [p.engine, "prepare", "--variety", p.variety_dir, "--container", i.container_config,
       "--materials", i.materials, "--engine", i.engine_defaults,
       "--static-friction", repr(p.static_friction), "--rolling-friction", repr(p.rolling_friction),
       "--seed", str(p.seed), "--out", snakemake.output.run]
for e in p.effects:
    cmd += ["--effect", e]
for s in p.set:
    cmd += ["--set", s]
job.log.run(cmd)  # repose prepare writes its output atomically
job.finish(seed=p.seed)
