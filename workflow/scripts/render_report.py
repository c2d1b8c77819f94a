"""Rule report: results/<variety>/report/index.html, one self-contained page (images embedded,
style inlined): the paper's Tables 2, 4, 5, Eqs. (6)-(7), root groups and verification beside
this run's values; closing the loop, and its proof on synthetic data when the config names one;
the figures; stage timings from the benchmark files; provenance."""
import base64
import csv
import glob
import html
import json
import os
import platform
import statistics
import string
import subprocess
import sys

import yaml

sys.path.insert(0, snakemake.scriptdir)
from html_tables import (TERM_NAMES, equation_text, fmt, outside_design, p_clause,  # noqa: E402
                         p_text, table)
from provenance import Job, atomic_output, engine_identity, utc_now  # noqa: E402
from report_calibration import calibration_section  # noqa: E402
from report_loop import loop_section  # noqa: E402
from report_synthetic import synthetic_section  # noqa: E402

job = Job(snakemake)
i, p = snakemake.input, snakemake.params
TERMS = ["1", "x1", "x2", "x1*x2", "x1^2", "x2^2"]
PAPER_TERMS = ["b0", "b1_x1", "b2_x2", "b12_x1x2", "b11_x1sq", "b22_x2sq"]


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def mean_sd(vals):
    if not vals:
        return "–"
    if len(vals) == 1:
        return fmt(vals[0])
    return f"{statistics.fmean(vals):.2f} ± {statistics.stdev(vals):.2f}"


measured = [r for r in read_csv(i.measured) if r["observable"] == p.response]
paper2 = read_csv(i.paper_table2)
rows = []
for c in p.containers:
    paper_v = [float(r["angle_deg"]) for r in paper2 if r["container"] == c]
    this_v = [float(r["value"]) for r in measured if r["container"] == c]
    rows.append([c, mean_sd(paper_v), len(paper_v), mean_sd(this_v), len(this_v),
                 " ".join(fmt(v) for v in this_v)])
table2 = table(["container", "paper mean ± sd", "n", f"{p.variety} measured.csv mean ± sd", "n",
                "values"], rows)

runs = read_csv(i.runs)
paper4 = read_csv(i.paper_table4)
FLANKS = ["cyl_x1_deg", "cyl_x2_deg", "cyl_y1_deg", "cyl_y2_deg"]
points = sorted({(float(r["static_friction"]), float(r["rolling_friction"])) for r in runs},
                key=lambda x: (-x[0], -x[1]))
rows = []
for s, rr in points:
    pr = next((r for r in paper4 if float(r["static_friction"]) == s and float(r["rolling_friction"]) == rr), None)
    row = [fmt(s, 2), fmt(rr, 2)]
    for c in p.containers:
        vals = [float(r[p.response]) for r in runs if r["container"] == c
                and float(r["static_friction"]) == s and float(r["rolling_friction"]) == rr]
        paper_v = None
        if pr is not None:
            paper_v = float(pr["box_deg"]) if c == "acrylic_box" else (
                statistics.fmean(float(pr[k]) for k in FLANKS) if c == "aluminium_cylinder" else None)
        row += [fmt(paper_v), mean_sd(vals)]
    rows.append(row)
head = ["μs", "μr"]
for c in p.containers:
    head += [f"{c} paper", f"{c} this run"]
table4 = table(head, rows, left=2)
replicates = max(sum(1 for r in runs if r["container"] == p.containers[0]
                     and (float(r["static_friction"]), float(r["rolling_friction"])) == pt) for pt in points)

fits = {c: json.load(open(path)) for c, path in zip(p.containers, i.fits)}
paper_eq = {r["container"]: r for r in read_csv(i.paper_equations)}
roots = json.load(open(i.roots))
box = roots["design_box"]
eq_html = [f"<p>Each container's angle is fitted as a full quadratic in x1 = μs, the kernel–kernel "
           f"static friction coefficient, and x2 = μr, the kernel–kernel rolling friction "
           f"coefficient, both in their own (uncoded) units over the design box μs "
           f"{box['x1'][0]:g}–{box['x1'][1]:g}, μr {box['x2'][0]:g}–{box['x2'][1]:g}; θ is the "
           f"repose angle (response <code>{html.escape(p.response)}</code>) in degrees. "
           "Outside the box the equations are extrapolations.</p>"]
for c, fit in fits.items():
    srf = fit["surface"]
    pe = paper_eq.get(c)
    rows = []
    for k, term in enumerate(TERMS):
        rows.append([TERM_NAMES[k] or "1", fmt(pe[PAPER_TERMS[k]]) if pe else "–",
                     fmt(srf["coefficients"][k]), fmt(srf["standard_errors"][k]),
                     p_text(srf["p_values"][k])])
    lof = srf.get("lack_of_fit")
    lof_txt = (f"lack of fit F({lof['df_lack_of_fit']}, {lof['df_pure_error']}) = {fmt(lof['f'])}, "
               f"{p_clause(lof['p'])}" if lof and lof.get("f") is not None else "lack-of-fit test: not available (no replicates)")
    lines = [f"this run: {equation_text('θ', srf['coefficients'])}"]
    if pe:
        lines.append(f"paper, Eq. ({pe['equation']}): "
                     + equation_text("θ", [pe[t] for t in PAPER_TERMS]))
    eq_html.append(f"<h3>{html.escape(c)} (Eq. {pe['equation'] if pe else '–'})</h3>"
                   + "".join(f"<p class=eq>{html.escape(line)}</p>" for line in lines)
                   + table(["term", "paper", "this run", "SE", "p"], rows)
                   + f"<p class=note>R² = {fmt(srf['r_squared'], 4)}, adjusted {fmt(srf['adjusted_r_squared'], 4)}, "
                     f"n = {srf['observations']} at {srf['distinct_points']} points; {lof_txt}.</p>")
equations = "\n".join(eq_html)

paper5 = read_csv(i.paper_table5)
ROW_NAMES = [("factor_a", "static_friction"), ("factor_b", "rolling_friction"),
             ("interaction", "interaction"), ("model", "model"), ("error", "error"),
             ("corrected_total", "corrected_total")]
an_html = []
for c, fit in fits.items():
    rows = []
    for key, name in ROW_NAMES:
        a = fit["anova"][key]
        pr = next((r for r in paper5 if r["container"] == c and r["source"] == name), {})
        rows.append([name.replace("_", " "), pr.get("df", "–"), fmt(pr.get("ss"), 3), pr.get("significance", "") or "",
                     a["df"], fmt(a["ss"], 3), fmt(a["ms"], 3), fmt(a["f"]), p_text(a["p"])])
    an_html.append(f"<h3>{html.escape(c)}</h3>" + table(
        ["source", "paper df", "paper SS", "paper sig.", "df", "SS", "MS", "F", "p"], rows))
anova = "\n".join(an_html)

paper_roots = read_csv(i.paper_roots)
rows = []
for g in range(max(len(roots["roots"]), len(paper_roots))):
    pr = paper_roots[g] if g < len(paper_roots) else None
    r = roots["roots"][g] if g < len(roots["roots"]) else None
    se = (r or {}).get("standard_errors") or [None, None]
    rows.append([g + 1,
                 f"({pr['static_friction']}, {pr['rolling_friction']})" if pr else "–", pr["admissible"] if pr else "–",
                 f"({fmt(r['x1'], 3)}, {fmt(r['x2'], 3)})" if r else "–",
                 f"{fmt(se[0], 3)}, {fmt(se[1], 3)}" if r else "–",
                 ("yes" if r["admissible"] else "no") if r else "–",
                 ("yes" if r["inside_design_box"] else "no") if r else "–",
                 fmt(r["condition_number"], 1) if r else "–"])
targets = "; ".join(f"{html.escape(t['container'])} {fmt(t['mean'])} ± {fmt(t['sd'])} (n = {t['n']})"
                    for t in roots["targets"])
root_html = (table(["group", "paper (μs, μr)", "paper kept", "this run (μs, μr)", "SE (μs, μr)",
                    "admissible", "inside design box", "condition"], rows)
             + "<p class=note>Groups are numbered as the paper prints them on the left and in roots.json's "
               "order (μs descending) on the right; the two need not pair up. Targets: " + targets + ".</p>")

ver = read_csv(i.verification)
paper_ver = read_csv(i.paper_verification)
rows, outside = [], 0
for r in ver:
    where = outside_design(r["static_friction"], r["rolling_friction"], box, short=True)
    outside += bool(where)
    rows.append([r["root_group"], f"({fmt(r['static_friction'], 3)}, {fmt(r['rolling_friction'], 3)})"
                 + (" <b class=bad title=\"outside the design box\">†</b>" if where else ""),
                 r["container"], r["n"], f"{fmt(r['simulated_mean'])} ± {fmt(r['simulated_sd'])}",
                 fmt(r["measured_mean"]), f"{fmt(r['error'])} ± {fmt(r['error_uncertainty'])}",
                 fmt(r["relative_error_percent"]),
                 f"<span class=bad>no: {html.escape(where)}</span>" if where else "yes"])
verification = (table(["group", "(μs, μr)", "container", "n", "simulated mean ± sd", "measured",
                       "error ± u", "error %", "inside design box"], rows, left=3)
                if rows else "<p class=bad>No admissible root group: nothing to verify.</p>")
if outside:
    verification += (f"<p class=note>† outside the design box (μs {box['x1'][0]:g}–{box['x1'][1]:g}, "
                     f"μr {box['x2'][0]:g}–{box['x2'][1]:g}): the root lies where the fitted "
                     "surfaces are extrapolated, so agreement there says little about them.</p>")
verification += "<h3>The paper's verification</h3>" + table(
    ["group", "(μs, μr)", "container", "angle", "error %"],
    [[r["group"], f"({r['static_friction']}, {r['rolling_friction']})", r["container"], r["angle_deg"],
      r["relative_error_percent"]] for r in paper_ver], left=3)

fig_html = []
for path in i.figures:
    name = os.path.splitext(os.path.basename(path))[0]
    num = p.figure_numbers.get(name, "")
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode()
    with open(path + ".manifest.json") as f:
        sha = json.load(f)["sha256"]
    cap = f"paper Figure {num}: " if num else ""
    fig_html.append(f'<figure id="fig-{name}"><img alt="{name}" src="data:image/png;base64,{data}">'
                    f"<figcaption>{cap}{html.escape(name.replace('_', ' '))} "
                    f"(<code>figures/{name}.png</code>, sha256 {sha[:12]}…)</figcaption></figure>")
figures = "\n".join(fig_html)

# Benchmarks of every finished job: benchmarks/<rule>[/<stage>]/<job>.tsv or benchmarks/<rule>.tsv
per_rule = {}
for b in sorted(glob.glob(os.path.join(p.benchmarks, "**", "*.tsv"), recursive=True)):
    rule = os.path.relpath(b, p.benchmarks).split(os.sep)[0].removesuffix(".tsv")
    if rule == "report":
        continue
    job.add_input(b)
    with open(b) as f:
        rec = next(csv.DictReader(f, delimiter="\t"))
    per_rule.setdefault(rule, []).append(float(rec["s"]))
ORDER = ["check_variety", "design", "prepare", "simulate", "measure", "collect_runs", "fit", "solve",
         "verify_design", "collect_verification", "loop", "ledger", "figures"]
rules_sorted = sorted(per_rule, key=lambda r: (ORDER.index(r) if r in ORDER else len(ORDER), r))
rows = [[r, len(per_rule[r]), fmt(sum(per_rule[r]), 1), fmt(statistics.fmean(per_rule[r]), 1),
         fmt(max(per_rule[r]), 1)] for r in rules_sorted]
rows.append(["all", sum(len(v) for v in per_rule.values()), fmt(sum(sum(v) for v in per_rule.values()), 1), "", ""])
timings = table(["rule", "jobs", "total s", "mean s", "max s"], rows)

eng = engine_identity(snakemake.input.engine)
try:
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], capture_output=True,
                           text=True).stdout.strip()
    wf_commit = commit + (" (with uncommitted changes)" if dirty else "")
except (OSError, subprocess.CalledProcessError):
    wf_commit = "unknown (not a git checkout)"
try:
    import snakemake as smk_mod
    smk_version = smk_mod.__version__
except Exception:  # noqa: BLE001 - the version is informative only
    smk_version = "unknown"
ledger = read_csv(i.ledger)
prov_rows = [["engine", html.escape(eng["path"])], ["engine version", eng["version"]],
             ["engine git commit", eng["git_commit"]], ["engine sha256", eng["sha256"]],
             ["engine measurement sha256", eng.get("measurement_sha256", "unknown")],
             ["engine simulation sha256", eng["simulation_sha256"]],
             ["workflow git commit", html.escape(wf_commit)], ["snakemake", smk_version],
             ["python", platform.python_version()], ["host", html.escape(platform.node())],
             ["simulations", f"{len(ledger)} (ledger.csv)"],
             ["engine wall time", f"{sum(float(r['wall_time_s']) for r in ledger):.1f} s over all simulations"],
             ["generated", utc_now()]]
provenance = (table(["", ""], prov_rows) + "<p class=note>Every artefact has a manifest beside it "
              "(<code>X.manifest.json</code>); check the tree with <code>repose audit " + html.escape(os.path.dirname(p.benchmarks))
              + "</code>.</p><h3>Configuration</h3><pre>"
              + html.escape(yaml.safe_dump(json.loads(json.dumps(dict(p.config))), sort_keys=False)) + "</pre>")

with open(i.discrepancy) as f:
    discrepancy = json.load(f)
with open(i.loop_summary) as f:
    loop_summary = json.load(f)
with open(i.loop_root) as f:
    loop_root = json.load(f)
loop = loop_section(discrepancy, read_csv(i.loop_table), loop_summary, loop_root, roots)

proof = proof_sha = None
if "proof" in i.keys():
    with open(i.proof) as f:
        proof = json.load(f)
    if os.path.exists(i.proof + ".manifest.json"):
        with open(i.proof + ".manifest.json") as f:
            proof_sha = json.load(f).get("sha256")
synthetic = synthetic_section(proof, i.get("proof"), i.get("proof_figure"), proof_sha)

with open(i.calibration) as f:
    calibration = calibration_section(json.load(f), runs, p.response, p.containers, paper4)

with open(i.template) as f:
    tpl = string.Template(f.read())
with open(i.style) as f:
    style = f.read()
page = tpl.substitute(variety=html.escape(p.variety), style=style, generated=utc_now(),
                      engine_version=eng["version"], engine_commit=eng["git_commit"], response=p.response,
                      replicates=replicates, table2=table2, table4=table4, equations=equations,
                      anova=anova, roots=root_html, verification=verification,
                      calibration=calibration, loop=loop,
                      synthetic=synthetic, figures=figures,
                      timings=timings, provenance=provenance)
with atomic_output(snakemake.output.html) as f:
    f.write(page)
job.finish()
