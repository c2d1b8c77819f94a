"""Checkpoint loop_design: the point the loop works at, and its sensitivity runs.

The point is the calibration the model ends with (calibration.json): the last refinement
round's bounded calibration, or, when no refinement was needed, the paper's root as chosen there
(the admissible root group inside the design box whose verification is closest to the measured
means). Its verification runs are the base runs the loop reads, and the sensitivity runs share
their seeds (common random numbers). The surfaces the loop's mu_s, mu_r sensitivities come from
are those fitted where the point was found: the design's, or the last round's local window.

Sensitivity runs are only worth making when the data can reject the calibrated model: when the
measured data hold more (container, observable) pairs than there are calibration parameters, or,
with only the two calibrated angles, when the bounded calibration did not verify and a bound of
the admissible region holds it, or it was rejected at an interior point where the surfaces'
gradients are parallel (then the two angles have a degree of freedom left: docs/analysis.md). Otherwise the calibration absorbs every residual and `repose discrepancy`
says "untestable" without them."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.design_points import verify_points  # noqa: E402
from repose_workflow.loop_points import LOOP_FIELDS, sensitivity_points  # noqa: E402
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402
from repose_workflow.refine_points import verification_points  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
with open(i.calibration) as f:
    calibration = json.load(f)
with open(i.roots) as f:
    roots = json.load(f)
with open(i.measured) as f:
    measured_pairs = sorted({(r["container"], r["observable"]) for r in csv.DictReader(f)
                             if r["container"] in p.containers})
final = calibration["final"]
x = [float(final["x1"]), float(final["x2"])]
if calibration["rounds"]:
    k = calibration["rounds"][-1]["round"]
    runs = verification_points(p.variety, k, x, p.containers, p.replicates)
    stage, group, label = "refine", k, f"refine{k}"
    window = calibration["rounds"][-1]["window"]
    inside = True  # the window is where its surfaces were fitted
    kind = "refined calibration"
    surfaces = f"refine/round{k}/runs.csv"
else:
    group = calibration["start"].get("group")
    if group is None:
        sys.exit(f"loop_design: {i.calibration} has no verified point: there is no calibrated "
                 "model to check")
    runs = [q for q in verify_points(p.variety, roots, p.containers, p.replicates)
            if q["root_group"] == group]
    stage, label = "verify", f"root{group}"
    window = p.design_box
    inside = roots["roots"][group - 1]["inside_design_box"]
    kind = roots["roots"][group - 1].get("kind", "root")
    surfaces = "runs.csv"
test = final.get("test") or {}
held = [name for name, side, own in zip(["static_friction", "rolling_friction"],
                                        test.get("at_bound", ["none", "none"]),
                                        test.get("bound_admissible", [False, False]))
        if side != "none" and own]
# With both parameters free, an inexact bounded minimum lies where the two surfaces' gradients
# are parallel (the calibration test's one degree of freedom): the two angles fix one combination
# of mu_s, mu_r and leave the other to the surfaces' noise. The loop then holds the parameter the
# angles determine least (the larger standard error for the window's width) at its calibrated
# value, so that the residual keeps the degree of freedom the calibration was rejected on.
parallel = (not held and bool(test) and not test["exact"] and test.get("rejected")
            and test.get("free_parameters") == 2 and test.get("dof") == 1)
held_why = "a bound of the admissible region holds it" if held else ""
if parallel and len(measured_pairs) == len(p.steps) and not final["verified"]:
    se = final.get("standard_errors") or [None, None]
    widths = [window[1] - window[0], window[3] - window[2]]
    if all(isinstance(v, (int, float)) for v in se):
        k_held = max(range(2), key=lambda k: se[k] / widths[k])
        held = [["static_friction", "rolling_friction"][k_held]]
        held_why = (f"the two angles fix one combination of mu_s, mu_r (parallel gradients, "
                    f"chi^2 {test['chi_square']:.3g} on 1 dof); {held[0]}, the one they determine "
                    f"least (standard error {se[k_held]:.3g} for a window {widths[k_held]:.3g} "
                    f"wide), is held at its calibrated value")
two_angles_reject = (len(measured_pairs) == len(p.steps) and not final["verified"]
                     and bool(test) and not test["exact"] and bool(held))
testable = len(measured_pairs) > len(p.steps) or two_angles_reject
root = {"group": group, "label": label, "stage": stage, "x1": x[0], "x2": x[1], "kind": kind,
        "inside_design_box": inside, "box": window, "surfaces_table": surfaces,
        "held": held if testable else [], "held_why": held_why if testable else "",
        "verification_runs": [{k2: q[k2] for k2 in ("run_id", "stage", "container", "replicate",
                                                   "seed")} for q in runs],
        "measured_pairs": [list(pair) for pair in measured_pairs],
        "calibration_parameters": len(p.steps), "testable": testable,
        "calibration_outcome": calibration["outcome"]}
# With calibration sensitivities from the surfaces, only the candidates need runs.
steps = p.steps if p.calibration_sensitivity == "runs" else {}
root["calibration_sensitivity"] = p.calibration_sensitivity
seeds = {(q["container"], q["replicate"]): q["seed"] for q in runs}
points = sensitivity_points(p.variety, root, p.containers, p.pairs, steps, p.candidates,
                            seeds=seeds) if testable else []
if testable:
    root["why_no_sensitivities"] = ""
elif len(measured_pairs) == len(p.steps) and final["verified"]:
    root["why_no_sensitivities"] = (
        f"the measured data hold {len(measured_pairs)} (container, observable) pairs, as many as "
        f"the {len(p.steps)} calibration parameters, and the calibration verified: every "
        "residual is absorbed by the calibration")
else:
    root["why_no_sensitivities"] = (
        f"the measured data hold {len(measured_pairs)} (container, observable) pairs, no more than "
        f"the {len(p.steps)} calibration parameters, and no bound of the admissible region holds "
        "the calibration: every residual is absorbed by it")
write_json(snakemake.output.root, root)
with atomic_output(snakemake.output.design) as f:
    w = csv.DictWriter(f, fieldnames=LOOP_FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
job.log(f"{label} ({root['x1']:.4f}, {root['x2']:.4f}); testable {testable}, held {held}; "
        f"{len(points)} sensitivity runs")
job.finish()
