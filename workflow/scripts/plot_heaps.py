"""Rule figure_heaps: the final heap of one run per container, drawn at true scale from result.h5
(every sphere as a disc of its radius): a side view along y, nearer spheres drawn over farther
ones and shaded by depth, and a top view shaded by height. The runs are replicate 1 of the
design point that Figs. 13-17 hold fixed (figures.fixed_static_friction, fixed_rolling_friction),
so the picture shows what the slice method measured there."""
import sys

import h5py
import numpy as np
from matplotlib.collections import EllipseCollection

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import label, plt, save  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
p = snakemake.params
MM = 1e3


def discs(ax, centres, radii, shade, cmap):
    """Circles of the spheres' true radii in data units (mm), drawn in the given order."""
    d = 2 * radii * MM
    ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=centres * MM,
                                        offset_transform=ax.transData, array=shade, cmap=cmap,
                                        edgecolors="k", linewidths=0.1))


fig, axes = plt.subplots(len(p.runs), 2, figsize=(9, 3.2 * len(p.runs)), squeeze=False,
                         gridspec_kw={"width_ratios": [1.6, 1]})
for row, (run, path) in zip(axes, zip(p.runs, snakemake.input.results)):
    with h5py.File(path, "r") as h:
        x = h["final/sphere_position"][:]
        r = h["final/sphere_radius"][:]
        t_end = float(h["final"].attrs["time"])
    if len(r) == 0:
        sys.exit(f"{path}: /final holds no sphere to draw")
    side, top = row
    far_first = np.argsort(-x[:, 1])            # the viewer stands at -y
    discs(side, x[far_first][:, [0, 2]], r[far_first], x[far_first, 1] * MM, "viridis_r")
    low_first = np.argsort(x[:, 2])
    discs(top, x[low_first][:, [0, 1]], r[low_first], x[low_first, 2] * MM, "magma")
    pad = 2 * r.max()
    for ax, (i, j) in ((side, (0, 2)), (top, (0, 1))):
        ax.set_xlim((x[:, i].min() - pad) * MM, (x[:, i].max() + pad) * MM)
        ax.set_ylim((min(x[:, j].min() - pad, 0 if j == 2 else x[:, j].min() - pad)) * MM,
                    (x[:, j].max() + pad) * MM)
        ax.set_aspect("equal")
        ax.set_xlabel("x, mm")
    side.set_ylabel("z (height), mm")
    top.set_ylabel("y, mm")
    side.set_title(f"{label(run['container'])}: μs = {run['static_friction']:g}, "
                   f"μr = {run['rolling_friction']:g}, replicate {run['replicate']} "
                   f"(t = {t_end:.2f} s), side view", fontsize=9)
    top.set_title(f"top view, {len(r)} spheres", fontsize=9)
fig.suptitle("Final heaps at true scale (spheres at their radii; side view shaded by depth, "
             "top view by height)", fontsize=10)
save(fig, snakemake.output.figure)
job.finish()
