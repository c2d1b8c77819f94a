"""Numbers and tables as HTML for the report's sections: one helper per kind of number (p-values,
quantities in their display unit, fitted equations, points outside the design) and one verdict
colour rule, so that every section and figure says them the same way."""
import html
import math
import re


def fmt(v, digits=2):
    if v is None or v == "":
        return "–"
    try:
        x = float(v)
    except (TypeError, ValueError):
        return html.escape(str(v))
    if x != x:
        return "–"
    return f"{x:.{digits}f}" if abs(x) < 1e5 else f"{x:.3g}"


def table(head, rows, left=1):
    """HTML table; the first ``left`` columns are left-aligned labels."""
    out = ["<table><tr>" + "".join(f"<th{' class=l' if k < left else ''}>{html.escape(h)}</th>"
                                   for k, h in enumerate(head)) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(f"<td{' class=l' if k < left else ''}>{c}</td>"
                                    for k, c in enumerate(r)) + "</tr>")
    return "\n".join(out) + "</table>"


def p_text(p):
    """A p-value for a table: "< 0.001" below 0.001, never "0.000"; two significant figures
    below 0.01 (0.0068 stays apart from a threshold of 0.0071), three decimals above."""
    if p is None or p == "":
        return "–"
    try:
        x = float(p)
    except (TypeError, ValueError):
        return html.escape(str(p))
    if x != x:
        return "–"
    if x < 0.001:
        return "< 0.001"
    return f"{x:.2g}" if x < 0.01 else f"{x:.3f}"


def p_clause(p):
    """A p-value in a sentence: "p = 0.012", "p < 0.001"."""
    t = p_text(p)
    return "p " + (t if t.startswith("<") else "= " + t)


def value_se(v, se, figures=2):
    """A value with its standard error, both to the decimal of the error's ``figures``-th
    significant figure: 48611.8762 ± 7365.4303 is "48600 ± 7400", 0.2676 ± 0.0405 is
    "0.268 ± 0.041"."""
    if v is None or v == "":
        return "–"
    v = float(v)
    if se is None or se == "" or not math.isfinite(float(se)) or float(se) <= 0:
        return f"{v:.4g}" + ("" if se is None or se == "" else " ± –")
    se = float(se)
    decimals = figures - 1 - math.floor(math.log10(se))
    if decimals > 0:
        return f"{v:.{decimals}f} ± {se:.{decimals}f}"
    return f"{round(v, decimals):.0f} ± {round(se, decimals):.0f}"


# The engine's verdict sentences, and the workflow's own notes in JSON artefacts, are plain ASCII
# ("chi2", "+/-", "alpha/K", "->", "mu_s"), and calibrations kept from engines before the
# command-line change write "p = < 0.001"; the report prints them in its own notation.
_ENGINE_NOTATION = [(re.compile(r"\bchi\^?2\b"), "χ²"), (re.compile(r"\+/-"), "±"),
                    (re.compile(r"\balpha\b"), "α"), (re.compile(r" -> "), " → "),
                    (re.compile(r" >= "), " ≥ "), (re.compile(r" <= "), " ≤ "),
                    (re.compile(r"\bp = <"), "p <"), (re.compile(r"\b(static_friction|mu_s)\b"), "μs"),
                    (re.compile(r"\b(rolling_friction|mu_r)\b"), "μr")]


def engine_text(text):
    """An engine's verdict sentence in the report's notation, HTML-escaped."""
    t = str(text)
    for pattern, repl in _ENGINE_NOTATION:
        t = pattern.sub(repl, t)
    return html.escape(t)


# One verdict colour rule for the whole report: every finding has a severity, and a section's
# headline takes the colour of its worst finding, so a green verdict never sits above a red or
# amber caution that qualifies it. The names are the style sheet's classes.
SEVERITIES = ("ok", "caution", "bad")


def worst(levels):
    """The worst of some severities ("ok" < "caution" < "bad"); None for none. Unknown names
    are refused rather than taken for good news."""
    levels = [lv for lv in levels if lv is not None]
    for lv in levels:
        if lv not in SEVERITIES:
            raise ValueError(f"unknown severity {lv!r} (one of {', '.join(SEVERITIES)})")
    return max(levels, key=SEVERITIES.index) if levels else None


def verdict_html(headline, detail, findings, tag="p"):
    """A section's verdict: ``headline`` in bold and ``detail`` after it, coloured by the worst
    of ``findings`` (severities); both strings already HTML."""
    cls = worst(findings) or "note"
    return f"<{tag} class={cls}><strong>{headline}</strong>: {detail}</{tag}>"


# Display units: (factor from the SI unit, shown unit, decimals). Lengths in mm, energies in mJ
# or µJ after their size, angles in degrees; a dimensionless share keeps four decimals.
_UNITS = {"m": (1e3, "mm", 2), "deg": (1.0, "°", 2), "1": (1.0, "", 4),
          "kg/m^3": (1.0, "kg/m³", 1), "kg/m3": (1.0, "kg/m³", 1), "s": (1.0, "s", 3)}


def display_unit(unit, values=()):
    """(factor, label, decimals) to show quantities of ``unit`` (the SI unit an artefact
    records); J becomes mJ or µJ after the largest |value| in ``values``."""
    if unit == "J":
        big = max((abs(float(v)) for v in values if v not in (None, "")), default=0.0)
        return (1e3, "mJ", 3) if big >= 1e-3 else (1e6, "µJ", 2)
    return _UNITS.get(unit, (1.0, unit, 4))


def qty(v, unit, values=()):
    """One value of a quantity in its display unit, without the unit label."""
    if v is None or v == "":
        return "–"
    factor, _, digits = display_unit(unit, values or (v,))
    return fmt(float(v) * factor, digits)


TERM_NAMES = ["", "x1", "x2", "x1·x2", "x1²", "x2²"]


def equation_text(lhs, coefficients, digits=2):
    """A fitted quadratic surface written out: "θ = 16.04 + 38.18·x1 − 125.81·x2 + …", terms
    in the order 1, x1, x2, x1·x2, x1², x2²."""
    parts = []
    for k, (c, name) in enumerate(zip(coefficients, TERM_NAMES)):
        c = float(c)
        mag = f"{abs(c):.{digits}f}" if abs(c) >= 10 ** -digits or c == 0 else f"{abs(c):.3g}"
        term = f"{mag}·{name}" if name else mag
        if k == 0:
            parts.append(("−" if c < 0 else "") + term)
        else:
            parts.append(("− " if c < 0 else "+ ") + term)
    return f"{lhs} = " + " ".join(parts)


OUTSIDE_MARK = "†"


def outside_mark(where):
    """The mark a table puts beside a point outside the design box (``where``: outside_design's
    words, its tooltip), or "" for a point inside."""
    if not where:
        return ""
    return f' <b class=bad title="outside the design box: {html.escape(where)}">{OUTSIDE_MARK}</b>'


def outside_design(x1, x2, box, short=False):
    """How a point lies outside the design box, as words ("μr 0.29 above the design's 0.01–0.09";
    short: "μr 0.29 > 0.09"), or "" inside. ``box``: roots.json's {"x1": [lo, hi], "x2": [lo, hi]}
    or [lo1, hi1, lo2, hi2]."""
    if isinstance(box, dict):
        box = list(box["x1"]) + list(box["x2"])
    lo1, hi1, lo2, hi2 = (float(b) for b in box)
    out = []
    for name, x, lo, hi in (("μs", float(x1), lo1, hi1), ("μr", float(x2), lo2, hi2)):
        tol = 1e-6 * (hi - lo)
        if x < lo - tol:
            out.append(f"{name} {x:.2g} < {lo:g}" if short else
                       f"{name} {x:.2g} below the design's {lo:g}–{hi:g}")
        elif x > hi + tol:
            out.append(f"{name} {x:.2g} > {hi:g}" if short else
                       f"{name} {x:.2g} above the design's {lo:g}–{hi:g}")
    return "; ".join(out)
