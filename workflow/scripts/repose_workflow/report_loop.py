"""The report's closing-the-loop section: the residual at the loop's root, the candidate scores,
the decision, and every observable's error before and after (docs/discrepancy.md)."""
import html

from .html_tables import (display_unit, engine_text, fmt, outside_design, p_clause, p_text,
                         qty, table, value_se, verdict_html)


def fmt_sig(v, digits=2):
    """A threshold (not a p-value) to ``digits`` significant figures."""
    return "–" if v is None else f"{v:.{digits}g}"


# The decision's outcomes that are good news by themselves; any other (untestable, not
# identifiable, unexplained residual) is a red finding.
OUTCOME_SEVERITY = {"residual within noise": "ok", "effect chosen": "ok"}


def _p_source(gate):
    """Where the gate's p came from; a schema-1 discrepancy.json has only the chi-square tail."""
    if gate.get("p_method") == "parametric bootstrap":
        return (f", from {gate['null_draws']} bootstrap draws; the χ² tail would say "
                f"{p_clause(gate['p_chi_square'])}")
    return ""


def _bounds_held(root, design_box, admissible):
    """The design box's bounds that the loop's point lies on, as (name, side, value, material):
    the closest admissible point may lie inside the box (p3, p6 of the power study) or on its
    edge (p5, μs 0.5 less the solver's inset of 1e-9 of the range). material: the bound is also
    the admissible region's, the limit the material allows (μs < 0.5 for corn, the paper's §3.1),
    so extending the design past it cannot help."""
    limits = {("x1", "lower"): admissible.get("x1_lower_exclusive"),
              ("x1", "upper"): admissible.get("x1_upper_exclusive"),
              ("x2", "lower"): admissible.get("x2_lower_inclusive")}
    held = []
    for key, name in (("x1", "μs"), ("x2", "μr")):
        lo, hi = design_box[key]
        tol = 1e-6 * (hi - lo)
        for side, bound in (("lower", lo), ("upper", hi)):
            if abs(root[key] - bound) <= tol:
                limit = limits.get((key, side))
                held.append((name, side, bound, limit is not None and abs(limit - bound) <= tol))
    return held


def _edge_caution(bounds, held_out_before):
    """A residual within noise on the design box's edge is weak evidence: there an effect the
    model lacks can be absorbed by μs, μr at the end of their range, as it was in the power
    study's draw p5 (studies/power-smoke), which went unnamed with its held-out error 4.75 sd."""
    where = " and ".join(f"{name} at the design's {side} bound {bound:g}"
                         + (" (the limit the material allows)" if material else "")
                         for name, side, bound, material in bounds)
    extend = [f"{name} {'below' if side == 'lower' else 'above'} {bound:g}"
              for name, side, bound, material in bounds if not material]
    todo = ((f"Extend the design to {' and '.join(extend)}, or measure" if extend else "Measure")
            + " more observables, and run again.")
    if any(m for *_, m in bounds):
        todo = ("Measured angles that need μs, μr beyond what the material allows are themselves "
                "a sign that the model lacks an effect. " + todo)
    held = ("" if held_out_before is None else
            f" The held-out observables are off by {fmt(held_out_before)} measured sds (RMS).")
    return ("<p class=caution><strong>Weak evidence</strong>: no (μs, μr) inside the design box "
            f"matches the measured angles, and the point closest to them has {where}: there an "
            "effect the model lacks can be absorbed by μs, μr at the end of their range. "
            f"“Within noise” here does not show that the model is right.{held} {todo}</p>")


def _step_held(held):
    """The design box's bounds a round's step was held at, as the rounds table says it."""
    names = {"static_friction": "μs", "rolling_friction": "μr"}
    return ", ".join(f"held at {names.get(h['parameter'], h['parameter'])} = {h['value']:.4g} "
                     f"(unbounded step: {'+' if h['unbounded_change'] >= 0 else ''}"
                     f"{h['unbounded_change']:.3g})" for h in held)


def _edge_bounds(summary, root_choice, roots):
    """The design box's bounds the loop's point lies on when it is the closest admissible point
    (a root or a refined calibration on the edge is an answer, not a compromise)."""
    kind = root_choice.get("kind", "root")
    if kind in ("root", "refined calibration"):
        return []
    return _bounds_held(summary["root"], roots["design_box"], roots.get("admissible", {}))


def loop_findings(discrepancy, summary, root_choice, roots):
    """The section's findings as (severity, what): the decision first, then every caution the
    section prints below it. The verdict's colour is the worst of them (html_tables.worst)."""
    outcome = discrepancy["decision"]["outcome"]
    out = [(OUTCOME_SEVERITY.get(outcome, "bad"), outcome)]
    if _edge_bounds(summary, root_choice, roots) and outcome == "residual within noise":
        out.append(("caution", "weak evidence: the point is on the design box's edge"))
    if summary["outcome"] == "repair rejected":
        out.append(("bad", "repair rejected"))
    return out


def loop_section(discrepancy, before_after, summary, root_choice, roots):
    """roots: roots.json, for the design box and the admissible region the point is judged in."""
    d, s = discrepancy, summary
    dec = d["decision"]
    root = s["root"]
    kind = root_choice.get("kind", "root")
    bounds = _edge_bounds(s, root_choice, roots)
    caution = bool(bounds) and dec["outcome"] == "residual within noise"
    findings = [level for level, _ in loop_findings(d, s, root_choice, roots)]
    out = [verdict_html(html.escape(dec["outcome"]), engine_text(dec["verdict"]), findings)]
    if kind == "refined calibration":
        where = f"the refined calibration of round {root_choice['group']}"
        what = ("the bounded two-angle calibration on that round's local surfaces (section "
                "<a href=\"#calibration\">Calibration</a>)")
    else:
        where = f"root group {root['group']}"
        what = ("the admissible root inside the design box whose verification is closest to the "
                "measured means" if kind == "root" else
                "no root group was admissible inside the design box: the admissible point of the "
                "box where the fitted surfaces come closest to the measured angles")
    held = root_choice.get("held", [])
    if held and root_choice.get("held_why", "").startswith("the two angles fix one combination"):
        what += "; " + engine_text(root_choice["held_why"]) + ", not refitted"
    elif held:
        names = {"static_friction": "μs", "rolling_friction": "μr"}
        what += ("; " + ", ".join(names[h] for h in held) + " held at the admissible region's "
                 "bound, not refitted, which leaves the calibrated angles a degree of freedom each")
    off = outside_design(root["x1"], root["x2"], roots["design_box"])
    if off:
        what += (f"; it lies outside the design box ({html.escape(off, quote=False)}), where the design's "
                 "surfaces are extrapolated")
    out.append(f"<p class=note>At {where} (μs {root['x1']:.4f}, μr "
               f"{root['x2']:.4f}), {what}. Residual = measured − simulated mean; se from both "
               "sides' replicates. Sensitivities to μs, μr: "
               + html.escape(", ".join(sorted({c["method"] for c in d.get("calibration", [])}))
                             or "none") + ".</p>")
    if caution:
        out.append(_edge_caution(bounds, s["held_out_rms_normalised_error"]["before"]))
    units = {(r["container"], r["observable"]): r["unit"] for r in d["residuals"]}

    def show(v, unit, *scale):  # one value in the unit chosen for its quantity
        return qty(v, unit, scale or (v,))

    rows = []
    for r in d["residuals"]:
        u, ms, sm = r["unit"], r["measured"], r["simulated"]
        scale = (ms["mean"], sm["mean"])
        rows.append([r["container"], r["observable"], display_unit(u, scale)[1] or "–",
                     f"{show(ms['mean'], u, *scale)} ± {show(ms['sd'], u, *scale)} ({ms['n']})",
                     f"{show(sm['mean'], u, *scale)} ± {show(sm['sd'], u, *scale)} ({sm['n']})",
                     f"{show(r['residual'], u, *scale)} ± {show(r['se'], u, *scale)}",
                     fmt(r["z"])])
    out.append("<h3>Residual at the root</h3>" + table(
        ["container", "observable", "unit", "measured mean ± sd (n)", "simulated mean ± sd (n)",
         "residual ± se", "z"], rows, left=3))
    chi = d["chi_square"]
    refit = d["base_refit"]
    how = ""  # how μs, μr were refitted, when they were
    if refit.get("method") == "surfaces":
        how = (f" on the fitted surfaces, to ({fmt(refit['point'][0], 3)}, "
               f"{fmt(refit['point'][1], 3)})"
               + (" on the design's bound," if refit["point_on_boundary"] else ","))
    elif d.get("calibration"):  # sensitivities to μs, μr: a refit was made
        how = " by one linear step,"
    out.append(f"<p>χ² at the root {fmt(chi['at_root']['value'])} on {chi['at_root']['dof']} dof "
               f"({p_clause(chi['at_root']['p'])}); after refitting μs, μr{how} "
               f"{fmt(chi['after_refit']['value'])} on {chi['after_refit']['dof']} dof "
               f"({p_clause(chi['after_refit']['p'])}{_p_source(chi['after_refit'])}).</p>")
    if d["error_split"]:
        rows = []
        for e in d["error_split"]:
            u = units.get((e["container"], e["observable"]), "")
            scale = (e["residual"], e["surrogate_error"], e["rest"])
            rows.append([e["container"], e["observable"], display_unit(u, scale)[1] or "–",
                         show(e["residual"], u, *scale),
                         f"{show(e['surrogate_error'], u, *scale)} ± "
                         f"{show(e['surrogate_error_se'], u, *scale)}",
                         f"{show(e['rest'], u, *scale)} ± {show(e['rest_se'], u, *scale)}"])
        out.append("<h3>Error split of the calibrated observables</h3>" + table(
            ["container", "observable", "unit", "residual",
             "surrogate error ± se (surface − simulation)", "rest ± se (measured − surface)"],
            rows, left=3))
    if d["candidates"]:
        rows = []
        for c in d["candidates"]:
            aug = c["augmented"]
            theta = next((q for q in aug["parameters"] if q["parameter"] == c["parameter"]),
                         None) if aug else None
            rows.append([html.escape(c["parameter"]), f"{float(c['delta']):g}",
                         fmt(c["unabsorbed_norm"]), fmt(c["cosine_with_calibration"]),
                         "yes" if c["identifiable"] else "no", fmt(c["t"]), p_text(c["p"]),
                         fmt(aug["aic"]) if aug else "–",
                         value_se(theta["change"], theta["change_se"]) if theta else "–"])
        out.append("<h3>Candidate effects</h3>" + table(
            ["effect", "step θ", "‖P s‖_W", "cos with μs, μr", "identifiable", "T", "p",
             "AIC (base " + fmt(d["base_refit"]["aic"]) + ")", "fitted θ ± se"], rows)
            + "<p class=note>‖P s‖_W: what μs and μr cannot mimic of one plausible step, in noise "
              "sds (identifiable ≥ 1). p: how often T is at least as large under “no such "
              "effect”, "
              + ("in the gate's bootstrap draws (T would be χ²(1) with known weights)"
                 if chi["after_refit"].get("p_method") == "parametric bootstrap"
                 else "from χ²(1)")
              + f"; a pick needs p below α/K = {fmt_sig(dec.get('candidate_threshold'))} and an AIC gain "
                "of at least 2.</p>")
    unmeasured = d.get("unmeasured_candidates", [])
    if unmeasured:
        out.append("<p class=note>Not scored, because their probes could not all be measured: "
                   + "; ".join(f"{html.escape(u['parameter'])} ({html.escape(u['reason'])})"
                               for u in unmeasured)
                   + ". A candidate needs two common-seed pairs on every observable of the "
                     "residual; one with fewer is not guessed (docs/discrepancy.md).</p>")
    elif not d["candidates"]:
        out.append("<p class=note>No sensitivity runs: " + html.escape(
            root_choice.get("why_no_sensitivities") or "no candidates were given") + "</p>")
    if s["added"]:
        a = s["added"]
        kept = next((r for r in s.get("rounds", []) if r["round"] == s.get("kept_round")), {})
        held = {h["parameter"] for h in kept.get("held", [])}

        def value(parameter, key, spec):  # key: the field of `added` that holds its value
            v, se = a[key], a[f"{key}_se"]
            if parameter in held:  # the step stopped at a bound: its 0 is no spread, not certainty
                return f"{v:{spec}} (held at its bound)"
            # None: a damped round's parameter that no fit gave a spread
            return f"{v:{spec}} ± " + ("–" if se is None else f"{se:.2g}")

        out.append(f"<h3>Recalibrated with {html.escape(a['effect'])}</h3><p>θ = "
                   f"{value(a['effect'], 'theta', '.4g')}, "
                   f"μs = {value('static_friction', 'static_friction', '.4f')}, "
                   f"μr = {value('rolling_friction', 'rolling_friction', '.4f')}"
                   + (f"; clamped: {html.escape(str(s['clamped']))}" if s["clamped"] else "")
                   + "</p>")
    rounds = s.get("rounds", [])
    if rounds:
        def point(p):
            return f"({p['x1']:.4f}, {p['x2']:.4f}, {p['theta']:.4g})"

        rows = [[r["round"], point(r["start"]),
                 point({"x1": r["added"]["static_friction"], "x2": r["added"]["rolling_friction"],
                        "theta": r["added"]["theta"]}) if r["added"] else "–",
                 fmt(r.get("chi_square_of_runs")), fmt(r.get("held_out_rms_normalised_error")),
                 "yes" if r.get("kept") else ("–" if r["added"] is None else "no"),
                 html.escape("; ".join(filter(None, [
                     r["stopped"] or (f"half a step: {r['damped']['why']}"
                                      if r.get("damped") else ""),
                     _step_held(r.get("held", [])),
                     f"its runs {r['not_judged']['why']}" if r.get("not_judged") else ""])))]
                for r in rounds]
        out.append("<h3>Recalibration rounds</h3>" + table(
            ["round", "from (μs, μr, θ)", "to (μs, μr, θ)", "χ² of its runs",
             "held-out RMS error / sd", "kept", "damped, held or stopped"], rows, left=0)
            + f"<p class=note>χ² of the verification at the root: {fmt(s.get('chi_square_at_root'))}. "
              "Round 1 adds the effect; each later round is one more Gauss–Newton step from the "
              "runs of the round before, with the same sensitivities. A round is kept only when "
              "its runs fit the measured data better (lower χ², nothing refitted) than the last "
              "model kept; a step that does not, or whose runs leave an observable the variety "
              "measured unmeasurable (a flat flank), is tried again at half its length from "
              "that model. With <code>loop.step_box: design</code> a step is refitted with μs, μr "
              "held inside the design's range where it would leave it: beyond it the "
              "sensitivities are extrapolated surfaces. The rounds stop at a kept residual "
              "within noise"
            + (f", or after {s['rounds_allowed']} (<code>loop.rounds</code>)"
               if s.get("rounds_allowed") else "")
            + ". The errors below are the last kept round's.</p>")
    if s["outcome"] == "repair rejected":
        out.append("<p class=bad><strong>Repair rejected</strong>: no round's runs fit the "
                   "measured data better than the model without the effect, so the model is "
                   "left as it was and the errors after are the errors before.</p>")
    rows = []
    for r in before_after:
        u = r.get("unit", "")
        scale = (r["measured_mean"],)
        rows.append([r["container"], r["observable"], r["role"],
                     display_unit(u, scale)[1] or "–",
                     f"{qty(r['measured_mean'], u, scale)} ± {qty(r['measured_sd'], u, scale)}",
                     f"{qty(r['before_error'], u, scale)} ± {qty(r['before_error_u'], u, scale)}",
                     f"{qty(r['after_error'], u, scale)} ± {qty(r['after_error_u'], u, scale)}"
                     if s["added"] else "(nothing added)"])
    h = s["held_out_rms_normalised_error"]
    out.append("<h3>Error before and after</h3>" + table(
        ["container", "observable", "role", "unit", "measured mean ± sd", "error before ± u",
         "error after ± u"], rows, left=4)
        + f"<p>Held-out observables, RMS of error / measured sd: before {fmt(h['before'])}, "
          f"after {fmt(h['after'])}" + (f" (ratio {fmt(h['ratio'])})" if h["ratio"] is not None
                                        and s["added"] else "") + ".</p>")
    return "\n".join(out)
