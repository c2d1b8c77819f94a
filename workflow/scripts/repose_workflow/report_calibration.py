"""The report's section "Calibration of <variety>": the outcome of the bounded two-angle
calibration and its refinement (calibration.json), the final point with its uncertainty, its
verification, every round, and the cross-engine comparison of the design against the paper's
EDEM model (Table 4)."""
import html
import math
import statistics

from .html_tables import (engine_text, fmt, outside_design, outside_mark, p_clause, table,
                         verdict_html)

FLANKS = ["cyl_x1_deg", "cyl_x2_deg", "cyl_y1_deg", "cyl_y2_deg"]
# Severity of each outcome (html_tables.worst); an outcome not listed is a red finding.
SEVERITY = {"verified": "ok", "rejected": "bad", "not verified": "bad"}


def calibration_findings(calibration):
    """The section's findings as (severity, what); its verdict's colour is the worst of them."""
    outcome = calibration["outcome"]
    return [(SEVERITY.get(outcome, "bad"), outcome)]


def _in_window(x1, x2, window):
    lo1, hi1, lo2, hi2 = window
    tol1, tol2 = 1e-6 * (hi1 - lo1), 1e-6 * (hi2 - lo2)
    return lo1 - tol1 <= x1 <= hi1 + tol1 and lo2 - tol2 <= x2 <= hi2 + tol2


def test_text(t):
    if t is None:
        return "no bounded test at this point"
    if t["exact"]:
        return "exact: two angles and two parameters, nothing left to test"
    p = t["p_bootstrap"] if t["p_bootstrap"] is not None else t["p_chi_square"]
    return f"χ² = {fmt(t['chi_square'])} on {t['dof']} dof, {p_clause(p)}"


def point_text(x1, x2, se, test=None):
    """The point with its standard errors; a parameter a bound holds says whose bound it is."""
    s = se or [None, None]
    held = {}
    if test:
        for k, (side, own) in enumerate(zip(test["at_bound"], test["bound_admissible"])):
            if side != "none":
                held[k] = "the admissible region's bound" if own else "the window's edge"

    def one(k, x, e):
        if k in held:
            return f"{fmt(x, 4)} (held at {held[k]})"
        if e is None:
            return fmt(x, 4)
        return f"{fmt(x, 4)} ± {fmt(e, 4)}"
    return f"μs = {one(0, x1, s[0])}, μr = {one(1, x2, s[1])}"


def verdict_text(t):
    if not t:
        return "no bounded test at this point"
    return engine_text(t["verdict"])


def verification_rows(rows):
    return [[html.escape(v["container"]), v["n"],
             f"{fmt(v['simulated_mean'])} ± {fmt(v['simulated_sd'])}",
             f"{fmt(v['measured_mean'])} ± {fmt(v['measured_sd'])}",
             f"{fmt(v['error'])} ± {fmt(v['error_uncertainty'])}", fmt(v["z"]),
             fmt(v["relative_error_percent"], 1)] for v in rows]


def edem_comparison(runs, response, containers, paper4):
    """Per design point and container: repose's mean ± SE against the paper's EDEM value, the RMS
    over the grid, and the sensitivities of both surfaces."""
    def cell(c, s, r):
        vals = [float(x[response]) for x in runs if x["container"] == c
                and float(x["static_friction"]) == s and float(x["rolling_friction"]) == r
                and x.get(response, "") != ""]
        return vals

    def edem(row, c):
        if c == "acrylic_box":
            return float(row["box_deg"]), None
        if c == "aluminium_cylinder":
            flanks = [float(row[k]) for k in FLANKS]
            return statistics.fmean(flanks), statistics.stdev(flanks) / math.sqrt(len(flanks))
        return None, None

    rows, sq, pooled = [], {c: [] for c in containers}, {c: [] for c in containers}
    means = {c: {} for c in containers}
    for row in paper4:
        s, r = float(row["static_friction"]), float(row["rolling_friction"])
        line = [fmt(s, 2), fmt(r, 2)]
        for c in containers:
            vals = cell(c, s, r)
            e, e_se = edem(row, c)
            if not vals or e is None:
                line += ["–", "–", "–"]
                continue
            m = statistics.fmean(vals)
            means[c][(s, r)] = (m, e)
            se = statistics.stdev(vals) / math.sqrt(len(vals)) if len(vals) > 1 else None
            if len(vals) > 1:
                pooled[c].append(statistics.variance(vals))
            u = math.sqrt((se or 0) ** 2 + (e_se or 0) ** 2) if se is not None else None
            d = m - e
            sq[c].append(d * d)
            line += [fmt(e), f"{fmt(m)} ± {fmt(se)}",
                     f"{fmt(d)} ± {fmt(u)}" + (f" ({fmt(d / u, 1)} u)" if u else "")]
        rows.append(line)
    head = ["μs", "μr"]
    for c in containers:
        head += [f"{c} EDEM", f"{c} repose ± SE", f"{c} repose − EDEM"]
    out = [table(head, rows, left=2)]
    summary = []
    for c in containers:
        if not sq[c]:
            continue
        rms = math.sqrt(statistics.fmean(sq[c]))
        sd = math.sqrt(statistics.fmean(pooled[c])) if pooled[c] else None
        summary.append(f"{html.escape(c)}: RMS of repose − EDEM over {len(sq[c])} points "
                       f"{fmt(rms)}°, against repose's replicate sd {fmt(sd)}° a run")
    out.append("<p class=note>The box's EDEM value is one run (no spread is printed); the "
               "cylinder's is the mean of its four flanks with their standard error. u is the "
               "combined standard uncertainty of the difference. " + "; ".join(summary) + ".</p>")

    # Sensitivities: main-effect slopes of the 3 x 3 cell means, the highest level of a factor
    # minus its lowest, per unit friction, averaged over the other factor's levels. For a
    # quadratic over a balanced 3 x 3 design this is also its gradient at the design's centre.
    levels_s = sorted({s for c in containers for s, _ in means[c]})
    levels_r = sorted({r for c in containers for _, r in means[c]})
    srows = []
    for c in containers:
        def slope(which, k):
            lo, hi = (levels_r[0], levels_r[-1]) if k == 1 else (levels_s[0], levels_s[-1])
            others = levels_s if k == 1 else levels_r
            diffs = []
            for o in others:
                a = means[c].get((o, hi) if k == 1 else (hi, o))
                z = means[c].get((o, lo) if k == 1 else (lo, o))
                if a and z:
                    diffs.append((a[which] - z[which]) / (hi - lo))
            return statistics.fmean(diffs) if diffs else None
        ms, mse, mr, me = slope(0, 0), slope(1, 0), slope(0, 1), slope(1, 1)
        srows.append([html.escape(c), fmt(ms, 1), fmt(mse, 1),
                      fmt(ms / mse, 2) if ms is not None and mse else "–", fmt(mr, 1),
                      fmt(me, 1), fmt(mr / me, 2) if mr is not None and me else "–"])
    out.append("<h4>Sensitivities (° per unit friction)</h4>" + table(
        ["container", "μs slope repose", "μs slope EDEM", "ratio", "μr slope repose",
         "μr slope EDEM", "ratio"], srows)
        + "<p class=note>Main effects of the 3 × 3 cell means: the highest level of a factor "
          "minus its lowest, per unit friction, averaged over the other factor's levels (for a "
          "quadratic over a balanced 3 × 3 design, its gradient at the design's centre).</p>")
    return "\n".join(out)


def calibration_section(calibration, runs, response, containers, paper4, design_box=None):
    """design_box: roots.json's {"x1": [lo, hi], "x2": [lo, hi]}, to mark a final point that
    lies outside it."""
    cal = calibration
    final = cal["final"]
    findings = [level for level, _ in calibration_findings(cal)]
    out = [verdict_html(html.escape(cal["outcome"]), html.escape(cal["reason"]) + ".", findings)]
    off = outside_design(final["x1"], final["x2"], design_box) if design_box else ""
    where = ""
    if off:
        windows = [r["round"] for r in cal["rounds"] if _in_window(final["x1"], final["x2"], r["window"])]
        where = (f" It lies outside the design box ({html.escape(off, quote=False)})"
                 + (f", inside the window of refinement round {windows[-1]}, whose local surfaces "
                    "it was solved on." if windows else
                    ": the design's surfaces are extrapolated there."))
    out.append(f"<p>Final point ({html.escape(final['source'])}): "
               f"{point_text(final['x1'], final['x2'], final['standard_errors'], final['test'])}"
               f"{outside_mark(off)}."
               f" Bounded two-angle calibration: {verdict_text(final['test'])}.{where}</p>")
    out.append("<h4>Verification at the final point"
               + (" (outside the design box)" if off else "") + "</h4>")
    out.append(table(["container", "n", "simulated ± sd", "measured ± sd", "error ± u",
                      "error / u", "error %"], verification_rows(final["verification"]))
               if final["verification"] else "<p class=bad>Not verified by simulation.</p>")
    start = cal["start"]
    out.append(f"<p class=note>Start: the paper's method ended at (μs {fmt(start['x'][0], 4)}, "
               f"μr {fmt(start['x'][1], 4)})"
               + (f", because {html.escape(start['why'])}" if start.get("why") else "")
               + f". Verified means every container within {fmt(cal['tolerance_u'], 1)} combined "
               "uncertainties u = √(s_sim²/n_sim + s_meas²/n_meas) of its measured mean.</p>")
    if cal["rounds"]:
        rows = []
        for r in cal["rounds"]:
            w = r["window"]
            z = "; ".join(f"{html.escape(v['container'])} {fmt(v['error'])} ({fmt(v['z'], 1)} u)"
                          for v in r["verification"])
            rows.append([r["round"], f"({fmt(r['centre'][0], 3)}, {fmt(r['centre'][1], 3)})",
                         f"[{fmt(w[0], 3)}, {fmt(w[1], 3)}] × [{fmt(w[2], 3)}, {fmt(w[3], 3)}]",
                         len(r["grid"]),
                         point_text(r["point"][0], r["point"][1], r["standard_errors"],
                                    r["test"])
                         + (outside_mark(outside_design(r["point"][0], r["point"][1], design_box))
                            if design_box else ""),
                         test_text(r["test"]), z])
        out.append("<h4>Refinement rounds</h4>" + table(
            ["round", "centre (μs, μr)", "window μs × μr", "grid points", "point", "test",
             "verification error"], rows, left=1)
            + "<p class=note>Each round fits a quadratic per container to the runs inside its "
              "window only (its grid, and every earlier run there), solves the bounded "
              "calibration inside the window and the admissible region, and verifies the point "
              "by direct simulation; † marks a point outside the design box. Figure "
              "<a href=\"#fig-calibration_path\">calibration path</a> draws it.</p>")
    out.append("<h4>Cross-engine check: the design against the paper's EDEM model</h4>")
    out.append(edem_comparison(runs, response, containers, paper4))
    return "\n".join(out)
