"""Rule figure_loop: the error of every measured observable before and after the loop, in units
of the measurement's own scatter (error / measured sd), with its uncertainty; calibrated
observables left, held-out ones right."""
import csv
import json
import math
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import MAX_WIDTH_IN, SMALL, plt, save  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
with open(snakemake.input.table) as f:
    rows = list(csv.DictReader(f))
with open(snakemake.input.summary) as f:
    summary = json.load(f)
rows.sort(key=lambda r: (r["role"] != "calibrated", r["container"], r["observable"]))
names = [f"{r['container'].replace('_', ' ')}\n{r['observable'].replace('_', ' ')}" for r in rows]
# An inch an observable up to the report's width; past it the labels turn to fit.
want = 1.0 * len(rows) + 1.5
fig, ax = plt.subplots(figsize=(min(MAX_WIDTH_IN, max(5, want)), 3.8))
x = list(range(len(rows)))
added = summary["added"] is not None
for k, (label, colour, shift) in enumerate((("before", "0.55", -0.2), ("after", "tab:red", 0.2))):
    if label == "after" and not added:
        continue
    z, e = [], []
    for r in rows:
        sd = float(r["measured_sd"])
        z.append(float(r[f"{label}_error"]) / sd if sd > 0 else math.nan)
        e.append(float(r[f"{label}_error_u"]) / sd if sd > 0 else math.nan)
    ax.bar([v + (shift if added else 0) for v in x], z, width=0.4 if added else 0.6, yerr=e,
           color=colour, capsize=2, label=label + (" the loop" if label == "before" else
                                                  f": + {summary['added']['effect']}"))
ax.axhline(0, color="k", lw=0.8)
n_cal = sum(r["role"] == "calibrated" for r in rows)
if 0 < n_cal < len(rows):
    ax.axvline(n_cal - 0.5, color="k", lw=0.6, ls=":")
    ax.text(n_cal - 0.45, ax.get_ylim()[1], " held out", va="top", fontsize=SMALL)
ax.set_xticks(x)
ax.set_xticklabels(names, fontsize=SMALL, **({"rotation": 35, "ha": "right"} if want > MAX_WIDTH_IN else {}))
ax.set_ylabel("(simulated − measured) / measured sd")
ax.set_title(f"closing the loop: {summary['outcome']}")
ax.legend(fontsize=SMALL)
save(fig, snakemake.output.figure)
job.finish()
