"""Matplotlib setup shared by the figure scripts: headless backend, one style, atomic save, and a
check that every figure is legible at the size the report shows it."""
import os
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.text import Text  # noqa: E402

from .provenance import atomic_tmp_path  # noqa: E402

DPI = 110
# The report shows a figure at its natural size (one PNG pixel a CSS pixel) in a column of
# report/style.css's body width, 1100 px less its padding: a wider figure is scaled down and
# its text with it.
REPORT_WIDTH_PX = 1068
# The smallest text a figure may have: 8 pt at 110 dpi is 12 px on the page, against the
# report's 12.5 px table text; legends, annotations and crowded tick labels use SMALL.
SMALL = 8
MIN_PT = SMALL
# The widest figure that fits the report's column, in inches, for scripts that size by data.
MAX_WIDTH_IN = 9.5

# Constrained layout everywhere: a right panel's axis label or colour bar never lands on the
# left panel, a suptitle never on the panel titles.
plt.rcParams.update({"figure.dpi": DPI, "savefig.dpi": DPI, "font.size": 9,
                     "legend.fontsize": SMALL, "axes.grid": True, "grid.alpha": 0.3,
                     "savefig.bbox": "tight", "figure.constrained_layout.use": True})

LABEL = {"acrylic_box": "acrylic (organic glass) box", "aluminium_cylinder": "aluminium cylinder",
         "static_friction": "static friction μs", "rolling_friction": "rolling friction μr"}


def label(key):
    return LABEL.get(key, key.replace("_", " "))


def _shown(t):
    if not t.get_visible() or not t.get_text().strip():
        return False
    return t.axes is None or t.axes.get_visible()


def legibility_problems(fig, width_px=None):
    """What would make ``fig`` hard to read in the report: text below MIN_PT, or a width
    (``width_px``, the saved PNG's; else the figure's own) over REPORT_WIDTH_PX, which the page
    scales down. An empty list when there is nothing."""
    out = []
    small = sorted({(round(t.get_fontsize(), 1), t.get_text().strip()[:40])
                    for t in fig.findobj(Text) if _shown(t) and t.get_fontsize() < MIN_PT - 1e-9})
    for size, text in small[:5]:
        out.append(f"text {text!r} at {size:g} pt (the least is {MIN_PT} pt, "
                   f"{MIN_PT * DPI / 72:.0f} px)")
    if len(small) > 5:
        out.append(f"... and {len(small) - 5} more texts below {MIN_PT} pt")
    width = width_px if width_px is not None else fig.get_size_inches()[0] * fig.dpi
    if width > REPORT_WIDTH_PX:
        out.append(f"{width:.0f} px wide: the report's column is {REPORT_WIDTH_PX} px, so the "
                   f"page would scale it (and its text) down to {REPORT_WIDTH_PX / width:.0%}")
    return out


def png_size(path):
    """(width, height) in pixels from a PNG's header."""
    with open(path, "rb") as f:
        head = f.read(24)
    return struct.unpack(">II", head[16:24])


def save(fig, path):
    """Save atomically; warn on stderr (Snakemake shows it with the job) about anything
    legibility_problems finds, rather than lose the job's other results over a figure."""
    tmp = atomic_tmp_path(path)
    fig.savefig(tmp, format="png")
    for problem in legibility_problems(fig, png_size(tmp)[0]):
        print(f"figure {os.path.basename(path)}: {problem}", file=sys.stderr)
    plt.close(fig)
    os.replace(tmp, path)
