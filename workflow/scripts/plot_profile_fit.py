"""Rule figure_profile: one run's measured surface profiles (slice envelopes) with the fitted
flank lines over the part of each profile the fit used."""
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from figure_style import label, plt, save  # noqa: E402
from provenance import Job  # noqa: E402

job = Job(snakemake)
m = json.load(open(snakemake.input.measurement))
AVERAGED = {"cone": "cone (azimuth-averaged)", "width": "width-averaged"}
flanks = m["flanks"] + ([dict(m["averaged"], name=AVERAGED.get(m["averaged"]["name"], "averaged"))]
                        if "averaged" in m else [])
fig, axes = plt.subplots(1, len(flanks), figsize=(3.2 * len(flanks), 3), squeeze=False)
for ax, f in zip(axes[0], flanks):
    u = [1000 * q[0] for q in f["profile"]]
    z = [1000 * q[1] for q in f["profile"]]
    ax.step(u, z, where="mid", color="0.4", lw=1, label="profile")
    if f.get("fitted"):
        u0, u1 = f["fit_u_range"]
        ax.plot([1000 * u0, 1000 * u1], [1000 * (f["intercept"] + f["slope"] * x) for x in (u0, u1)],
                "r-", lw=2, label=f"fit {f['angle']:.2f}° (R² {f['r2']:.2f}, band {f['fit_band'][0]:.2f}–{f['fit_band'][1]:.2f})")
    ax.set_title(f"flank {f['name']}", fontsize=8)
    ax.set_xlabel("position along the profile, mm")
    ax.set_ylabel("height, mm")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(fontsize=6)
fig.suptitle(f"{snakemake.params.run_id}: measured profiles and fitted flanks")
save(fig, snakemake.output.figure)
job.finish()
