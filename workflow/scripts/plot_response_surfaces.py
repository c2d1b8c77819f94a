"""Rule figure_response_surfaces (paper Fig 18): each container's fitted quadratic surface over the
design box (filled contours) with the run means, the paper's Eq. (6)/(7) as dashed contours and
the root groups of this run."""
import csv
import json
import sys

import numpy as np
from matplotlib import patheffects

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import SMALL, label, plt, save  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402


def surface(b, x1, x2):
    return b[0] + b[1] * x1 + b[2] * x2 + b[3] * x1 * x2 + b[4] * x1 ** 2 + b[5] * x2 ** 2


job = Job(snakemake)
p = snakemake.params
paper = {r["container"]: [float(r[k]) for k in ("b0", "b1_x1", "b2_x2", "b12_x1x2", "b11_x1sq", "b22_x2sq")]
         for r in csv.DictReader(open(snakemake.input.paper_equations))}
roots = json.load(open(snakemake.input.roots))["roots"]
lo1, hi1, lo2, hi2 = p.design_box
X1, X2 = np.meshgrid(np.linspace(lo1, hi1, 80), np.linspace(lo2, hi2, 80))
# The surfaces are drawn over the design box only; the axes reach a little beyond it, so the
# design points on its edges and their labels are not cut by the frame.
pad1, pad2 = 0.04 * (hi1 - lo1), 0.08 * (hi2 - lo2)
HALO = [patheffects.withStroke(linewidth=2.5, foreground="white")]


def note(ax, text, x, y, **kw):
    """A label beside a point, inward from the box's edges, readable on any colour."""
    right, top = x >= hi1 - 1e-9, y >= hi2 - 1e-9
    ax.annotate(text, (x, y), xytext=(-4 if right else 4, -4 if top else 4),
                textcoords="offset points", ha="right" if right else "left",
                va="top" if top else "bottom", fontsize=SMALL, path_effects=HALO, **kw)


fig, axes = plt.subplots(1, len(p.containers), figsize=(9.5, 4.0))
for ax, c, path in zip(axes, p.containers, snakemake.input.fits):
    fit = json.load(open(path))
    b = fit["surface"]["coefficients"]
    cs = ax.contourf(X1, X2, surface(b, X1, X2), levels=14, cmap="viridis")
    fig.colorbar(cs, ax=ax, label=f"fitted {fit['response']}, °")
    if c in paper:
        cl = ax.contour(X1, X2, surface(paper[c], X1, X2), levels=8, colors="w", linestyles="--", linewidths=0.8)
        for t in ax.clabel(cl, fontsize=SMALL, fmt="%.0f"):
            t.set_path_effects([patheffects.withStroke(linewidth=2, foreground="0.25")])
    pts = {}
    for d in fit["data"]:
        pts.setdefault((d["x1"], d["x2"]), []).append(d["y"])
    for (a, bb), ys in pts.items():
        ax.plot(a, bb, "k.", ms=5)
        note(ax, f"{np.mean(ys):.1f}", a, bb)
    ax.add_patch(plt.Rectangle((lo1, lo2), hi1 - lo1, hi2 - lo2, fill=False, lw=0.8, color="k"))
    for g, r in enumerate(roots, 1):
        if lo1 <= r["x1"] <= hi1 and lo2 <= r["x2"] <= hi2:
            ax.plot(r["x1"], r["x2"], "*" if r["admissible"] else "x", color="red", ms=11,
                    mec="white", mew=0.6)
            # Away from where note() puts a design point's mean: above the star on the box's
            # top edge (in the margin), below it elsewhere.
            top = r["x2"] >= hi2 - 1e-9
            ax.annotate(f"root {g}", (r["x1"], r["x2"]), xytext=(7, 3 if top else -7),
                        textcoords="offset points", ha="left", va="bottom" if top else "top",
                        color="red", fontsize=SMALL, fontweight="bold", path_effects=HALO)
    ax.set_xlim(lo1 - pad1, hi1 + pad1)
    ax.set_ylim(lo2 - pad2, hi2 + pad2)
    ax.set_xlabel(label("static_friction"))
    ax.set_ylabel(label("rolling_friction"))
    ax.set_title(f"{label(c)}: R² = {fit['surface']['r_squared']:.3f}\n"
                 "(numbers: run means; dashed: the paper's equation)", fontsize=9)
    ax.grid(False)
save(fig, snakemake.output.figure)
job.finish()
