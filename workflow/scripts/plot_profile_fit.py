"""Rule figure_profile: one run's measured surface profiles (slice envelopes) with the fitted
flank lines over the part of each profile the fit used."""
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import plt, save  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
m = json.load(open(snakemake.input.measurement))
AVERAGED = {"cone": "cone (azimuth-averaged)", "width": "width-averaged"}
flanks = m["flanks"] + ([dict(m["averaged"], name=AVERAGED.get(m["averaged"]["name"], "averaged"))]
                        if "averaged" in m else [])
# Two panels a row at the report's width, each at true scale (equal axes, the angle as seen)
# and only as tall as its profile; the fit's numbers in the panel title, at the body text's size.
cols = min(2, len(flanks))
rows = -(-len(flanks) // cols)


def spans(f):
    u = [1000 * q[0] for q in f["profile"]]
    z = [1000 * q[1] for q in f["profile"]]
    lo = min(0.0, min(z))
    return max(u) - min(u), (max(z) + 0.25 * (max(z) - lo) + 2) - (lo - 2)


# A row's height: its panels' width (9 in less the labels, over the columns) at the tallest
# true-scale aspect among them, plus title and axis labels; no gap between rows to spare.
heights = []
for k in range(rows):
    row = [spans(f) for f in flanks[k * cols:(k + 1) * cols]]
    heights.append((9 - 1.2) / cols * max(h / w for w, h in row if w > 0) + 1.0)
fig, axes = plt.subplots(rows, cols, figsize=(9, sum(heights) + 0.4), squeeze=False,
                         gridspec_kw={"height_ratios": heights})
for ax in axes.flat[len(flanks):]:
    ax.set_visible(False)
for ax, f in zip(axes.flat, flanks):
    u = [1000 * q[0] for q in f["profile"]]
    z = [1000 * q[1] for q in f["profile"]]
    ax.step(u, z, where="mid", color="0.4", lw=1, label="profile")
    title = f"flank {f['name']}"
    if f.get("fitted"):
        u0, u1 = f["fit_u_range"]
        ax.plot([1000 * u0, 1000 * u1], [1000 * (f["intercept"] + f["slope"] * x) for x in (u0, u1)],
                "r-", lw=2, label="fitted flank")
        title += (f": {f['angle']:.2f}° (R² {f['r2']:.2f}, height band "
                  f"{f['fit_band'][0]:.2f}–{f['fit_band'][1]:.2f})")
    else:
        title += ": not fitted"
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("position along the profile, mm")
    ax.set_ylabel("height, mm")
    ax.set_aspect("equal", adjustable="box")
    lo, hi = min(z), max(z)
    ax.set_ylim(min(0.0, lo) - 2, hi + 0.25 * (hi - min(0.0, lo)) + 2)
# Below the panels, where it covers no profile.
fig.legend(*axes.flat[0].get_legend_handles_labels(), loc="upper center", bbox_to_anchor=(0.5, 0.0),
           ncol=2, frameon=False)
fig.suptitle(f"{snakemake.params.run_id}: measured profiles and fitted flanks", fontsize=10)
save(fig, snakemake.output.figure)
job.finish()
