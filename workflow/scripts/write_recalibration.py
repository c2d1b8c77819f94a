"""Checkpoint recalibrate, round k: move the model and lay out the runs that check it. The
decision is recalibration.recalibrate's (its docstring says how a round steps, is damped, held
or stopped); this script reads its inputs, asks the engine which strengths it accepts, and
writes recalibration.json and the round's design.csv."""
import csv
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.effect_strengths import strength_ranges, switches  # noqa: E402
from repose_workflow.loop_points import LOOP_FIELDS  # noqa: E402
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402
from repose_workflow.recalibration import recalibrate  # noqa: E402


def load(path):
    with open(path) as f:
        return json.load(f)


job = Job(snakemake)
p, i = snakemake.params, snakemake.input
k = int(snakemake.wildcards.round)
# discrepancies[j]: of the runs of round j (0: the verification at the root); the last one is
# of round k - 1's runs, and its decision gives this round's step.
discrepancies = [load(path) for path in i.discrepancies]
rec, points = recalibrate(
    k, load(i.root), discrepancies, [load(path) for path in i.recalibrations],  # rounds 1 .. k - 1
    strength_range=lambda name: strength_ranges(i.engine, [name], p.limits, "recalibrate")[name],
    is_switch=lambda name: bool(switches(i.engine, [name])),
    variety=p.variety, containers=p.containers, replicates=p.replicates)
write_json(snakemake.output.recalibration, rec)
with atomic_output(snakemake.output.design) as f:
    w = csv.DictWriter(f, fieldnames=LOOP_FIELDS, lineterminator="\n")
    w.writeheader()
    w.writerows(points)
how = rec["stopped"] or (f"{rec['damped']['why']}: half the step" if rec["damped"] else "moved")
if rec["held"]:
    how += "; held in the design box at " + ", ".join(
        f"{h['parameter']} = {h['value']:.4g}" for h in rec["held"])
job.log(f"round {k}: {how}; {discrepancies[-1]['decision']['verdict']}; {len(points)} runs")
job.finish()
