"""Which recalibration rounds are kept (repose_workflow/recalibration_chain.py): the chi^2 a
discrepancy.json gives its runs, the anchor each round is judged against and whether its step
is kept, the round the loop ends with, and the standard errors of a damped round's point."""
import math

from repose_workflow import recalibration_chain as rc

INF = math.inf


def discrepancy(value):
    return {"chi_square": {"at_root": None if value is None else
                           {"value": value, "dof": 4, "p": 0.01},
                           "after_refit": {"value": 1.0, "dof": 2, "p": 0.6}}}


def test_runs_chi_square_is_the_chi_square_as_the_runs_stand():
    assert rc.runs_chi_square(discrepancy(12.5)) == 12.5
    assert rc.runs_chi_square(discrepancy(0.0)) == 0.0


def test_runs_not_judged_count_as_infinitely_bad():
    assert rc.runs_chi_square(discrepancy(None)) == INF


def test_no_rounds_have_no_anchors_and_nothing_kept():
    assert rc.anchors([]) == []
    assert rc.anchors([10.0]) == []
    assert rc.last_kept([]) is None
    assert rc.last_kept([10.0]) is None


def test_round_one_is_judged_against_the_root():
    assert rc.anchors([10.0, 5.0]) == [(0, True)]
    assert rc.anchors([10.0, 12.0]) == [(0, False)]
    # Kept only when strictly better: a step that changes nothing is not taken.
    assert rc.anchors([10.0, 10.0]) == [(0, False)]


def test_a_kept_round_becomes_the_anchor_of_the_next():
    assert rc.anchors([10.0, 5.0, 3.0, 1.0]) == [(0, True), (1, True), (2, True)]
    assert rc.anchors([10.0, 5.0, 7.0, 4.0]) == [(0, True), (1, False), (1, True)]


def test_a_rejected_round_is_retried_against_the_same_anchor_not_against_itself():
    # Round 3 (6) is better than the rejected round 2 (8) but not than its anchor, round 1 (5).
    assert rc.anchors([10.0, 5.0, 8.0, 6.0]) == [(0, True), (1, False), (1, False)]
    # Rounds 1 and 2 rejected against the root: round 3 is judged against the root too.
    assert rc.anchors([10.0, 12.0, 11.0, 9.5]) == [(0, False), (0, False), (0, True)]


def test_a_round_not_judged_is_never_kept_and_the_next_is_judged_against_its_anchor():
    assert rc.anchors([10.0, INF, 9.0]) == [(0, False), (0, True)]
    assert rc.anchors([10.0, 4.0, INF, INF, 3.0]) == [(0, True), (1, False), (1, False), (1, True)]
    assert rc.anchors([10.0, INF, INF]) == [(0, False), (0, False)]


def test_the_loop_ends_with_the_last_round_kept():
    assert rc.last_kept([10.0, 5.0]) == 1
    assert rc.last_kept([10.0, 5.0, 7.0]) == 1
    assert rc.last_kept([10.0, 5.0, 7.0, 4.0]) == 3
    # Not the last round, nor the best-looking rejected one.
    assert rc.last_kept([10.0, 12.0, 9.0, 11.0]) == 2
    assert rc.last_kept([10.0, 5.0, 8.0, 6.0]) == 1


def test_when_no_round_is_kept_the_loop_ends_with_none():
    assert rc.last_kept([10.0, 12.0]) is None
    assert rc.last_kept([10.0, 12.0, 10.0, INF]) is None
    assert rc.last_kept([10.0, INF, INF]) is None


def fit(mu_s, mu_r, theta, held=()):
    return {"added": {"effect": "size_std", "static_friction_se": mu_s,
                      "rolling_friction_se": mu_r, "theta_se": theta},
            "held": [{"parameter": h, "bound": "upper", "value": 0.5} for h in held]}


def test_a_damped_points_standard_errors_are_the_larger_of_its_fits():
    se = rc.line_search_se([fit(0.01, 0.004, 0.02), fit(0.03, 0.002, 0.01)], "size_std")
    assert se == {"static_friction": 0.03, "rolling_friction": 0.004, "size_std": 0.02}


def test_a_fit_holding_a_parameter_at_a_bound_gives_it_no_spread():
    se = rc.line_search_se([fit(0.0, 0.004, 0.02, held=["static_friction"]),
                            fit(0.01, 0.002, 0.05, held=["size_std"])], "size_std")
    # Round k - 1 held mu_s (its 0 does not count); the anchor held the strength.
    assert se == {"static_friction": 0.01, "rolling_friction": 0.004, "size_std": 0.02}


def test_a_parameter_no_fit_gave_a_spread_is_unknown_not_zero():
    se = rc.line_search_se([fit(0.0, 0.004, 0.02, held=["static_friction"])], "size_std")
    assert se["static_friction"] is None
    assert se == {"static_friction": None, "rolling_friction": 0.004, "size_std": 0.02}
    assert rc.line_search_se([], "cohesion") == {"static_friction": None,
                                                 "rolling_friction": None, "cohesion": None}


def test_a_fit_without_a_held_list_counts_for_every_parameter():
    f = fit(0.01, 0.004, 0.02)
    del f["held"]
    assert rc.line_search_se([f], "size_std") == {"static_friction": 0.01,
                                                  "rolling_friction": 0.004, "size_std": 0.02}


def test_full_scale_case_a_round_three_takes_the_larger_se_of_rounds_one_and_two():
    # Round 3 of the full-scale case a, a damped step between rounds 1 and 2, the second of
    # which held mu_r at its lower bound: mu_r's se is round 1's alone.
    round1 = {"added": {"static_friction_se": 0.083, "rolling_friction_se": 0.013,
                        "theta_se": 0.028}, "held": []}
    round2 = {"added": {"static_friction_se": 0.011, "rolling_friction_se": 0.0,
                        "theta_se": 0.012},
              "held": [{"parameter": "rolling_friction", "bound": "lower", "value": 0.01}]}
    assert rc.line_search_se([round2, round1], "aspect_scale") == {
        "static_friction": 0.083, "rolling_friction": 0.013, "aspect_scale": 0.028}
