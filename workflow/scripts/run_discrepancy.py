"""Rules discrepancy and round_discrepancy: `repose discrepancy` on the runs at the loop's
current point, with the sensitivities when there are any and the fitted surfaces (for the
error split, and with loop.calibration_sensitivity "surfaces" for the sensitivities to mu_s,
mu_r).

discrepancy: the verification at the root, every candidate. round_discrepancy (round k >= 2):
the runs of round k - 1 at the point it reached, with the chosen effect already on; its
sensitivity rows are the only candidate, so the augmented fit is the next step. That point's
mu_s, mu_r and theta were fitted to these measured data, so its chi^2 as it stands (the rounds'
"within noise" stop) is on n - 3 degrees of freedom (`--fitted 3`).

With loop.step_box "design", every augmented fit is also made with mu_s, mu_r after its step
held inside the design's range (`--step-box`), and the strength in its range
(`--strength-range`, effect_strengths.py; a switch set on, `--switch`): the step the
recalibration takes; with
loop.choice "in_box" the eligible candidate whose fit held there is closest is chosen.

A round's runs that left an observable the variety measured unmeasured (round_runs'
unmeasured.json) are not judged: nothing is run, and the discrepancy.json says why, with
chi_square.at_root null, so the round counts as worse than its anchor (recalibration_chain.py)."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.effect_strengths import range_option, strength_ranges, switches  # noqa: E402
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402


def measured_left_out(measured_path, unmeasured_path):
    """The entries of unmeasured.json that take away an observable the variety measured."""
    with open(measured_path) as f:
        measured = {(r["container"], r["observable"]) for r in csv.DictReader(f)}
    with open(unmeasured_path) as f:
        entries = json.load(f)["unmeasured"]
    return [u for u in entries if any((u["container"], o) in measured for o in u["observables"])]


job = Job(snakemake)
p, i = snakemake.params, snakemake.input
with open(i.root) as f:
    root = json.load(f)
point = (root["x1"], root["x2"])
# Where the loop's surfaces were fitted: the design box, or the last refinement round's window.
box = ",".join(repr(float(v)) for v in root["box"]) if "box" in root else p.box
held = root.get("held", [])
sensitivity = i.sensitivity
if "previous" in i.keys():
    with open(i.previous) as f:
        added = json.load(f)["added"]
    point = (added["static_friction"], added["rolling_friction"])
    with open(i.sensitivity) as f:
        rows = list(csv.reader(f))
    keep = [r for r in rows[1:]
            if r[0] in ("base", "static_friction", "rolling_friction", added["effect"])]
    sensitivity = snakemake.output.sensitivity
    with atomic_output(sensitivity) as f:
        csv.writer(f, lineterminator="\n").writerows([rows[0]] + keep)
    left_out = measured_left_out(i.measured, i.unmeasured)
    if left_out:
        runs = sorted({u["run_id"] for u in left_out})
        why = (f"not judged: {len(runs)} of its runs left a measured observable unmeasured ("
               + "; ".join(f"{u['run_id']} {u['field']}: {u['reason']}" for u in left_out) + ")")
        write_json(snakemake.output.discrepancy, {
            "judged": False, "unmeasured": left_out, "inputs": {"alpha": p.alpha},
            "chi_square": {"at_root": None, "after_refit": None}, "candidates": [],
            "decision": {"outcome": "not judged", "chosen": None, "verdict": why}})
        job.log(why)
        job.finish()
        sys.exit(0)
cmd = [snakemake.input.engine, "discrepancy", "--measured", i.measured, "--verification", i.verify,
       "--root", f"{point[0]!r},{point[1]!r}", "--alpha", repr(p.alpha),
       "--out", snakemake.output.discrepancy]
with open(sensitivity) as f:
    has_runs = len(list(csv.reader(f))) > 1
if "previous" in i.keys():
    # mu_s, mu_r less those held at a bound, and theta: fitted to these data at this point.
    cmd += ["--fitted", str(3 - len(held))]
for name in held:
    cmd += ["--hold", name]
if not root["testable"]:  # the root still absorbed the calibrated observables
    cmd += ["--calibrated", str(root["calibration_parameters"])]
else:
    if has_runs:
        cmd += ["--sensitivity", sensitivity]
    if root["calibration_sensitivity"] == "surfaces":
        steps = p.steps
        cmd += ["--fit-sensitivity", f"{steps['static_friction']!r},{steps['rolling_friction']!r}"]
        # The gate's nonlinear refit is made at the root only: a round's point may lie beyond
        # the design's range, where the surfaces were not fitted.
        if getattr(p, "base_refit", "linear") == "surfaces" and "previous" not in i.keys():
            cmd += ["--base-refit", "surfaces", "--box", box]
    if p.step_box == "design" and (has_runs or root["calibration_sensitivity"] == "surfaces"):
        cmd += ["--step-box", box]
        # Each candidate's strength held where the engine and its limit allow, counted from the
        # strength the runs were made at (a round's: the effect already on).
        with open(sensitivity) as f:
            names = sorted({r[0] for r in list(csv.reader(f))[1:]}
                           - {"base", "static_friction", "rolling_friction"})
        for name, bounds in strength_ranges(snakemake.input.engine, names, p.limits, snakemake.rule).items():
            option = range_option(name, bounds)
            if option:
                cmd += ["--strength-range", option]
                if "previous" in i.keys() and name == added["effect"]:
                    cmd += ["--strength", f"{name}={added['theta']!r}"]
                if name in switches(snakemake.input.engine, [name]):
                    cmd += ["--switch", name]
        # The loop's choice of effect (a round's discrepancy keeps round 1's effect).
        if getattr(p, "choice", "unbounded") == "in_box":
            cmd += ["--choose", "in-box"]
for fit in i.fits:
    with open(fit) as f:
        container = json.load(f)["container"]
    cmd += ["--fit", f"{container}={fit}"]
job.log.run(cmd)
job.finish()
