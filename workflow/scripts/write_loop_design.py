"""Checkpoint loop_design: the root the loop works at, and its sensitivity runs.

The root is the admissible root group whose verification is closest to the measured means,
by sum of (error / uncertainty)^2 over the containers (verification.csv), among the groups
inside the design box where there are any (`repose solve` adds the closest admissible point
there when no root is): the mu_s, mu_r sensitivities are the surfaces' gradients, and outside
the box those are extrapolations. Sensitivity runs are
only worth making when the measured data hold more (container, observable) pairs than there
are calibration parameters: otherwise the calibration absorbs every residual, the test has no
degrees of freedom, and `repose discrepancy` says "untestable" without them."""
import csv
import json
import math
import sys

sys.path.insert(0, snakemake.scriptdir)
from loop_points import LOOP_FIELDS, sensitivity_points  # noqa: E402
from provenance import Job, atomic_output, write_json  # noqa: E402

job = Job(snakemake)
p = snakemake.params
with open(snakemake.input.verification) as f:
    summary = list(csv.DictReader(f))
with open(snakemake.input.roots) as f:
    roots = json.load(f)["roots"]
with open(snakemake.input.measured) as f:
    measured_pairs = sorted({(r["container"], r["observable"]) for r in csv.DictReader(f)
                             if r["container"] in p.containers})


def badness(group):
    total = 0.0
    for r in summary:
        if int(r["root_group"]) != group:
            continue
        err, u = float(r["error"]), float(r["error_uncertainty"])
        total += (err / u) ** 2 if u > 0 and math.isfinite(u) else err * err
    return total


groups = sorted({int(r["root_group"]) for r in summary})
if not groups:
    sys.exit(f"loop_design: {snakemake.input.verification} has no admissible root group: "
             "there is no calibrated model to check")
scores = {g: badness(g) for g in groups}
inside = [g for g in groups if roots[g - 1]["inside_design_box"]]
best = min(inside or groups, key=lambda g: (scores[g], g))
root = {"group": best, "x1": float(roots[best - 1]["x1"]), "x2": float(roots[best - 1]["x2"]),
        "kind": roots[best - 1].get("kind", "root"),
        "inside_design_box": roots[best - 1]["inside_design_box"],
        "verification_chi_square": scores,
        "measured_pairs": [list(k) for k in measured_pairs],
        "calibration_parameters": len(p.steps)}
testable = len(measured_pairs) > len(p.steps)
root["testable"] = testable
# With calibration sensitivities from the design's surfaces, only the candidates need runs.
steps = p.steps if p.calibration_sensitivity == "runs" else {}
root["calibration_sensitivity"] = p.calibration_sensitivity
points = sensitivity_points(p.variety, root, p.containers, p.pairs, steps, p.candidates) \
    if testable else []
root["why_no_sensitivities"] = "" if testable else (
    f"the measured data hold {len(measured_pairs)} (container, observable) pairs, no more than "
    f"the {len(p.steps)} calibration parameters: every residual is absorbed by the calibration")
write_json(snakemake.output.root, root)
with atomic_output(snakemake.output.design) as f:
    w = csv.DictWriter(f, fieldnames=LOOP_FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
job.log(f"root group {best} ({root['x1']:.4f}, {root['x2']:.4f}) of {groups}; "
        f"{len(points)} sensitivity runs")
job.finish()
