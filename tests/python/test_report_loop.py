"""The report's closing-the-loop section (repose_workflow/report_loop.py) on
made-up inputs. It warns when "within noise" is weak evidence: a loop worked at the closest
admissible point of the design box (no root inside it) can see a hidden effect absorbed by
mu_s, mu_r at the end of their range (power-study draw p5, studies/power-smoke). At p5's mu_s
0.5 (less the solver's inset), which is also the admissible limit (corn's mu_s < 0.5), it does
not advise extending the design past it but says the need is itself a sign; at mu_r's upper
bound 0.09, a design bound only, it advises extending the design. At a closest point inside the
box (p6's (0.34, 0.047): no exact root, nowhere near a bound), at a root on the edge, or with an
effect chosen, it says nothing. Its rounds table names a step held in the box, a round whose runs
could not all be measured, a candidate whose probes fell short, a damped round's unknown se and a
kept round's bound."""
from repose_workflow.report_loop import loop_section

HELD_ROUND = {"round": 1, "start": {"x1": 0.244, "x2": 0.048, "theta": 0.0},
              "added": {"static_friction": 0.383, "rolling_friction": 0.01, "theta": 0.272},
              "chi_square_of_runs": 11.8, "held_out_rms_normalised_error": 1.22, "kept": True,
              "stopped": None, "damped": None,
              "held": [{"parameter": "rolling_friction", "bound": "lower", "value": 0.01,
                        "unbounded_change": -0.2656}]}


def section(kind, outcome, x1=0.4999999996, x2=0.0446, rounds=(), unmeasured=(), added=None,
            kept_round=None):
    gate = {"value": 15.6, "dof": 6, "p": 0.14}
    d = {"decision": {"outcome": outcome, "verdict": "made up", "candidate_threshold": 0.0167},
         "residuals": [], "chi_square": {"at_root": {"value": 32.0, "dof": 8, "p": 9e-5},
                                         "after_refit": gate},
         "base_refit": {"aic": 19.6, "method": "linear"}, "calibration": [], "error_split": [],
         "candidates": [], "unmeasured_candidates": list(unmeasured)}
    s = {"root": {"group": 3, "x1": x1, "x2": x2}, "added": added, "rounds": list(rounds),
         "outcome": outcome, "clamped": None, "kept_round": kept_round,
         "held_out_rms_normalised_error": {"before": 4.754, "after": 4.754, "ratio": 1.0}}
    roots = {"design_box": {"x1": [0.1, 0.5], "x2": [0.01, 0.09]},
             "admissible": {"x1_lower_exclusive": 0.0, "x1_upper_exclusive": 0.5,
                            "x2_lower_inclusive": 0.0}}
    return loop_section(d, [], s, {"kind": kind, "why_no_sensitivities": ""}, roots)


def test_within_noise_at_the_materials_limit_on_the_box_edge_is_weak_evidence_and_a_sign():
    edge = section("closest admissible point", "residual within noise")
    assert "Weak evidence" in edge and "off by 4.75 measured sds" in edge
    assert "μs at the design's upper bound 0.5 (the limit the material allows):" in edge
    assert "beyond what the material allows are themselves a sign" in edge
    assert "Extend" not in edge


def test_within_noise_at_a_design_bound_only_advises_extending_the_design():
    design_edge = section("closest admissible point", "residual within noise", 0.3, 0.09)
    assert "μr at the design's upper bound 0.09:" in design_edge
    assert "Extend the design to μr above 0.09, or measure" in design_edge
    assert "material allows" not in design_edge


def test_no_weak_evidence_inside_the_box_at_a_root_or_with_an_effect_chosen():
    assert "Weak evidence" not in section("closest admissible point", "residual within noise",
                                          0.3397, 0.0475)
    assert "Weak evidence" not in section("root", "residual within noise")
    assert "Weak evidence" not in section("closest admissible point", "effect chosen")


def test_a_round_held_in_the_box_says_so_with_the_unbounded_step():
    held = section("root", "effect chosen", 0.244, 0.048, rounds=[HELD_ROUND])
    assert "held at μr = 0.01 (unbounded step: -0.266)" in held
    assert "its runs not judged" not in held


def test_a_round_whose_runs_could_not_all_be_measured_says_so_with_the_reason():
    not_judged = section("root", "effect chosen", 0.244, 0.048, rounds=[dict(
        HELD_ROUND, chi_square_of_runs=None, held_out_rms_normalised_error=None, kept=False,
        held=[], not_judged={"why": "not judged: 1 of its runs left a measured observable "
                                    "unmeasured (x: flat)", "unmeasured": []})])
    assert ("its runs not judged: 1 of its runs left a measured observable unmeasured (x: flat)"
            in not_judged)


def test_a_candidate_whose_probes_fell_short_is_named_with_the_reason():
    short = section("root", "residual within noise", 0.3, 0.05, unmeasured=[{
        "parameter": "cohesion", "delta": 20000.0, "pairs": [2, 1],
        "reason": "sens.csv: field 'angle': parameter 'cohesion', container "
                  "'aluminium_cylinder': 1 common-seed pair(s) with this observable"}])
    assert ("Not scored, because their probes could not all be measured: cohesion "
            "(sens.csv: field &#x27;angle&#x27;" in short)
    assert "No sensitivity runs" not in short
    assert "Not scored" not in section("root", "residual within noise")


def test_a_damped_rounds_unknown_se_is_printed_as_unknown():
    # write_recalibration.py: None where no fit gave the parameter a spread.
    damped = section("root", "effect chosen", 0.39, 0.01, added={
        "effect": "aspect_scale", "theta": 0.3368, "theta_se": 0.028, "static_friction": 0.2733,
        "static_friction_se": 0.083, "rolling_friction": 0.0313, "rolling_friction_se": None})
    assert "θ = 0.3368 ± 0.028, μs = 0.2733 ± 0.083, μr = 0.0313 ± –" in damped


def test_a_kept_rounds_bound_is_printed_as_held_not_plus_minus_zero():
    held_kept = section("root", "effect chosen", 0.244, 0.048, kept_round=1, added={
        "effect": "size_std", "theta": 0.272, "theta_se": 0.03, "static_friction": 0.383,
        "static_friction_se": 0.02, "rolling_friction": 0.01, "rolling_friction_se": 0.0},
        rounds=[HELD_ROUND])
    assert "θ = 0.272 ± 0.03, μs = 0.3830 ± 0.02, μr = 0.0100 (held at its bound)" in held_kept
