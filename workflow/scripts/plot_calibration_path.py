"""Rule figure_calibration: the calibration's path in (mu_s, mu_r). The measured-angle contours of
both containers from the design's surfaces over the design box (dashed) and from each
refinement round's local surfaces over its window (solid), every round's window and grid, the
point each round reached with its 1-sigma ellipse, and the region friction cannot have (mu_r < 0,
mu_s > the admissible maximum) shaded."""
import json
import sys

import numpy as np

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import SMALL, label, plt, save  # noqa: E402
from repose_workflow.html_tables import outside_design  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

COLOURS = {"acrylic_box": "tab:blue", "aluminium_cylinder": "tab:orange"}


def surface(b, x1, x2):
    return b[0] + b[1] * x1 + b[2] * x2 + b[3] * x1 * x2 + b[4] * x1 ** 2 + b[5] * x2 ** 2


def load(path):
    with open(path) as f:
        return json.load(f)


job = Job(snakemake)
i, p = snakemake.input, snakemake.params
cal = load(i.calibration)
roots = load(i.roots)
targets = {t["container"]: t["mean"] for t in roots["targets"]}
design_fits = {c: load(f) for c, f in zip(p.containers, i.fits)}
lo1, hi1, lo2, hi2 = p.design_box

points = [cal["start"]["x"]] + [r["point"] for r in cal["rounds"]]
xs = [x for x, _ in points] + [lo1, hi1]
ys = [y for _, y in points] + [lo2, hi2]
for r in cal["rounds"]:
    xs += r["window"][:2]
    ys += r["window"][2:]
pad1, pad2 = 0.08 * (max(xs) - min(xs)), 0.08 * (max(ys) - min(ys))
view = [min(xs) - pad1, max(xs) + pad1, min(ys) - pad2, max(ys) + pad2]

fig, ax = plt.subplots(figsize=(6.4, 5.6), layout="constrained")
X1, X2 = np.meshgrid(np.linspace(lo1, hi1, 120), np.linspace(lo2, hi2, 120))
for c, fit in design_fits.items():
    b = fit["surface"]["coefficients"]
    ax.contour(X1, X2, surface(b, X1, X2), levels=[targets[c]], colors=COLOURS.get(c, "k"),
               linestyles="--", linewidths=1.0)
ax.add_patch(plt.Rectangle((lo1, lo2), hi1 - lo1, hi2 - lo2, fill=False, ec="0.4", lw=1.0))
ax.annotate("design box", (hi1, hi2), xytext=(-3, -10), textcoords="offset points",
            fontsize=SMALL, color="0.3", ha="right")
nc = len(p.containers)
round_fits = [list(i.round_fits)[k * nc:(k + 1) * nc] for k in range(len(cal["rounds"]))]
for k, (r, fits) in enumerate(zip(cal["rounds"], round_fits), start=1):
    w = r["window"]
    ax.add_patch(plt.Rectangle((w[0], w[2]), w[1] - w[0], w[3] - w[2], fill=False, ec="0.6",
                               lw=0.8, ls=":"))
    g = np.array(r["grid"])
    ax.plot(g[:, 0], g[:, 1], "s", ms=3, color="0.55", mfc="none")
    W1, W2 = np.meshgrid(np.linspace(w[0], w[1], 60), np.linspace(w[2], w[3], 60))
    for c, path in zip(p.containers, fits):
        b = load(path)["surface"]["coefficients"]
        ax.contour(W1, W2, surface(b, W1, W2), levels=[targets[c]], colors=COLOURS.get(c, "k"),
                   linewidths=1.2 if k == len(cal["rounds"]) else 0.7)
pts = np.array(points)
ax.plot(pts[:, 0], pts[:, 1], "-", color="k", lw=0.8)
ax.plot(pts[0, 0], pts[0, 1], "o", color="k", mfc="white", ms=6, label="start (the paper's method)")
if len(pts) > 1:
    ax.plot(pts[1:-1, 0], pts[1:-1, 1], "o", color="k", ms=4, label="refinement rounds")
final = cal["final"]
# A final point outside the design box lies where only a refinement window's surfaces hold.
off = outside_design(final["x1"], final["x2"], p.design_box, short=True)
ax.plot(final["x1"], final["x2"], "*", color="tab:red", ms=13,
        label=f"final ({cal['outcome']})" + (f", outside the design box ({off})" if off else ""))
cov = final.get("covariance")
if cov:
    vals, vecs = np.linalg.eigh(np.array(cov))
    t = np.linspace(0, 2 * np.pi, 100)
    ell = vecs @ (np.sqrt(np.maximum(vals, 0))[:, None] * np.array([np.cos(t), np.sin(t)]))
    ax.plot(final["x1"] + ell[0], final["x2"] + ell[1], color="tab:red", lw=0.8,
            label="final point's 1σ ellipse")
# Where friction cannot be.
ax.axhspan(view[2], 0, color="0.85", zorder=0)
x1max = p.admissible_x1_max
if view[1] > x1max:
    ax.axvspan(x1max, view[1], color="0.85", zorder=0)
ax.fill([], [], color="0.85", label=f"inadmissible (μs > {x1max:g} or μr < 0)")
for c in p.containers:
    ax.plot([], [], color=COLOURS.get(c, "k"), label=f"{label(c)} = {targets[c]:.2f}°")
ax.plot([], [], color="k", lw=1.2, label="a round's local surface (solid)")
ax.plot([], [], color="k", lw=1.0, ls="--", label="the design's surface (dashed)")
ax.set_xlim(view[0], view[1])
ax.set_ylim(view[2], view[3])
ax.set_xlabel(label("static_friction"))
ax.set_ylabel(label("rolling_friction"))
ax.set_title("Calibration path: where each surface meets its measured angle")
# Below the axes: inside, it would cover the windows and contours it explains.
ax.legend(fontsize=SMALL, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, frameon=False)
save(fig, snakemake.output.figure)
job.finish()
