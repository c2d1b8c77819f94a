"""Rule figure_timeseries (paper Figs 13, 14, 16, 17): rotational kinetic energy, or contacts with
the bottom plate, against time, one line per level of one factor with the other held fixed
(replicate 1 of each design point); one panel per container."""
import sys

import h5py

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import SMALL, label, plt, save  # noqa: E402
from repose_workflow.html_tables import display_unit  # noqa: E402
from repose_workflow.provenance import Job  # noqa: E402

job = Job(snakemake)
q, factor_name, p = snakemake.wildcards.quantity, snakemake.wildcards.factor, snakemake.params
fig, axes = plt.subplots(1, len(p.containers), figsize=(9, 3.4), sharey=False, squeeze=False)
series = {}
for c in p.containers:
    for run, path in zip(p.runs, snakemake.input.results):
        if run["container"] != c:
            continue
        with h5py.File(path, "r") as h:
            t = h["timeseries/time"][:]
            if q == "rotational_ke":
                y = h["timeseries/ke_rotational"][:]
            else:
                names = [n.decode() if isinstance(n, bytes) else n for n in h["walls"].attrs["names"]]
                if p.bottom_wall not in names:
                    sys.exit(f"{path}: no wall '{p.bottom_wall}' (walls: {names}); "
                             "set figures.bottom_wall in the config")
                y = h["timeseries/contacts_wall"][:, names.index(p.bottom_wall)]
        series.setdefault(c, []).append((run, t, y))
# Energies in mJ or µJ after their size, not J with four zeros after the point.
factor, unit, _ = display_unit("J", [float(max(y)) for v in series.values() for _, _, y in v]) \
    if q == "rotational_ke" else (1.0, "", 0)
for ax, c in zip(axes[0], p.containers):
    for run, t, y in series.get(c, []):
        ax.plot(t, y * factor, lw=1,
                label=f"{'μs' if factor_name == 'static_friction' else 'μr'} = {run[factor_name]:g}")
    held = "rolling_friction" if factor_name == "static_friction" else "static_friction"
    ax.set_title(f"{label(c)}, {'μr' if held == 'rolling_friction' else 'μs'} = {p.runs[0][held]:g}")
    ax.set_xlabel("time, s")
    ax.set_ylabel(f"rotational kinetic energy, {unit}" if q == "rotational_ke"
                  else f"contacts with the {p.bottom_wall} plate")
    ax.legend(fontsize=SMALL)
fig.suptitle(f"Effect of {label(factor_name)} on "
             f"{'rotational kinetic energy' if q == 'rotational_ke' else 'the contact number'}")
save(fig, snakemake.output.figure)
job.finish()
