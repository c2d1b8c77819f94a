"""The report's helpers that a reviewer reads the page by: one p-value format everywhere, units
chosen for the quantity, points outside the design marked, one verdict colour rule (a section's
headline takes its worst finding's colour), the page template's escaping, and the figures'
legibility check."""
import copy
import csv
import json
import os
import re

import pytest
from markupsafe import Markup

from repose_workflow.figure_style import MIN_PT, REPORT_WIDTH_PX, legibility_problems, plt
from repose_workflow.html_tables import engine_text, outside_mark, p_text, value_se, worst
from repose_workflow.report_calibration import calibration_findings, calibration_section
from repose_workflow.report_loop import loop_findings, loop_section
from repose_workflow.report_page import render_page, table, verdict_line
from repose_workflow.report_synthetic import synthetic_findings, synthetic_section

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
EVIDENCE = os.path.join(ROOT, "studies", "longdan5-calibration", "evidence", "results", "longdan5")
BOX = {"x1": [0.1, 0.5], "x2": [0.01, 0.09]}
ADMISSIBLE = {"x1_lower_exclusive": 0.0, "x1_upper_exclusive": 0.5, "x2_lower_inclusive": 0.0}
CLASS = re.compile(r"<(?:p|strong|b) class=(ok|caution|bad)>")


def load(name):
    with open(os.path.join(EVIDENCE, name)) as f:
        return json.load(f)


def read_csv(name):
    with open(os.path.join(EVIDENCE, name)) as f:
        return list(csv.DictReader(f))


def headline_class(section_html):
    """The colour class of a section's first verdict, and of every coloured verdict after it."""
    found = CLASS.findall(section_html)
    assert found, "the section has no coloured verdict"
    return found[0], found[1:]


def loop(outcome="residual within noise", kind="closest admissible point", x1=0.4999999996,
         x2=0.0446, summary_outcome=None, p=0.14, error_split=(), residuals=()):
    d = {"decision": {"outcome": outcome, "verdict": "chi2 = 3.1 on 2 dof (p = 0.21) +/- alpha",
                      "candidate_threshold": 0.0167},
         "residuals": list(residuals),
         "chi_square": {"at_root": {"value": 32.0, "dof": 8, "p": 0.0004},
                        "after_refit": {"value": 15.6, "dof": 6, "p": p}},
         "base_refit": {"aic": 19.6, "method": "linear"}, "calibration": [],
         "error_split": list(error_split), "candidates": [], "unmeasured_candidates": []}
    s = {"root": {"group": 3, "x1": x1, "x2": x2}, "added": None, "rounds": [],
         "outcome": summary_outcome or outcome, "clamped": None, "kept_round": None,
         "held_out_rms_normalised_error": {"before": 4.754, "after": 4.754, "ratio": 1.0}}
    roots = {"design_box": BOX, "admissible": ADMISSIBLE}
    choice = {"kind": kind, "why_no_sensitivities": ""}
    return d, s, choice, roots


# -- p-values -----------------------------------------------------------------------------------

@pytest.mark.parametrize("p, text", [(0.0068, "0.0068"), (0.0099, "0.0099"), (0.012, "0.012"),
                                     (0.00025, "< 0.001")])
def test_p_below_001_keeps_two_figures_so_it_stays_apart_from_a_threshold(p, text):
    assert p_text(p) == text


def test_the_loop_section_prints_small_p_as_below_0001_never_as_zero_or_e_notation():
    d, s, choice, roots = loop(kind="root", x1=0.3, x2=0.05, p=4.1e-11)
    out = loop_section(d, [], s, choice, roots)
    assert "p < 0.001" in out
    assert "0.000" not in out and "e-0" not in out and "e-1" not in out


def test_engine_sentences_in_the_reports_notation():
    # HTML-escaped: the sentences go into the page as they are
    assert engine_text("chi^2 = 15.6 on 1 dof, p = < 0.001") == "χ² = 15.6 on 1 dof, p &lt; 0.001"
    assert engine_text("chi2 3.47e-33 (p = 0.00025 < alpha/K), AIC 45.6 -> 4, 0.27 +/- 0.04") == \
        "χ² 3.47e-33 (p = 0.00025 &lt; α/K), AIC 45.6 → 4, 0.27 ± 0.04"
    assert engine_text("(p = 0.0905) >= alpha = 0.05") == "(p = 0.0905) ≥ α = 0.05"
    assert engine_text("fix one combination of mu_s, mu_r; rolling_friction held") == \
        "fix one combination of μs, μr; μr held"


def test_the_calibration_verdict_never_says_p_equals_less_than():
    out = calibration_section(load("calibration.json"), read_csv("runs.csv"), "angle",
                              ["acrylic_box", "aluminium_cylinder"],
                              read_csv_paper("table4_simulated_angles.csv"), BOX)
    assert "p = <" not in out and "p = &lt;" not in out
    assert "chi^2" not in out


def read_csv_paper(name):
    with open(os.path.join(ROOT, "data", "paper", name)) as f:
        return list(csv.DictReader(f))


# -- units --------------------------------------------------------------------------------------

def test_the_error_split_of_a_length_is_in_mm_not_metres_with_two_decimals():
    residual = {"container": "aluminium_cylinder", "observable": "height", "unit": "m",
                "measured": {"mean": 0.0561, "sd": 0.0004, "n": 5},
                "simulated": {"mean": 0.0549, "sd": 0.0006, "n": 5},
                "residual": 0.0012, "se": 0.0003, "z": 4.0}
    split = {"container": "aluminium_cylinder", "observable": "height", "residual": 0.0012,
             "surrogate_error": 0.0004, "surrogate_error_se": 0.0002, "rest": 0.0008,
             "rest_se": 0.0003}
    d, s, choice, roots = loop(kind="root", x1=0.3, x2=0.05, error_split=[split],
                               residuals=[residual])
    out = loop_section(d, [], s, choice, roots)
    split_table = out.split("Error split")[1].split("</table>")[0]
    assert "<td class=l>mm</td>" in split_table
    assert "0.00 ± 0.00" not in split_table
    assert "0.40 ± 0.20" in split_table and "0.80 ± 0.30" in split_table
    assert "56.10 ± 0.40" in out  # the residual table too


@pytest.mark.parametrize("v, se, text", [(48611.8762, 7365.4303, "48600 ± 7400"),
                                         (0.2676, 0.0405, "0.268 ± 0.041"),
                                         (6.5194, 0.9878, "6.52 ± 0.99"), (12.5, 1.5, "12.5 ± 1.5"),
                                         (2.0, None, "2"), (None, 1.0, "–")])
def test_a_fitted_value_carries_the_digits_its_error_supports(v, se, text):
    assert value_se(v, se) == text


# -- outside the design -------------------------------------------------------------------------

def test_outside_mark_only_for_a_point_outside():
    assert outside_mark("") == ""
    mark = outside_mark("μr 0.29 > 0.09")
    assert "†" in mark and "class=bad" in mark and "μr 0.29 &gt; 0.09" in mark


def test_a_final_point_outside_the_design_box_is_marked_in_the_calibration_section():
    cal = load("calibration.json")  # final point μs 0.078: below the design's 0.1
    runs, paper4 = read_csv("runs.csv"), read_csv_paper("table4_simulated_angles.csv")
    containers = ["acrylic_box", "aluminium_cylinder"]
    out = calibration_section(cal, runs, "angle", containers, paper4, BOX)
    assert "outside the design box (μs 0.078 below the design's 0.1–0.5)" in out
    assert "Verification at the final point (outside the design box)" in out
    assert "†" in out.split("Verification at the final point")[0]
    inside = copy.deepcopy(cal)
    inside["final"]["x1"], inside["final"]["x2"] = 0.3, 0.05
    out = calibration_section(inside, runs, "angle", containers, paper4, BOX)
    assert "outside the design box" not in out.split("Refinement rounds")[0]


def test_the_loops_point_outside_the_design_box_is_said_to_be():
    d, s, choice, roots = loop(kind="refined calibration", x1=0.078, x2=0.0897)
    choice["group"] = 1
    assert "outside the design box (μs 0.078 below the design's 0.1–0.5)" in \
        loop_section(d, [], s, choice, roots)
    d, s, choice, roots = loop(kind="root", x1=0.3, x2=0.05)
    assert "outside the design box" not in loop_section(d, [], s, choice, roots)


# -- one verdict colour rule --------------------------------------------------------------------

def test_worst_orders_ok_caution_bad_and_refuses_unknown_names():
    assert worst(["ok", "caution", "ok"]) == "caution"
    assert worst(["caution", "bad", "ok"]) == "bad"
    assert worst(["ok", None]) == "ok"
    assert worst([]) is None
    with pytest.raises(ValueError):
        worst(["ok", "green"])


def test_within_noise_on_the_designs_edge_is_not_green_above_its_caution():
    d, s, choice, roots = loop()
    out = loop_section(d, [], s, choice, roots)
    first, rest = headline_class(out)
    assert "Weak evidence" in out
    assert first == "caution" and "caution" in rest
    assert first == worst([first] + rest)


def test_within_noise_at_a_root_is_green():
    d, s, choice, roots = loop(kind="root", x1=0.3, x2=0.05)
    first, rest = headline_class(loop_section(d, [], s, choice, roots))
    assert first == "ok" and rest == []


def test_an_effect_chosen_whose_repair_is_rejected_is_red():
    d, s, choice, roots = loop(outcome="effect chosen", kind="root", x1=0.3, x2=0.05,
                               summary_outcome="repair rejected")
    out = loop_section(d, [], s, choice, roots)
    first, rest = headline_class(out)
    assert "Repair rejected" in out and first == "bad"
    assert [lv for lv, _ in loop_findings(d, s, choice, roots)] == ["ok", "bad"]


@pytest.mark.parametrize("outcome", ["untestable", "not identifiable", "unexplained residual"])
def test_a_loop_outcome_that_is_not_good_news_is_red(outcome):
    d, s, choice, roots = loop(outcome=outcome, kind="root", x1=0.3, x2=0.05)
    assert headline_class(loop_section(d, [], s, choice, roots))[0] == "bad"


def test_every_section_headline_is_its_worst_finding():
    cal = load("calibration.json")
    assert calibration_findings(cal)[0][0] == "bad"  # rejected
    runs, paper4 = read_csv("runs.csv"), read_csv_paper("table4_simulated_angles.csv")
    out = calibration_section(cal, runs, "angle", ["acrylic_box", "aluminium_cylinder"], paper4, BOX)
    assert headline_class(out)[0] == "bad"
    verified = dict(cal, outcome="verified")
    assert calibration_findings(verified) == [("ok", "verified")]
    assert calibration_findings(dict(cal, outcome="something new"))[0][0] == "bad"


def proof(passes=True, pooled_p=0.4, consistent=True):
    return {"pass": passes, "held_out_ratio_max": 0.5, "cases": [], "effects": {},
            "null_draws": {"cases": 4, "flagged": ["n1"], "p_at_least_flagged": 0.19, "alpha": 0.05,
                           "consistent_with_alpha": consistent, "pass": consistent,
                           "pooled_gate_chi_square": {"value": 30.0, "dof": 24, "p": pooled_p}}}


def test_a_passing_proof_whose_null_gate_runs_high_is_not_green():
    assert headline_class(synthetic_section(proof()))[0] == "ok"
    high = proof(pooled_p=0.01)
    out = synthetic_section(high)
    assert "runs high on null data" in out
    assert headline_class(out)[0] == "bad"
    assert worst(lv for lv, _ in synthetic_findings(high)) == "bad"
    assert synthetic_findings(None) == []


def test_the_pages_verdict_list_takes_each_sections_worst_finding():
    line = verdict_line("Closing the loop", "loop",
                        [("ok", "residual within noise"), ("caution", "weak evidence")])
    assert line["severity"] == "caution"
    assert line["headline"] == "residual within noise" and line["cautions"] == ["weak evidence"]
    with pytest.raises(ValueError):
        verdict_line("Calibration", "calibration", [])


# -- the page template --------------------------------------------------------------------------

def page_context(**over):
    t = table(["a", "b"], [["x", "1"]])
    ctx = dict(variety="v", style=Markup(""), generated="now", engine_version="0", engine_commit="c",
               response="angle", replicates=1, box={"x1": ["0.1", "0.5"], "x2": ["0.01", "0.09"]},
               verdicts=[verdict_line("Calibration", "calibration", [("bad", "rejected")])],
               table2=t, fill_check="500 kernels fill to 56.5 mm", table4=t, equations=[], anova=[], roots=t, targets="", verification=t,
               verification_outside=0, paper_verification=t, calibration=Markup("<p>cal</p>"),
               loop=Markup("<p>loop</p>"), synthetic=Markup(""), figures=[], timings=t,
               provenance=t, results_dir="results/v", config_yaml="a: 1\n")
    ctx.update(over)
    return ctx


TEMPLATE = os.path.join(ROOT, "report", "template.html")


def test_the_template_escapes_text_and_keeps_markup():
    page = render_page(TEMPLATE, **page_context(
        variety="<script>x</script>", table2=table(["h"], [["a < b"], [Markup("<b>ok</b>")]]),
        calibration=Markup("<p class=bad>cal</p>")))
    assert "<script>x</script>" not in page and "&lt;script&gt;" in page
    assert "<td class=l>a &lt; b</td>" in page and "<td class=l><b>ok</b></td>" in page
    assert "<p class=bad>cal</p>" in page
    assert '<li class="bad"><a href="#calibration">Calibration</a>: <strong>rejected</strong>' in page


def test_the_template_refuses_a_missing_value():
    ctx = page_context()
    del ctx["targets"]
    with pytest.raises(Exception, match="targets"):
        render_page(TEMPLATE, **ctx)


# -- figures ------------------------------------------------------------------------------------

def test_legibility_flags_small_text_and_a_figure_wider_than_the_report():
    fig, ax = plt.subplots(figsize=(5, 3))
    ax.set_title("fine")
    assert legibility_problems(fig) == []
    ax.annotate("tiny", (0.5, 0.5), fontsize=MIN_PT - 2)
    problems = legibility_problems(fig)
    assert len(problems) == 1 and "'tiny'" in problems[0]
    assert any("px wide" in q for q in legibility_problems(fig, REPORT_WIDTH_PX + 50))
    hidden = fig.add_subplot(2, 2, 4)
    hidden.set_title("unseen", fontsize=4)
    hidden.set_visible(False)
    assert len(legibility_problems(fig)) == 1  # a hidden panel's text is not shown
    plt.close(fig)
