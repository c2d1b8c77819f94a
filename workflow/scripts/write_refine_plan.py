"""Checkpoint refine_plan: whether refinement round k is needed and, if so, its window and grid
(refine_points.py says how). Round 1 starts from the paper's root as the loop would choose it;
round k from round k - 1's bounded calibration and its verification."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402
from repose_workflow.refine_points import (REFINE_FIELDS, grid_points, next_plan, paper_start,  # noqa: E402
                           verification_state)

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
k = int(snakemake.wildcards.round)
tolerance = p.settings["tolerance_u"]
with open(i.verification) as f:
    rows = list(csv.DictReader(f))


def close(a, b):
    return all(abs(x - y) <= 1e-9 * (1 + abs(x)) for x, y in zip(a, b))


if k == 1:
    with open(i.roots) as f:
        roots = json.load(f)
    calibration = roots["calibration"]
    start = paper_start(roots["roots"], rows, tolerance)
    if start is None:
        # No admissible root group was verified: start from the bounded calibration unverified.
        x = [calibration["x1"], calibration["x2"]]
        state = {"x": x, "verified": False, "worst_z": None,
                 "why": "no admissible root group to verify"}
    else:
        x = [start["x1"], start["x2"]]
        # Refined whenever the paper's method needs it, even where the runs happen to verify a
        # root outside the design box: its surfaces there are extrapolations.
        state = {"x": x, "verified": start["why"] is None, "worst_z": start["worst_z"],
                 "why": start["why"], "group": start["group"], "kind": start["kind"]}
    same = close(x, [calibration["x1"], calibration["x2"]])
    state.update(rejected=same and calibration["rejected"],
                 held_by_window=same and calibration["held_by_window"], half_width=None,
                 source="the paper's method (roots.json, verification.csv)")
else:
    with open(i.previous) as f:
        previous = json.load(f)
    with open(i.solution) as f:
        calibration = json.load(f)["calibration"]
    verified = verification_state(rows, tolerance)
    state = {"x": [calibration["x1"], calibration["x2"]], "verified": verified["verified"],
             "worst_z": verified["worst_z"], "rejected": calibration["rejected"],
             "held_by_window": calibration["held_by_window"],
             "half_width": previous["half_width"], "source": f"round {k - 1}",
             "why": f"round {k - 1}'s point misses a measured mean by "
                    f"{verified['worst_z']:.2f} combined uncertainties"}

settings = dict(p.settings, rounds=k - 1 if p.past_last_round else k)
plan = next_plan(k, state, settings, p.design_box, p.admissible_x1_max)
points = (grid_points(p.variety, k, plan["grid"], p.containers, settings["replicates"])
          if plan["status"] == "refine" else [])
write_json(snakemake.output.plan, plan)
with atomic_output(snakemake.output.design) as f:
    w = csv.DictWriter(f, fieldnames=REFINE_FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
job.log(f"round {k}: {plan['status']} ({plan['reason']}); {len(points)} grid runs")
job.finish()
