"""Rule loop_errors: for every measured (container, observable), the error of the model before
the loop (verification runs at its root) and after it (runs with the added effect), with
uncertainties; and the summary the report and the tests read.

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
from loop_points import read_points  # noqa: E402
from provenance import Job, atomic_output, write_json  # noqa: E402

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
after = {}
for point, path in zip(read_points(i.after_design), i.after_measurements):
    with open(path) as f:
        for k, v in json.load(f)["observables"].items():
            after.setdefault((point["container"], k), []).append(v["value"])


def stats(values):
    n = len(values)
    mean = statistics.fmean(values) if n else float("nan")
    sd = statistics.stdev(values) if n > 1 else float("nan")
    return n, mean, sd


def nan_to_none(x):
    return None if isinstance(x, float) and not math.isfinite(x) else x


rows = []
for key in sorted(measured):
    mn, mm, ms = stats(measured[key])
    row = {"container": key[0], "observable": key[1], "unit": units[key],
           "role": "calibrated" if key[1] == p.response else "held-out",
           "measured_n": mn, "measured_mean": mm, "measured_sd": ms}
    for label, table in (("before", before), ("after", after)):
        n, mean, sd = stats(table.get(key, []))
        err = mean - mm
        u = math.sqrt(sd * sd / n + ms * ms / mn) if n > 1 and mn > 1 else float("nan")
        row.update({f"{label}_n": n, f"{label}_mean": mean, f"{label}_sd": sd,
                    f"{label}_error": err, f"{label}_error_u": u,
                    f"{label}_normalised": err / ms if ms > 0 else float("nan")})
    rows.append(row)

cols = list(rows[0].keys()) if rows else ["container", "observable"]
with atomic_output(snakemake.output.table) as f:
    w = csv.DictWriter(f, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    w.writerows(rows)


def rms(label, role):
    z = [r[f"{label}_normalised"] for r in rows if r["role"] == role
         and math.isfinite(r[f"{label}_normalised"])]
    return math.sqrt(statistics.fmean([v * v for v in z])) if z else float("nan")


with open(i.recalibration) as f:
    rec = json.load(f)
summary = {"outcome": rec["outcome"], "verdict": rec["verdict"], "chosen": rec["chosen"],
           "added": rec["added"], "clamped": rec["clamped"], "root": rec["root"],
           "held_out": [f"{r['container']}/{r['observable']}" for r in rows if r["role"] == "held-out"]}
for role in ("held-out", "calibrated"):
    b = rms("before", role)
    a = rms("after", role) if rec["added"] else b
    summary[role.replace("-", "_") + "_rms_normalised_error"] = {
        "before": nan_to_none(b), "after": nan_to_none(a),
        "ratio": nan_to_none(a / b) if b and math.isfinite(b) and b > 0 else None}
write_json(snakemake.output.summary, summary)
h = summary["held_out_rms_normalised_error"]
job.log(f"{rec['outcome']}; held-out RMS error / measured sd: before {h['before']}, after {h['after']}")
job.finish()
