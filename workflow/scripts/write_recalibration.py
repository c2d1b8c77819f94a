"""Checkpoint recalibrate: add the effect `repose discrepancy` chose, with the calibration
parameters it refitted alongside, and lay out the runs that check the repaired model.

Nothing chosen (residual within noise, untestable, not identifiable, unexplained): nothing is
added and no runs follow; the report says why. Chosen: the augmented fit's changes, added to the
root: mu_s + d_mu_s, mu_r + d_mu_r, effect theta. A value outside what the engine accepts is
clamped to its bound, and the clamp is recorded: the linear refit is only a step, not a law."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from loop_points import LOOP_FIELDS, after_points  # noqa: E402
from provenance import Job, atomic_output, write_json  # noqa: E402

# Lower bounds of each effect's theta (repose prepare --effect refuses values beyond them).
THETA_MIN = {"size_std": 0.0, "cohesion": 0.0, "wall_static_friction": -0.9,
             "wall_rolling_friction": -0.9, "aspect_scale": -0.4, "stiffness_scale": -3.0}
THETA_MAX = {"size_std": 0.33, "stiffness_scale": 1.0}

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
with open(i.root) as f:
    root = json.load(f)
with open(i.discrepancy) as f:
    d = json.load(f)
decision = d["decision"]
rec = {"outcome": decision["outcome"], "verdict": decision["verdict"], "chosen": decision["chosen"],
       "root": {"group": root["group"], "x1": root["x1"], "x2": root["x2"]}, "added": None,
       "clamped": []}
points = []
if decision["chosen"]:
    cand = next(c for c in d["candidates"] if c["parameter"] == decision["chosen"])
    change = {q["parameter"]: q for q in cand["augmented"]["parameters"]}
    x1 = root["x1"] + change["static_friction"]["change"]
    x2 = root["x2"] + change["rolling_friction"]["change"]
    name = decision["chosen"]
    theta = change[name]["change"]
    if name == "rolling_model_epsd":
        theta = 1.0 if theta >= 0.5 else 0.0  # a switch: on or off
    lo, hi = THETA_MIN.get(name), THETA_MAX.get(name)
    for label, value, bound, clamp in (("static_friction", x1, 0.0, max),
                                       ("rolling_friction", x2, 0.0, max),
                                       (name, theta, lo, max), (name, theta, hi, min)):
        if bound is not None and clamp(value, bound) != value:
            rec["clamped"].append({"parameter": label, "value": value, "bound": bound})
    x1, x2 = max(x1, 0.0), max(x2, 0.0)
    theta = max(theta, lo) if lo is not None else theta
    theta = min(theta, hi) if hi is not None else theta
    rec["added"] = {"effect": name, "theta": theta, "theta_se": change[name]["change_se"],
                    "static_friction": x1, "static_friction_se": change["static_friction"]["change_se"],
                    "rolling_friction": x2, "rolling_friction_se": change["rolling_friction"]["change_se"]}
    points = after_points(p.variety, {"group": root["group"], "x1": x1, "x2": x2,
                                      "effects": f"{name}={theta!r}"}, p.containers, p.replicates)
write_json(snakemake.output.recalibration, rec)
with atomic_output(snakemake.output.design) as f:
    w = csv.DictWriter(f, fieldnames=LOOP_FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
job.log(f"{decision['outcome']}: {decision['verdict']}; {len(points)} runs after recalibration")
job.finish()
