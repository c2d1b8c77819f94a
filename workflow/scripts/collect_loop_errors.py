"""Rule loop_errors: for every measured (container, observable), the error of the model before
the loop (verification runs at its root) and after it (the runs of the last recalibration round
kept, with the added effect; when not even round 1's runs fit better than the verification, the
repair is rejected and the model after is the model before), with uncertainties; and the
summary the report and the tests read, with every round's chi^2 and held-out error.

error = simulated mean - measured mean, u = sqrt(s_sim^2/n_sim + s_meas^2/n_meas).
The held-out observables are those the calibration did not use (all but analysis.response);
their error is summarised as the RMS over them of error / measured sd, so that observables of
different units weigh alike and the scale is the measurement's own scatter."""
import csv
import json
import math
import statistics
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402
from repose_workflow.recalibration_chain import anchors, last_kept, runs_chi_square  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input

measured = {}
with open(i.measured) as f:
    for r in csv.DictReader(f):
        if r["container"] in p.containers:
            measured.setdefault((r["container"], r["observable"]), []).append(float(r["value"]))
units = {}
with open(i.measured) as f:
    for r in csv.DictReader(f):
        units[(r["container"], r["observable"])] = r["unit"]


def runs_table(path):
    out = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            for k, v in r.items():
                if k not in ("container", "replicate", "seed") and v != "":
                    out.setdefault((r["container"], k), []).append(float(v))
    return out


before = runs_table(i.verify)
round_tables = [runs_table(path) for path in i.round_runs]
with open(i.rounds_allowed) as f:
    rounds_allowed = json.load(f)["rounds"]
recalibrations = []
for path in i.recalibrations:
    with open(path) as f:
        recalibrations.append(json.load(f))
# chi2[0]: the verification at the root; chi2[k]: round k's runs. Round k is kept when its runs
# fit better than those of the last kept model (Gauss-Newton with the step accepted only when
# the objective falls, a rejected one retried at half its length); the model after the loop is
# the last one kept.
chi2, gate, not_judged = [], None, []
for path in i.discrepancies:
    with open(path) as f:
        d = json.load(f)
    chi2.append(runs_chi_square(d))  # +inf: runs not all measured, not judged
    not_judged.append(None if d.get("judged", True) else
                      {"why": d["decision"]["verdict"], "unmeasured": d["unmeasured"]})
    gate = d["chi_square"]["after_refit"] if gate is None else gate  # the root's test decided
chain = anchors(chi2[:len(round_tables) + 1])
kept = last_kept(chi2[:len(round_tables) + 1])
final = kept
rejected = bool(round_tables) and kept is None
after = round_tables[kept - 1] if kept else before


def stats(values):
    n = len(values)
    mean = statistics.fmean(values) if n else float("nan")
    sd = statistics.stdev(values) if n > 1 else float("nan")
    return n, mean, sd


def nan_to_none(x):
    return None if isinstance(x, float) and not math.isfinite(x) else x


def error_columns(label, table, key, mn, mm, ms):
    n, mean, sd = stats(table.get(key, []))
    err = mean - mm
    u = math.sqrt(sd * sd / n + ms * ms / mn) if n > 1 and mn > 1 else float("nan")
    return {f"{label}_n": n, f"{label}_mean": mean, f"{label}_sd": sd,
            f"{label}_error": err, f"{label}_error_u": u,
            f"{label}_normalised": err / ms if ms > 0 else float("nan")}


def error_rows(after_table):
    rows = []
    for key in sorted(measured):
        mn, mm, ms = stats(measured[key])
        row = {"container": key[0], "observable": key[1], "unit": units[key],
               "role": "calibrated" if key[1] == p.response else "held-out",
               "measured_n": mn, "measured_mean": mm, "measured_sd": ms}
        row.update(error_columns("before", before, key, mn, mm, ms))
        row.update(error_columns("after", after_table, key, mn, mm, ms))
        rows.append(row)
    return rows


rows = error_rows(after)

cols = list(rows[0].keys()) if rows else ["container", "observable"]
with atomic_output(snakemake.output.table) as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)


def rms(label, role, table_rows=None):
    z = [r[f"{label}_normalised"] for r in (table_rows or rows) if r["role"] == role
         and math.isfinite(r[f"{label}_normalised"])]
    return math.sqrt(statistics.fmean([v * v for v in z])) if z else float("nan")


rec = recalibrations[kept - 1] if kept else recalibrations[0]
outcome, verdict, added = rec["outcome"], rec["verdict"], rec["added"]
if rejected:
    outcome, added = "repair rejected", None
    unmeasurable = any(not_judged[1:len(round_tables) + 1])
    verdict += (f" Repair rejected: the runs with '{rec['chosen']}' added fit the measured data "
                + ("no better than the model without it, or could not all be measured"
                   if unmeasurable else "no better than the model without it") + " (chi2 "
                + ", ".join(f"{c:.3g}" if math.isfinite(c) else "not measured"
                            for c in chi2[1:len(round_tables) + 1])
                + f" against {chi2[0]:.3g}); the model is left unchanged.")
summary = {"outcome": outcome, "verdict": verdict, "chosen": rec["chosen"],
           "added": added, "clamped": rec["clamped"], "root": rec["root"],
           "held_out": [f"{r['container']}/{r['observable']}" for r in rows if r["role"] == "held-out"],
           "final_round": final, "kept_round": kept, "chi_square_at_root": chi2[0],
           "chi_square_after_refit": gate, "rounds_allowed": rounds_allowed, "rounds": []}
for r, table in zip(recalibrations, round_tables + [None]):
    k = r["round"]
    entry = {"round": k, "start": r["start"], "added": r["added"],
             "clamped": r["clamped"], "stopped": r["stopped"], "residual_here": r["residual_here"],
             "damped": r.get("damped"), "held": r.get("held", []),
             "chi_square_of_runs": nan_to_none(chi2[k]) if table is not None else None,
             "not_judged": not_judged[k] if table is not None else None,
             "kept": table is not None and chain[k - 1][1]}
    # A round not judged has no held-out error either: over the cells measured it would not be
    # the error of the same observables as the others'.
    if table is not None and r["added"] and not not_judged[k]:
        entry["held_out_rms_normalised_error"] = nan_to_none(rms("after", "held-out",
                                                                 error_rows(table)))
    summary["rounds"].append(entry)
for role in ("held-out", "calibrated"):
    b = rms("before", role)
    a = rms("after", role) if added else b
    summary[role.replace("-", "_") + "_rms_normalised_error"] = {
        "before": nan_to_none(b), "after": nan_to_none(a),
        "ratio": nan_to_none(a / b) if b and math.isfinite(b) and b > 0 else None}
write_json(snakemake.output.summary, summary)
h = summary["held_out_rms_normalised_error"]
job.log(f"{outcome}; held-out RMS error / measured sd: before {h['before']}, after {h['after']}")
job.finish()
