"""The report's section on the loop proven on synthetic data: the verdicts of rule
synthetic_proof (proof.json, made by scripts/prove-loop.sh) when the config names one
(`synthetic_proof`), otherwise how to make them. The proof is read, never remade here: it judges
other varieties (the synthetic cases) against their sealed answers, and takes hours."""
import base64
import html
import os

from .html_tables import fmt, p_clause, p_text, table, worst

HOW = ("<code>bash scripts/prove-loop.sh</code> makes one (the full scale: config/"
       "synthetic_paper.yaml, some 550 runs, some 10 h of a 2-core machine); then "
       "<code>bash scripts/reproduce.sh --with-proof</code>, or this workflow with "
       "<code>--config synthetic_proof=results/synthetic/proof.json</code>, shows it here")


def _case_row(c):
    hid = c["hidden"]
    theta = "" if hid.get("theta") is None or hid["effect"] == "none" else f" {fmt(hid['theta'], 3)}"
    h = c["held_out_rms_normalised_error"]
    ratio = f" (× {fmt(h['ratio'])})" if h.get("ratio") is not None else ""
    # A null case's own check is one draw of the null arm, which is judged as a whole.
    miss = "<b class=bad>FLAGGED</b> " if hid["effect"] == "none" else "<b class=bad>FAIL</b> "
    checks = "<div class=l>" + "<br>".join(
        ("PASS " if x["pass"] else miss)
        + html.escape(f"{x['check']}: {x['found']}") for x in c["checks"]) + "</div>"
    return [html.escape(c["case"]), html.escape(hid["effect"]) + theta,
            f"({fmt(hid['static_friction'], 3)}, {fmt(hid['rolling_friction'], 3)})",
            html.escape(c["outcome"]), html.escape(c["chosen"] or "–"),
            f"{c['added']['theta']:.4g}" if c["added"] else "–",
            f"{fmt(h['before'])} → {fmt(h['after'])}{ratio}", checks]


def _null_sentence(n):
    if not n or not n["cases"]:
        return ""
    flagged = ", ".join(n["flagged"]) or "none"
    out = (f"Cases with no hidden effect: {len(n['flagged'])} of {n['cases']} flagged a residual "
           f"({html.escape(flagged)}); P(at least that many) {p_clause(n['p_at_least_flagged']).removeprefix('p ')} "
           f"under Binomial({n['cases']}, α = {n['alpha']:g}), "
           + ("consistent with the gate's level." if n["consistent_with_alpha"]
              else "<b class=bad>more often than the gate's level allows</b>."))
    gate_p = [q for q in n.get("gate_p", []) if q is not None]
    if gate_p:
        out += (" Their gate p-values (χ² after refitting μs, μr): "
                + ", ".join(p_text(q) for q in gate_p) + ".")
    g = n.get("pooled_gate_chi_square")
    if g:
        out += (f" Their gate χ² pooled: {fmt(g['value'])} on {g['dof']} "
                f"dof, {p_clause(g['p'])} (a bootstrap gate counts as the χ² quantile of its p)"
                + (" (<b class=bad>the gate statistic runs high on null data</b>)."
                   if g["p"] < 0.05 else "."))
    return f"<p>{out}</p>"


def _rate_sentence(effects):
    """Per hidden effect, its draws passed with the exact interval of the rate (proof.json's
    "effects"; a proof from before it was recorded has none)."""
    if not effects:
        return ""
    parts = [f"{html.escape(name)}: {e['pass']} of {e['draws']} draw{'s' if e['draws'] > 1 else ''} "
             f"pass (95 % Clopper–Pearson interval of the rate {e['rate_interval_95'][0]:.3f} to "
             f"{e['rate_interval_95'][1]:.3f})" for name, e in sorted(effects.items())]
    return ("<p>How often the loop names and repairs each hidden effect: " + "; ".join(parts)
            + ". With a few draws the interval is wide: one draw shows that the loop can, not how "
            "often it does.</p>")


def synthetic_findings(proof):
    """The section's findings as (severity, what); its verdict's colour is the worst of them. A
    null draw flagged by chance is no finding: the null arm is judged as a whole."""
    if proof is None:
        return []
    out = [("ok" if proof["pass"] else "bad", "the proof " + ("passes" if proof["pass"] else "fails"))]
    n = proof.get("null_draws") or {}
    if n.get("cases") and not n.get("consistent_with_alpha", True):
        out.append(("bad", "null draws flagged more often than the gate's level allows"))
    g = n.get("pooled_gate_chi_square")
    if n.get("cases") and g and g["p"] < 0.05:
        out.append(("bad", "the gate statistic runs high on null data"))
    return out


def synthetic_section(proof, proof_path=None, figure_path=None, proof_sha256=None):
    """HTML of the section; ``proof`` is proof.json's content, or None when none was given."""
    if proof is None:
        return f"<p class=note>No synthetic proof is shown in this report. {HOW}.</p>"
    cases = proof["cases"]
    effects = [c for c in cases if c["hidden"]["effect"] != "none"]
    nulls = proof.get("null_draws") or {}
    passed = sum(c["pass"] for c in effects)
    null_verdict = ("no null draw" if not nulls.get("cases") else
                    f"the null arm ({nulls['cases']} draws) "
                    + ("passes" if nulls.get("pass") else "fails"))
    cls = worst(level for level, _ in synthetic_findings(proof))
    head = (f"<p><strong class={cls}>The proof "
            f"{'passes' if proof['pass'] else 'fails'}: {passed} of {len(effects)} hidden effects "
            f"named and repaired; {null_verdict}</strong>")
    out = [head + ". Each case's measured data were made by the engine with a hidden effect "
           "(or none) and measurement noise, and calibrated as any variety, without the answer; "
           "rule synthetic_proof then judged its loop against the sealed answer (a hidden effect "
           "must be named and the held-out error cut to at most "
           f"{fmt(proof['held_out_ratio_max'])} of what it was). The null draws are judged as a "
           "whole: a gate of level α flags a fraction α of them by chance, so the count flagged "
           "must be consistent with α, and their gate χ² pooled must not run high.</p>"]
    out.append(table(["case", "hidden effect (θ)", "true (μs, μr)", "outcome", "chosen",
                      "fitted θ", "held-out RMS error / sd", "checks"],
                     [_case_row(c) for c in cases], left=5))
    out.append(_rate_sentence(proof.get("effects")))
    out.append(_null_sentence(proof.get("null_draws")))
    if figure_path:
        with open(figure_path, "rb") as f:
            data = base64.b64encode(f.read()).decode()
        out.append(f'<figure id="fig-synthetic-proof"><img alt="synthetic proof" '
                   f'src="data:image/png;base64,{data}"><figcaption>held-out error before and '
                   "after the loop, per synthetic case</figcaption></figure>")
    if proof_path:
        sha = f", sha256 {proof_sha256[:12]}…" if proof_sha256 else ""
        out.append(f"<p class=note>From <code>{html.escape(proof_path)}</code>{sha}; its cases' "
                   "results and their provenance: <code>repose audit "
                   f"{html.escape(os.path.dirname(os.path.dirname(proof_path)) or '.')}"
                   "/&lt;case&gt;</code>.</p>")
    return "\n".join(out)
