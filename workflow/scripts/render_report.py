"""Rule report: results/<variety>/report/index.html, one self-contained page (images embedded,
style inlined): the paper's Tables 2, 4, 5, Eqs. (6)-(7), root groups and verification beside
this run's values; closing the loop, and its proof on synthetic data when the config names one;
the figures; stage timings from the benchmark files; provenance.

The page is the jinja2 template report/template.html, rendered with autoescape on: this script
gathers the values as text (tables as head, rows and the number of left-aligned label columns)
and the template escapes them. The closing-the-loop, calibration and synthetic-proof sections
are HTML fragments made by their own modules (report_loop, report_calibration,
report_synthetic), which escape what they take from artefacts, and are passed as Markup."""
import base64
import csv
import glob
import json
import os
import platform
import statistics
import subprocess
import sys

import yaml
from markupsafe import Markup

sys.path.insert(0, snakemake.scriptdir)
from repose_workflow.html_tables import (OUTSIDE_MARK, TERM_NAMES, equation_text, fmt, outside_design,  # noqa: E402
                         p_clause, p_text)
from repose_workflow.provenance import Job, atomic_output, engine_identity, utc_now  # noqa: E402
from repose_workflow.report_calibration import calibration_findings, calibration_section  # noqa: E402
from repose_workflow.report_loop import loop_findings, loop_section  # noqa: E402
from repose_workflow.report_page import render_page, table, verdict_line  # noqa: E402
from repose_workflow.report_synthetic import synthetic_findings, synthetic_section  # noqa: E402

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
box_text = {k: [f"{v:g}" for v in box[k]] for k in ("x1", "x2")}
# Eqs. (6)-(7): x1 = mu_s and x2 = mu_r in their own units (repose fit regresses on the design's
# values as they are; docs/analysis.md), so the coefficients apply to the raw coefficients.
equations = []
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
    short = c.split("_")[-1]  # θ_box, θ_cylinder

    def line(who, coefficients):
        rhs = equation_text("θ", coefficients).split(" = ", 1)[1]
        return Markup("{}: θ<sub>{}</sub> = {}").format(who, short, rhs)
    lines = [line("this run", srf["coefficients"])]
    if pe:
        lines.append(line(f"paper, Eq. ({pe['equation']})", [pe[t] for t in PAPER_TERMS]))
    equations.append({"container": c, "number": pe["equation"] if pe else "–", "lines": lines,
                      "terms": table(["term", "paper", "this run", "SE", "p"], rows),
                      "r2": fmt(srf["r_squared"], 4), "r2_adjusted": fmt(srf["adjusted_r_squared"], 4),
                      "n": srf["observations"], "points": srf["distinct_points"],
                      "lack_of_fit": lof_txt})

paper5 = read_csv(i.paper_table5)
ROW_NAMES = [("factor_a", "static_friction"), ("factor_b", "rolling_friction"),
             ("interaction", "interaction"), ("model", "model"), ("error", "error"),
             ("corrected_total", "corrected_total")]
anova = []
for c, fit in fits.items():
    rows = []
    for key, name in ROW_NAMES:
        a = fit["anova"][key]
        pr = next((r for r in paper5 if r["container"] == c and r["source"] == name), {})
        rows.append([name.replace("_", " "), pr.get("df", "–"), fmt(pr.get("ss"), 3), pr.get("significance", "") or "",
                     a["df"], fmt(a["ss"], 3), fmt(a["ms"], 3), fmt(a["f"]), p_text(a["p"])])
    anova.append({"container": c, "table": table(
        ["source", "paper df", "paper SS", "paper sig.", "df", "SS", "MS", "F", "p"], rows)})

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
targets = "; ".join(f"{t['container']} {fmt(t['mean'])} ± {fmt(t['sd'])} (n = {t['n']})"
                    for t in roots["targets"])
root_table = table(["group", "paper (μs, μr)", "paper kept", "this run (μs, μr)", "SE (μs, μr)",
                    "admissible", "inside design box", "condition"], rows)

ver = read_csv(i.verification)
paper_ver = read_csv(i.paper_verification)
rows, outside = [], 0
for r in ver:
    where = outside_design(r["static_friction"], r["rolling_friction"], box, short=True)
    outside += bool(where)
    point = f"({fmt(r['static_friction'], 3)}, {fmt(r['rolling_friction'], 3)})"
    rows.append([r["root_group"],
                 Markup("{} <b class=bad title=\"outside the design box: {}\">{}</b>").format(
                     point, where, OUTSIDE_MARK) if where else point,
                 r["container"], r["n"], f"{fmt(r['simulated_mean'])} ± {fmt(r['simulated_sd'])}",
                 fmt(r["measured_mean"]), f"{fmt(r['error'])} ± {fmt(r['error_uncertainty'])}",
                 fmt(r["relative_error_percent"]),
                 Markup("<span class=bad>no: {}</span>").format(where) if where else "yes"])
verification = table(["group", "(μs, μr)", "container", "n", "simulated mean ± sd", "measured",
                      "error ± u", "error %", "inside design box"], rows, left=3)
paper_verification = table(
    ["group", "(μs, μr)", "container", "angle", "error %"],
    [[r["group"], f"({r['static_friction']}, {r['rolling_friction']})", r["container"], r["angle_deg"],
      r["relative_error_percent"]] for r in paper_ver], left=3)

figures = []
for path in i.figures:
    name = os.path.splitext(os.path.basename(path))[0]
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode()
    with open(path + ".manifest.json") as f:
        sha = json.load(f)["sha256"]
    figures.append({"name": name, "number": p.figure_numbers.get(name, ""), "data": data,
                    "sha256": sha, "title": name.replace("_", " ")})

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
ORDER = ["check_variety", "fill_height", "design", "prepare", "simulate", "measure", "collect_runs", "fit", "solve",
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
prov_rows = [["engine", eng["path"]], ["engine version", eng["version"]],
             ["engine git commit", eng["git_commit"]], ["engine sha256", eng["sha256"]],
             ["engine measurement sha256", eng.get("measurement_sha256", "unknown")],
             ["engine simulation sha256", eng["simulation_sha256"]],
             ["workflow git commit", wf_commit], ["snakemake", smk_version],
             ["python", platform.python_version()], ["host", platform.node()],
             ["simulations", f"{len(ledger)} (ledger.csv)"],
             ["engine wall time", f"{sum(float(r['wall_time_s']) for r in ledger):.1f} s over all simulations"],
             ["generated", utc_now()]]
provenance = table(["", ""], prov_rows)
config_yaml = yaml.safe_dump(json.loads(json.dumps(dict(p.config))), sort_keys=False)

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

with open(i.fill) as f:
    fill = json.load(f)
fill_check = (f"{fill['count']} kernels poured into the {fill['container']} at the variety's "
              f"volume scales fill to {fill['fill_height_m'] * 1e3:.1f} mm")
if "target_height_m" in fill:
    fill_check += (f" against the target {fill['target_height_m'] * 1e3:.1f} mm: "
                   + ("within" if fill["within_tolerance"] else "outside")
                   + f" {fill['tolerance']:.0%}"
                   + ("." if fill["within_tolerance"] else
                      "; redo the fill-height calibration (volume_scale_for_target in "
                      "checks/fill_height.json)."))
else:
    fill_check += "; variety.json gives no fill_calibration target, so nothing is checked."

with open(i.calibration) as f:
    cal_doc = json.load(f)
calibration = calibration_section(cal_doc, runs, p.response, p.containers, paper4, box)

# The page's verdict list: each section's verdict in the colour of its worst finding, the same
# rule the sections' own headlines follow.
verdicts = [verdict_line("Calibration", "calibration", calibration_findings(cal_doc)),
            verdict_line("Closing the loop", "loop",
                         loop_findings(discrepancy, loop_summary, loop_root, roots))]
if proof is not None:
    verdicts.append(verdict_line("The loop on synthetic data", "synthetic",
                                 synthetic_findings(proof)))

with open(i.style) as f:
    style = f.read()
page = render_page(
    i.template,
    variety=p.variety, style=Markup(style), generated=utc_now(), engine_version=eng["version"],
    engine_commit=eng["git_commit"], response=p.response, replicates=replicates, box=box_text,
    verdicts=verdicts, table2=table2, fill_check=fill_check, table4=table4, equations=equations, anova=anova,
    roots=root_table, targets=targets, verification=verification,
    verification_outside=outside, paper_verification=paper_verification,
    calibration=Markup(calibration), loop=Markup(loop), synthetic=Markup(synthetic),
    figures=figures, timings=timings, provenance=provenance,
    results_dir=os.path.dirname(p.benchmarks), config_yaml=config_yaml)
with atomic_output(snakemake.output.html) as f:
    f.write(page)
job.finish()
