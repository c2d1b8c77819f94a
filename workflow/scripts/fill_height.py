"""Rule fill_height: pour the variety's counted fill at its volume scales and compare the fill
height with its target. A uniform volume scale changes the height a counted fill reaches in
proportion (the packing fraction stays), so the scales that would reach the target are the
present ones times target / measured."""
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
with open(os.path.join(p.variety_dir, "variety.json")) as f:
    variety = json.load(f)
fc = variety.get("fill_calibration")
scales = {k: v for k, v in variety.get("volume_scale", {}).items()
          if isinstance(v, (int, float)) and not isinstance(v, bool)}
SEED, MU_S, MU_R = 1, 0.3, 0.05  # the fill is recorded before the heap forms: friction barely matters

checks = os.path.dirname(snakemake.output.fill)
# A job killed with SIGKILL cannot remove its scratch folder; Snakemake gives this output to one
# job at a time, so any scratch folder found now is a dead job's.
for name in sorted(os.listdir(checks)):
    if name.startswith("fill-") and os.path.isdir(os.path.join(checks, name)):
        shutil.rmtree(os.path.join(checks, name))
        job.log(f"removed {name}, left by an earlier job that did not finish")
with tempfile.TemporaryDirectory(prefix="fill-", dir=checks) as tmp:
    run = os.path.join(tmp, "run.json")
    cmd = [i.engine, "prepare", "--variety", p.variety_dir, "--container", i.container_config,
           "--materials", i.materials, "--engine", i.engine_defaults,
           "--static-friction", str(MU_S), "--rolling-friction", str(MU_R),
           "--seed", str(SEED), "--out", run]
    for s in p.set:
        cmd += ["--set", s]
    job.log.run(cmd)
    job.log.run([i.engine, "simulate", run, "--out", tmp, "--threads", "1"])
    measurement = os.path.join(tmp, "measurement.json")
    # --partial: the run stops before a heap forms, so only the fill observables are measured.
    job.log.run([i.engine, "measure", os.path.join(tmp, "result.h5"), "--config",
                 i.container_config, "--partial", "--out", measurement])
    with open(measurement) as f:
        observables = {k: o["value"] for k, o in json.load(f)["observables"].items()}
    with open(run) as f:
        count = sum(ins["count"] for ins in json.load(f)["insertions"])

height = observables.get("fill_height")
if height is None:
    sys.exit(f"fill_height: the fill of {p.variety_dir} could not be measured (see the log)")
out = {
    "container": os.path.splitext(os.path.basename(i.container_config))[0],
    "count": count,
    "seed": SEED,
    "fill_height_m": height,
    "bulk_density_kg_m3": observables.get("bulk_density"),
    "volume_scale": scales,
}
if fc:
    ratio = fc["target_height_m"] / height
    out.update({
        "target_height_m": fc["target_height_m"],
        "target_over_measured": ratio,
        "tolerance": p.tolerance,
        "within_tolerance": abs(ratio - 1) <= p.tolerance,
        # Templates without a scale are at 1.0.
        "volume_scale_for_target": {t: (scales.get(t, 1.0)) * ratio
                                    for t in sorted(set(scales) | {e["template"] for e in
                                                                   variety["mix"]["entries"]})},
    })
    verdict = ("within" if out["within_tolerance"] else "OUTSIDE") + f" {p.tolerance:.0%}"
    job.log(f"fill {height * 1e3:.1f} mm, target {fc['target_height_m'] * 1e3:.1f} mm: {verdict}")
    if not out["within_tolerance"]:
        job.log("redo the fill-height calibration: volume_scale_for_target in " + snakemake.output.fill)
else:
    out["note"] = ("variety.json has no fill_calibration (container, count, target_height_m): the "
                   "fill height is reported, not checked")
with atomic_output(snakemake.output.fill) as f:
    json.dump(out, f, indent=1)
    f.write("\n")
job.finish(seed=SEED)
