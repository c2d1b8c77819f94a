"""Rule calibration: the calibration the model ends with (docs/analysis.md, "Refinement").

The final point is the last refinement round's bounded calibration with its verification, or,
when no round was needed, the paper's root as the loop chooses it. Its uncertainty is the
bounded fit's linearised covariance (from the measured spread and the surfaces' covariance); a
parameter held at a bound has none. `outcome` is "verified" (every container within
refine.tolerance_u combined uncertainties), "rejected" (a bound of the admissible region holds
the point and the bounded test rejects: no admissible pair reproduces both angles) or
"not verified" (rounds spent).

calibration_verification.csv lists every point verified by direct simulation on the way (the
design's admissible roots, then each round's point), container by container, in the columns of
verification.csv with the stage first and `chosen` = 1 on the final point's rows."""
import csv
import json
import math
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402

job = Job(snakemake)
i, p = snakemake.input, snakemake.params


def load(path):
    with open(path) as f:
        return json.load(f)


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def verification(rows_):
    out = []
    for r in rows_:
        err, u = float(r["error"]), float(r["error_uncertainty"])
        out.append({"container": r["container"], "n": int(r["n"]),
                    "simulated_mean": float(r["simulated_mean"]),
                    "simulated_sd": float(r["simulated_sd"]),
                    "measured_mean": float(r["measured_mean"]),
                    "measured_sd": float(r["measured_sd"]), "measured_n": int(r["measured_n"]),
                    "error": err, "relative_error_percent": float(r["relative_error_percent"]),
                    "error_uncertainty": u,
                    "z": err / u if u > 0 and math.isfinite(u) else None})
    return out


def test_of(calibration):
    keys = ("chi_square", "dof", "free_parameters", "at_bound", "bound_admissible", "exact",
            "held_by_window", "p_chi_square", "p_bootstrap", "draws", "rejected", "verdict",
            "region")
    return {k: calibration[k] for k in keys}


final_plan = load(i.final_plan)
roots = load(i.roots)
rounds = []
for plan_path, solution_path, verification_path in zip(i.plans, i.solutions, i.verifications):
    plan, solution = load(plan_path), load(solution_path)
    cal = solution["calibration"]
    rounds.append({"round": plan["round"], "centre": plan["start"]["x"], "window": plan["window"],
                   "grid": plan["grid"], "why": plan["reason"],
                   "point": [cal["x1"], cal["x2"]], "standard_errors": cal["standard_errors"],
                   "test": test_of(cal), "verification": verification(rows(verification_path))})

start = load(i.plans[0])["start"] if i.plans else final_plan["start"]
if rounds:
    last = rounds[-1]
    final = {"source": f"refinement round {last['round']}", "x1": last["point"][0],
             "x2": last["point"][1], "standard_errors": last["standard_errors"],
             "covariance": load(i.solutions[-1])["calibration"]["covariance"],
             "test": last["test"], "verification": last["verification"]}
else:
    group = start.get("group")
    vrows = [r for r in rows(i.verification) if group is not None and int(r["root_group"]) == group]
    cal = roots["calibration"]
    same = abs(cal["x1"] - start["x"][0]) < 1e-9 and abs(cal["x2"] - start["x"][1]) < 1e-9
    root = roots["roots"][group - 1] if group else None
    final = {"source": "the paper's method", "x1": start["x"][0], "x2": start["x"][1],
             "standard_errors": root["standard_errors"] if root else None,
             "covariance": root["covariance"] if root else None,
             "test": test_of(cal) if same else None, "verification": verification(vrows)}
final["verified"] = bool(final["verification"]) and all(
    v["z"] is not None and abs(v["z"]) <= p.tolerance for v in final["verification"])
doc = {"schema": "repose.calibration/1", "outcome": final_plan["outcome"],
       "reason": final_plan["reason"], "tolerance_u": p.tolerance, "alpha": p.alpha,
       "start": start, "rounds": rounds, "final": final}
# Every verified point, the chosen one marked.
table = []
for r in rows(i.verification):
    chosen = not rounds and start.get("group") is not None and int(r["root_group"]) == start["group"]
    table.append({"stage": "design", **r, "chosen": int(chosen)})
for k, path in enumerate(i.verifications, start=1):
    for r in rows(path):
        table.append({"stage": f"refine round {k}", **r, "chosen": int(k == len(rounds))})
cols = list(dict.fromkeys(k for t in table for k in t)) or ["stage", "root_group", "chosen"]
with atomic_output(snakemake.output.verification) as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(table)
write_json(snakemake.output.calibration, doc)
job.log(f"{doc['outcome']}: ({final['x1']:.4f}, {final['x2']:.4f}) after {len(rounds)} rounds")
job.finish()
