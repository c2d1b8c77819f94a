"""Rule figure_verification (paper Figs 11, 12): angle at each admissible root group, replicates and
mean ± sd, against the measured mean ± sd; the paper's verification angles where it has them."""
import csv
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import SMALL, label, plt, save  # noqa: E402
from repose_workflow.html_tables import outside_design  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
c, resp = snakemake.wildcards.container_name, snakemake.params.response
box = snakemake.params.get("design_box")  # [lo1, hi1, lo2, hi2]
rows = [r for r in csv.DictReader(open(snakemake.input.summary)) if r["container"] == c]
runs = [r for r in csv.DictReader(open(snakemake.input.runs)) if r["container"] == c]
meas = [float(r["value"]) for r in csv.DictReader(open(snakemake.input.measured))
        if r["container"] == c and r["observable"] == resp]
paper = [r for r in csv.DictReader(open(snakemake.input.paper)) if r["container"] == c]

fig, ax = plt.subplots(figsize=(5.5, 3.6))
mm = sum(meas) / len(meas)
sd = (sum((v - mm) ** 2 for v in meas) / (len(meas) - 1)) ** 0.5
ax.axhspan(mm - sd, mm + sd, color="tab:green", alpha=0.15, label=f"measured {mm:.2f} ± {sd:.2f}°")
ax.axhline(mm, color="tab:green")
names = []
marked = False
for i, r in enumerate(rows):
    g = r["root_group"]
    vals = [float(x[resp]) for x in runs if x["root_group"] == g]
    where = outside_design(r["static_friction"], r["rolling_friction"], box) if box else ""
    ax.plot([i] * len(vals), vals, "o", color="0.6", ms=4, label="replicates" if i == 0 else None)
    # A root outside the design box is where the surfaces are extrapolated: hollow, hatched.
    ax.errorbar(i, float(r["simulated_mean"]), yerr=float(r["simulated_sd"] or "nan"), fmt="s",
                color="tab:blue", mfc="white" if where else "tab:blue", capsize=4,
                label="this run, mean ± sd" if i == 0 else None)
    if where:
        ax.axvspan(i - 0.4, i + 0.4, color="tab:orange", alpha=0.12, hatch="//", lw=0,
                   label=None if marked else "outside the design box (extrapolated)")
        marked = True
    names.append(f"group {g}\nμs={float(r['static_friction']):.3f}\nμr={float(r['rolling_friction']):.3f}"
                 + ("\noutside design" if where else ""))
for j, r in enumerate(paper):
    ax.plot(len(rows) + j, float(r["angle_deg"]), "D", color="tab:red",
            label="paper's verification" if j == 0 else None)
    names.append(f"paper group {r['group']}\nμs={r['static_friction']}\nμr={r['rolling_friction']}")
if not rows:
    ax.text(0.5, 0.5, "no admissible root group in this run", transform=ax.transAxes, ha="center")
ax.set_xticks(range(len(names)), names, fontsize=SMALL)
ax.set_xlim(-0.6, max(len(names), 1) - 0.4)
ax.set_ylabel(f"repose angle ({resp}), °")
ax.set_title(f"Verification, {label(c)}")
ax.legend(fontsize=SMALL, loc="best")
save(fig, snakemake.output.figure)
job.finish()
