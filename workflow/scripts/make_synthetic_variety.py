"""Rule synthetic_variety: one synthetic case's variety folder (its answer: write_synthetic_answer).

measured.csv: for each container and replicate run, the observables of config
synthetic.observables with Gaussian measurement noise of sd synthetic.noise[observable] added
(an angle of repose read by protractor scatters by about 1 deg, Table 2). The noise is drawn
from a generator seeded by the case's name, so the data are reproducible. The folder holds the
base variety's files with the name changed and a description that says only that the data are
synthetic; the effect, its strength and the true mu_s, mu_r are in the answer file alone, and
this script is not told them."""
import csv
import hashlib
import json
import os
import random
import shutil
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.provenance import Job, atomic_output, remove_stale_temporaries, write_json  # noqa: E402

job = Job(snakemake)
p = snakemake.params
case = p.case
out_dir = os.path.dirname(snakemake.output.measured)
rng = random.Random(int.from_bytes(hashlib.sha256(case.encode()).digest()[:8], "big"))

rows = []
for point, path in zip(p.runs, snakemake.input.measurements):
    if f"/{point['run_id']}/" not in path:
        sys.exit(f"synthetic: run {point['run_id']} and file {path} disagree")
    with open(path) as f:
        obs = json.load(f)["observables"]
    for name in p.observables[point["container"]]:
        if name not in obs:
            sys.exit(f"synthetic: {path} has no observable '{name}' (config synthetic.observables)")
        value = obs[name]["value"] + rng.gauss(0.0, float(p.noise[name]))
        rows.append([point["container"], name, point["replicate"], repr(value), obs[name]["unit"]])

base = p.base_variety_dir
os.makedirs(out_dir, exist_ok=True)
# The copied files are side files, not outputs: Job() cleaned only the outputs' temporaries.
remove_stale_temporaries([os.path.join(out_dir, n) for n in sorted(os.listdir(base))], job.log)
for name in sorted(os.listdir(base)):
    src = os.path.join(base, name)
    if name in ("measured.csv", "variety.json") or not os.path.isfile(src):
        continue
    with atomic_output(os.path.join(out_dir, name), "wb") as f, open(src, "rb") as g:
        shutil.copyfileobj(g, f)
with open(os.path.join(base, "variety.json")) as f:
    variety = json.load(f)
variety["name"] = case
variety["description"] = (f"Synthetic measured data for testing the closing-the-loop stage, made "
                          f"by the workflow (rule synthetic_variety) from the model of variety "
                          f"'{os.path.basename(base)}'.")
variety["measured"] = "measured.csv"
write_json(os.path.join(out_dir, "variety.json"), variety)
with atomic_output(snakemake.output.measured) as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["container", "observable", "replicate", "value", "unit"])
    w.writerows(sorted(rows, key=lambda r: (r[0], r[1], r[2])))
job.log(f"case {case}: {len(rows)} measured values from {len(p.runs)} runs")
job.finish(side_files=[os.path.join(out_dir, n) for n in sorted(os.listdir(out_dir))
                       if n != "measured.csv" and not n.endswith(".manifest.json")
                       and not n.startswith(".")])
