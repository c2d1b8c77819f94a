"""One recalibration round (repose_workflow/recalibration.py) on made-up discrepancies, as
rule recalibrate reads them: a step beyond the candidate's limit is clamped to it and
recorded; a step held in the design box is taken, its bounds recorded; a round whose runs fit
worse than its anchor's, or were not judged, is tried again at half the distance from the
anchor, with the standard errors of the fits it lies between; a round stops, adding no runs,
when nothing was chosen, the residual is within noise or the effect is no longer identifiable;
a switch is set on or off, never halved. tests/workflow/test_loop_rounds.sh runs the same
rounds through Snakemake, to the loop's summary."""
import math

import pytest

from repose_workflow import loop_points as lp
from repose_workflow.recalibration import recalibrate

CONTAINERS = ["acrylic_box", "aluminium_cylinder"]
ROOT = {"group": 2, "x1": 0.3, "x2": 0.05, "testable": True}
# size_std as the engine and loop_smoke.yaml's limit give it: 0 <= theta <= 0.3.
SIZE_STD = (0.0, 0.3)


def discrepancy(chi2, chosen="size_std", in_box=False, held_strength=False, p=0.01,
                augmented=True):
    """What the rule reads of a discrepancy.json: the chi^2 as it stands and the decision, and
    the candidate's fits: unbounded (size_std +0.5) and, in_box, held in the design box
    [0.1, 0.31] x [0.01, 0.09] (mu_s stops at 0.31; held_strength: size_std at its limit 0.3)."""
    aug = {"parameters": [{"parameter": "static_friction", "change": 0.02, "change_se": 0.01},
                          {"parameter": "rolling_friction", "change": -0.01, "change_se": 0.005},
                          {"parameter": "size_std", "change": 0.5, "change_se": 0.1}]}
    cand = {"parameter": "size_std", "augmented": aug if augmented else None}
    if in_box:
        cand["augmented_in_box"] = {"box": [0.1, 0.31, 0.01, 0.09], "parameters": [
            {"parameter": "static_friction", "change": 0.01, "change_se": 0.0, "at_bound": "upper"},
            {"parameter": "rolling_friction", "change": -0.01, "change_se": 0.006,
             "at_bound": None},
            {"parameter": "size_std", "change": 0.5, "change_se": 0.12, "at_bound": None}]}
        if held_strength:  # as `repose discrepancy --strength-range size_std=0,0.3` writes it
            cand["augmented_in_box"]["parameters"][2].update(change=0.3, at_bound="upper")
            cand["augmented_in_box"]["strength_range"] = {"lower": 0.0, "upper": 0.3, "from": 0.0}
    return {"inputs": {"alpha": 0.05},
            "chi_square": {"at_root": {"value": chi2, "dof": 2, "p": p},
                           "after_refit": {"value": chi2, "dof": 0, "p": None,
                                           "calibration_parameters": 2}},
            "candidates": [cand],
            "decision": {"outcome": "effect chosen" if chosen else "residual within noise",
                         "chosen": chosen, "verdict": "made up"}}


NOT_JUDGED = {"judged": False, "inputs": {"alpha": 0.05}, "chi_square": {"at_root": None},
              "candidates": [],
              "decision": {"outcome": "not judged", "chosen": None,
                           "verdict": "not judged: 1 of its runs left a measured observable "
                                      "unmeasured (x+: flat bed)"}}


def rounds(*discrepancies, switch=False, replicates=3):
    """Rounds 1, 2, ... made from discrepancies[0] (at the root), [1] (of round 1's runs), ...,
    each from the recalibrations before it, as the rule chains them."""
    recs, points = [], []
    for k in range(1, len(discrepancies) + 1):
        rec, pts = recalibrate(k, ROOT, list(discrepancies[:k]), list(recs),
                               strength_range=lambda name: SIZE_STD,
                               is_switch=lambda name: switch, variety="tiny",
                               containers=CONTAINERS, replicates=replicates)
        recs.append(rec)
        points.append(pts)
    return recs, points


def test_a_step_beyond_the_candidates_limit_is_clamped_to_it_and_recorded():
    (r1,), (design1,) = rounds(discrepancy(5.0, in_box=True))
    assert r1["added"]["theta"] == 0.3
    assert {"parameter": "size_std", "value": 0.5, "bound": 0.3} in r1["clamped"]
    assert design1 and all(d["effects"] == "size_std=0.3" for d in design1)


def test_the_step_held_in_the_design_box_is_taken_and_its_bound_recorded():
    (r1,), (design1,) = rounds(discrepancy(5.0, in_box=True))
    assert r1["step"] == "in the design box"
    assert r1["added"]["static_friction"] == pytest.approx(0.31, abs=1e-12)
    assert r1["added"]["static_friction_se"] == 0.0
    assert r1["held"] == [{"parameter": "static_friction", "bound": "upper", "value": 0.31,
                           "unbounded_change": 0.02}]
    assert all(d["static_friction"] == pytest.approx(0.31, abs=1e-12) for d in design1)


def test_a_round_moved_lays_out_its_runs_under_the_ids_of_the_config():
    (r1,), (design1,) = rounds(discrepancy(5.0, in_box=True))
    assert [d["run_id"] for d in design1] == lp.after_run_ids(CONTAINERS, 3, 1)
    runs = lp.after_runs("tiny", CONTAINERS, 3, 1)
    assert all(runs[d["run_id"]][3] == d["seed"] for d in design1)
    assert all((d["stage"], d["root_group"]) == ("after", 2) for d in design1)


def test_a_round_that_fits_worse_is_retried_at_half_the_distance_from_the_root():
    (r1, r2), (_, design2) = rounds(discrepancy(5.0, in_box=True), discrepancy(9.0))
    a2 = r2["added"]
    assert (a2["static_friction"], a2["rolling_friction"], a2["theta"]) == pytest.approx(
        (0.305, 0.045, 0.15), abs=1e-12)
    assert r2["damped"]["from_round"] == 0 and "made the fit worse" in r2["damped"]["why"]
    assert "chi2 of its runs 9 against 5" in r2["damped"]["why"]
    assert r2["start"]["x1"] == 0.3 and r2["start"]["theta"] == 0.0 and r2["stopped"] is None
    assert r2["anchor"] == {"round": 0, "chi_square": 5.0}
    assert design2 and all(d["effects"] == "size_std=0.15" for d in design2)
    assert all(d["static_friction"] == a2["static_friction"] for d in design2)


def test_the_damped_rounds_standard_errors_are_round_ones_and_unknown_for_a_held_mu_s():
    # Between the root (no fit) and round 1's fit, which held mu_s at the box's bound (se 0).
    (_, r2), _ = rounds(discrepancy(5.0, in_box=True), discrepancy(9.0))
    a2 = r2["added"]
    assert a2["static_friction_se"] is None
    assert (a2["rolling_friction_se"], a2["theta_se"]) == (0.006, 0.12)


def test_a_strength_held_in_its_range_by_the_step_in_the_box_is_held_not_clamped():
    (r1,), _ = rounds(discrepancy(5.0, in_box=True, held_strength=True))
    assert {"parameter": "size_std", "bound": "upper", "value": 0.3,
            "unbounded_change": 0.5} in r1["held"]
    assert r1["clamped"] == [] and r1["added"]["theta"] == pytest.approx(0.3, abs=1e-12)


def test_after_a_round_not_judged_the_next_goes_half_as_far_from_its_anchor():
    (_, r2), _ = rounds(discrepancy(5.0, in_box=True, held_strength=True), NOT_JUDGED)
    assert r2["damped"]["from_round"] == 0 and "not judged" in r2["damped"]["why"]
    assert r2["added"]["static_friction"] == pytest.approx(0.305, abs=1e-12)
    assert r2["added"]["theta"] == pytest.approx(0.15, abs=1e-12)


def test_a_damped_step_anchored_at_round_one_takes_the_larger_se_of_rounds_one_and_two():
    # Round 1's runs fit better than the verification (4 against 5), so round 2 steps on from
    # round 1 (unbounded: se 0.01, 0.005, 0.1); round 2's fit worse (6 against 4), so round 3
    # goes half as far from round 1, with the larger se of the two fits, round 1's held mu_s
    # counting for nothing.
    (r1, r2, r3), _ = rounds(discrepancy(5.0, in_box=True), discrepancy(4.0),
                             discrepancy(6.0))
    assert r2["damped"] is None and r2["start"]["x1"] == r1["added"]["static_friction"]
    assert r3["damped"]["from_round"] == 1
    a3 = r3["added"]
    assert (a3["static_friction_se"], a3["rolling_friction_se"], a3["theta_se"]) == \
        (0.01, 0.006, 0.12)
    assert a3["static_friction"] == pytest.approx(
        (r1["added"]["static_friction"] + r2["added"]["static_friction"]) / 2, abs=1e-12)


def test_nothing_chosen_at_the_root_stops_the_rounds_with_no_runs():
    (r1,), (design1,) = rounds(discrepancy(5.0, chosen=None))
    assert r1["stopped"] == "nothing chosen" and r1["added"] is None and design1 == []


def test_a_residual_within_noise_as_it_stands_stops_the_next_round():
    (_, r2), (_, design2) = rounds(discrepancy(5.0, in_box=True), discrepancy(1.0, p=0.6))
    assert r2["added"] is None and design2 == []
    assert r2["stopped"].startswith("round 1's residual is within noise as it stands: chi2 = 1")


def test_an_effect_no_longer_identifiable_stops_the_next_round():
    (_, r2), (_, design2) = rounds(discrepancy(5.0, in_box=True),
                                   discrepancy(4.0, augmented=False))
    assert r2["stopped"] == "'size_std' is not identifiable at round 1's point"
    assert r2["added"] is None and design2 == []


def test_a_switch_is_set_on_or_off_and_a_damped_step_keeps_it_as_it_was():
    # Unbounded, size_std +0.5 on a switch of range [0, 0.3]: past the middle, so on.
    (r1, r2), (design1, _) = rounds(discrepancy(5.0), discrepancy(9.0), switch=True)
    assert r1["added"]["theta"] == 0.3 and r1["clamped"] == []
    assert r2["damped"]["from_round"] == 0
    assert r2["added"]["theta"] == 0.3  # not halved
    assert r2["added"]["static_friction"] == pytest.approx((0.3 + 0.32) / 2, abs=1e-12)
    assert math.isclose(design1[0]["rolling_friction"], 0.04)
