"""Rule figure_angle_factors (paper Fig 15): repose angle against each factor (mean over the other
factor's levels and the replicates, ± standard error), this run and the paper's Table 4."""
import csv
import statistics
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import SMALL, label, plt, save  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
p = snakemake.params
rows = list(csv.DictReader(open(snakemake.input.runs)))
paper = list(csv.DictReader(open(snakemake.input.paper_table4)))
paper_y = {"acrylic_box": lambda r: float(r["box_deg"]),
           "aluminium_cylinder": lambda r: statistics.fmean(
               float(r[k]) for k in ("cyl_x1_deg", "cyl_x2_deg", "cyl_y1_deg", "cyl_y2_deg"))}
fig, axes = plt.subplots(1, 2, figsize=(9, 3.4))
for ax, factor, tag in zip(axes, ("static_friction", "rolling_friction"), "ab"):
    for k, c in enumerate(p.containers):
        levels = sorted({float(r[factor]) for r in rows if r["container"] == c})
        means, ses = [], []
        for lv in levels:
            v = [float(r[p.response]) for r in rows if r["container"] == c and float(r[factor]) == lv]
            means.append(statistics.fmean(v))
            ses.append(statistics.stdev(v) / len(v) ** 0.5 if len(v) > 1 else 0)
        ax.errorbar(levels, means, yerr=ses, marker="os"[k], capsize=3, label=f"{label(c)} (this run)")
        if c in paper_y:
            pl = sorted({float(r[factor]) for r in paper})
            pm = [statistics.fmean(paper_y[c](r) for r in paper if float(r[factor]) == lv) for lv in pl]
            ax.plot(pl, pm, ls="--", marker="os"[k], mfc="none", color=f"C{k}", label=f"{label(c)} (paper)")
    ax.set_xlabel(label(factor))
    ax.set_ylabel(f"repose angle ({p.response}), °")
    ax.set_title(f"({tag}) {label(factor)}")
# One legend for both panels, below them: inside a panel it covers points and error bars. The
# saved figure's tight box takes it in.
fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
           ncol=2, fontsize=SMALL, frameon=False)
save(fig, snakemake.output.figure)
job.finish()
