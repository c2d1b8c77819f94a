"""Rule synthetic_answer: the sealed answer of one synthetic case, outside its variety folder:
what made the data (effect, strength, mu_s, mu_r, replicates, noise, the runs). No calibration
rule reads it; only tests/workflow/test_loop.sh does, to judge the loop."""
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, write_json  # noqa: E402

job = Job(snakemake)
p = snakemake.params
c = p.case
write_json(snakemake.output.answer, {
    "case": c["name"], "effect": c["effect"], "theta": c.get("theta", 0.0),
    "static_friction": c["static_friction"], "rolling_friction": c["rolling_friction"],
    "replicates": c["replicates"], "noise": dict(p.noise), "base_variety": p.base_variety_dir,
    "runs": list(p.runs), "measured": snakemake.input.measured})
job.log(f"case {c['name']}: answer sealed")
job.finish()
