"""Rule synthetic_proof: every synthetic case's loop outcome against its sealed answer.

This is the check, not the calibration: it is the one rule that reads the answers, and nothing
reads what it writes. A case with a hidden effect passes when the loop names that effect (and
keeps the repair) and its held-out RMS error / measured sd falls to at most
synthetic.proof.held_out_ratio_max of what it was; a case with none passes when the loop finds
the residual within noise and adds nothing (docs/discrepancy.md). tests/workflow/test_loop.sh reads
proof.json; proof.html shows the table and the figure.

The proof passes when every case with a hidden effect passes and the null arm does, judged as a
whole (null_draws.pass). A null case can fail by chance: the loop's chi-square gate flags a
residual with probability alpha when there is none. So over the cases with no hidden effect,
proof.json gives the count that were flagged and the binomial tail P(X >= count) for
X ~ Binomial(cases, alpha): a small tail (below 0.05) is evidence that the gate flags null data
more often than its level allows, which an unlucky draw does not explain (studies/null-draws/
synthetic_null_smoke.yaml makes several). The count alone is coarse with a few draws, so the
gate's chi-square values of the null cases (after refitting mu_s, mu_r) are pooled too: under
"no effect" their sum is chi-square on the sum of their dof, and a small p (below 0.05) says the
gate statistic itself runs high on null data (the variances estimated from few replicates, or
the refit's linearisation), even where each draw passes. The null arm passes when neither says
so; with a single null draw that is just its own gate."""
import html
import json
import sys

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.figure_style import MAX_WIDTH_IN, SMALL, plt, save  # noqa: E402
from repose_workflow.html_tables import engine_text  # noqa: E402
from repose_workflow.proof_statistics import binomial_tail, chi_square_upper_tail, clopper_pearson  # noqa: E402
from repose_workflow.provenance import Job, atomic_output, write_json  # noqa: E402
from repose_workflow.report_synthetic import synthetic_section  # noqa: E402

job = Job(snakemake)
ratio_max = float(snakemake.params.ratio_max)
alpha = float(snakemake.params.alpha)
cases = []
for answer_path, summary_path in zip(snakemake.input.answers, snakemake.input.summaries):
    with open(answer_path) as f:
        a = json.load(f)
    with open(summary_path) as f:
        s = json.load(f)
    h = s["held_out_rms_normalised_error"]
    checks = []
    if a["effect"] == "none":
        ok = s["outcome"] == "residual within noise" and s["added"] is None
        checks.append({"check": "no significant residual, nothing added", "pass": ok,
                       "found": f"outcome '{s['outcome']}', added "
                                f"{s['added']['effect'] if s['added'] else 'nothing'}"})
    else:
        named = s["chosen"] == a["effect"] and s["added"] is not None
        checks.append({"check": f"names the hidden effect {a['effect']} and keeps it",
                       "pass": named, "found": f"chose {s['chosen']} ({s['outcome']})"})
        cut = h["ratio"] is not None and h["ratio"] <= ratio_max
        checks.append({"check": f"held-out error cut to at most {ratio_max:g} of what it was",
                       "pass": cut, "found": "no ratio" if h["ratio"] is None
                       else f"ratio {h['ratio']:.3g}"})
    cases.append({"case": a["case"], "hidden": {"effect": a["effect"], "theta": a.get("theta"),
                                                "static_friction": a["static_friction"],
                                                "rolling_friction": a["rolling_friction"]},
                  "outcome": s["outcome"], "chosen": s["chosen"], "added": s["added"],
                  "chi_square_after_refit": s.get("chi_square_after_refit"),
                  "verdict": s["verdict"], "held_out_rms_normalised_error": h,
                  "rounds": [{k: r.get(k) for k in ("round", "chi_square_of_runs",
                                                     "held_out_rms_normalised_error", "kept",
                                                     "stopped", "not_judged")} for r in s["rounds"]],
                  "checks": checks, "pass": all(c["pass"] for c in checks)})


nulls = [c for c in cases if c["hidden"]["effect"] == "none"]
flagged = [c["case"] for c in nulls if c["outcome"] != "residual within noise" or c["added"]]
tail = binomial_tail(len(flagged), len(nulls), alpha)
null_draws = {"cases": len(nulls), "flagged": flagged, "alpha": alpha,
              "p_at_least_flagged": tail, "consistent_with_alpha": tail >= 0.05,
              "gate_p": [(c["chi_square_after_refit"] or {}).get("p") for c in nulls]}
gates = [c["chi_square_after_refit"] for c in nulls
         if c["chi_square_after_refit"] and c["chi_square_after_refit"].get("dof")]
pooled = None
if gates:
    # A bootstrap gate's statistic is not chi-square(dof) under the null, its p is uniform: the
    # chi-square(dof) quantile of that p is what adds up across independent draws. A chi-square
    # gate (no equivalent recorded) is its own.
    value = sum(g.get("equivalent_chi_square", g["value"]) for g in gates)
    dof = sum(int(g["dof"]) for g in gates)
    pooled = {"value": value, "dof": dof, "p": chi_square_upper_tail(value, dof),
              "cases": len(gates)}
null_draws["pooled_gate_chi_square"] = pooled
# The null arm is judged as a whole: a gate of level alpha flags a fraction alpha of null draws,
# so "finds no residual" is a statement about the rate, not about every draw (docs/discrepancy.md).
# It passes when the count flagged is consistent with alpha and the pooled gate chi-square is
# too; with one null draw that is that draw's own gate. No null draw: specificity not shown.
null_draws["pass"] = bool(nulls) and null_draws["consistent_with_alpha"] and (
    pooled is None or pooled["p"] >= 0.05)
effect_cases = [c for c in cases if c["hidden"]["effect"] != "none"]
# Per hidden effect, how many of its draws pass, with the exact 95 % interval of that rate: a
# proof of one draw per effect shows that the loop can, several draws how often it does.
effects = {}
for c in effect_cases:
    e = effects.setdefault(c["hidden"]["effect"], {"draws": 0, "pass": 0})
    e["draws"] += 1
    e["pass"] += bool(c["pass"])
for e in effects.values():
    e["rate_interval_95"] = list(clopper_pearson(e["pass"], e["draws"]))
proof = {"schema": "repose.synthetic_proof/2", "held_out_ratio_max": ratio_max,
         "cases": cases, "null_draws": null_draws, "effects": effects,
         "effect_cases_pass": bool(effect_cases) and all(c["pass"] for c in effect_cases),
         "pass": bool(effect_cases) and all(c["pass"] for c in effect_cases)
         and null_draws["pass"]}
write_json(snakemake.output.proof, proof)

# 1.6 inches a case up to the report's width; past it the labels turn to fit.
want = 1.6 * len(cases) + 2
fig, ax = plt.subplots(figsize=(min(MAX_WIDTH_IN, want), 3.6))
for k, c in enumerate(cases):
    h = c["held_out_rms_normalised_error"]
    ax.bar(k - 0.2, h["before"] or 0, 0.4, color="0.55", label="before the loop" if k == 0 else None)
    ax.bar(k + 0.2, h["after"] or 0, 0.4, color="tab:green" if c["pass"] else "tab:red",
           label="after (green: case passes; red: fails, or a null draw flagged)" if k == 0 else None)
    if c["hidden"]["effect"] != "none" and h["before"]:
        ax.plot([k + 0.0, k + 0.4], [ratio_max * h["before"]] * 2, "k--", lw=0.8,
                label=f"{ratio_max:g} × before" if k == 0 else None)
ax.set_xticks(range(len(cases)))
ax.set_xticklabels([f"{c['case']}\nhidden: {c['hidden']['effect']}\nchosen: {c['chosen'] or '–'}"
                    for c in cases], fontsize=SMALL,
                   **({"rotation": 30, "ha": "right"} if want > MAX_WIDTH_IN else {}))
ax.set_ylabel("held-out RMS error / measured sd")
# Below the axes, not beside them: beside, the legend would widen the figure past the report's.
ax.legend(fontsize=SMALL, loc="upper center", bbox_to_anchor=(0.5, -0.3), ncol=3, frameon=False)
save(fig, snakemake.output.figure)

# The page is the report's section (report_synthetic.py), so the two never tell it differently;
# it adds the loop's own verdict of each case.
verdicts = "".join(f"<li><b>{html.escape(c['case'])}</b>: {engine_text(c['verdict'])}</li>"
                   for c in cases)
page = f"""<!doctype html><html><head><meta charset="utf-8"><title>repose: the loop on synthetic data</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:2em auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:.3em .6em;text-align:right}}.l{{text-align:left}}.bad{{color:#b00}}
.ok{{color:#070}}.caution{{color:#a35a00}}.note{{color:#555}}img{{max-width:100%}}</style></head><body>
<h1>Closing the loop on synthetic data</h1>
{synthetic_section(proof, figure_path=snakemake.output.figure)}
<p>The loop's verdicts:</p><ul>{verdicts}</ul>
</body></html>
"""
with atomic_output(snakemake.output.page) as f:
    f.write(page)
job.log(f"{sum(c['pass'] for c in cases)} of {len(cases)} cases pass; {len(flagged)} of "
        f"{len(nulls)} null cases flagged, P(X >= {len(flagged)}) = {tail:.3g} at alpha {alpha:g}"
        + (f"; pooled gate chi2 {pooled['value']:.4g} on {pooled['dof']} dof, p = {pooled['p']:.3g}"
           if pooled else ""))
job.finish()
