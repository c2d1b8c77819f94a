"""Rule discrepancy: `repose discrepancy` on the verification at the loop's root, with the
sensitivities when there are any and the fitted surfaces for the error split."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from provenance import Job  # noqa: E402

job = Job(snakemake)
p, i = snakemake.params, snakemake.input
with open(i.root) as f:
    root = json.load(f)
cmd = [p.engine, "discrepancy", "--measured", i.measured, "--verification", i.verify,
       "--root", f"{root['x1']!r},{root['x2']!r}", "--alpha", repr(p.alpha),
       "--out", snakemake.output.discrepancy]
with open(i.sensitivity) as f:
    if len(list(csv.reader(f))) > 1:
        cmd += ["--sensitivity", i.sensitivity]
    else:  # no sensitivity runs: the root still absorbed the calibrated observables
        cmd += ["--calibrated", str(root["calibration_parameters"])]
for name, fit in zip(p.containers, i.fits):
    cmd += ["--fit", f"{name}={fit}"]
job.log.run(cmd)
job.finish()
