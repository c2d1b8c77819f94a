"""The refinement's decisions (repose_workflow/refine_points.py): when a round is needed, its
window and grid, and the run ids its rules parse."""
import math

import pytest

from repose_workflow import refine_points as rp

REFINE = {"rounds": 3, "half_width": {"static_friction": 0.1, "rolling_friction": 0.02},
          "levels": 3, "replicates": 2, "static_friction_min": 0.02, "tolerance_u": 2}
DESIGN_BOX = [0.1, 0.5, 0.01, 0.09]


def verification(group, errors, u=1.0, x=(0.2, 0.05)):
    return [{"root_group": str(group), "container": c, "error": str(e),
             "error_uncertainty": str(u), "static_friction": str(x[0]),
             "rolling_friction": str(x[1])} for c, e in zip(["acrylic_box", "aluminium_cylinder"],
                                                             errors)]


def root(x1, x2, inside=True, kind="root", admissible=True):
    return {"x1": x1, "x2": x2, "inside_design_box": inside, "kind": kind,
            "admissible": admissible}


def test_verified_root_inside_the_box_needs_no_refinement():
    start = rp.paper_start([root(0.2, 0.05)], verification(1, [0.5, -1.9]), 2)
    assert start["why"] is None
    assert start["verified"]


def test_a_miss_beyond_tolerance_triggers_refinement():
    start = rp.paper_start([root(0.2, 0.05)], verification(1, [0.5, -2.4]), 2)
    assert not start["verified"]
    assert "2.40 combined uncertainties" in start["why"]


def test_a_root_outside_the_box_triggers_refinement_even_when_it_verifies():
    start = rp.paper_start([root(0.418, 0.405, inside=False)], verification(1, [0.1, 0.1]), 2)
    assert start["verified"]
    assert "outside the design box" in start["why"]


def test_the_closest_admissible_point_stands_in_and_is_refined():
    roots = [root(0.418, 0.405, inside=False), root(0.142, 0.01, kind="closest admissible point")]
    summary = verification(1, [31.4, 23.0], u=2.7) + verification(2, [0.38, -2.82], u=1.19)
    start = rp.paper_start(roots, summary, 2)
    assert start["group"] == 2  # the one inside the box is preferred, as the loop prefers it
    assert start["why"] == "no admissible root lies inside the design box"


def test_window_keeps_its_width_off_a_bound():
    w = rp.window([0.142, 0.01], [0.1, 0.02], 0.02, 0.5)
    assert w[0] == pytest.approx(0.042)
    assert w[1] == pytest.approx(0.242)
    assert w[2] == 0.0  # mu_r >= 0: shifted up, not cut
    assert w[3] == pytest.approx(0.04)
    w = rp.window([0.47, 0.05], [0.1, 0.02], 0.02, 0.5)
    assert (w[0], w[1]) == (pytest.approx(0.3), 0.5)


def test_grid_spans_the_window_mu_s_outermost():
    g = rp.grid([0.0, 0.2, 0.0, 0.04], 3)
    assert len(g) == 9
    assert g[0] == (0.0, 0.0)
    assert g[1] == (0.0, 0.02)
    assert g[-1] == (0.2, 0.04)


def test_run_ids_round_trip():
    pts = rp.grid_points("v", 2, rp.grid([0.1, 0.2, 0.0, 0.02], 3), ["acrylic_box"], 2)
    assert pts[0]["run_id"] == "acrylic_box-refine2-g1-1"
    assert rp.parse_run_id(pts[3]["run_id"]) == (2, "g", 2, 2)
    v = rp.verification_points("v", 3, (0.1, 0.0), ["aluminium_cylinder"], 5)
    assert v[4]["run_id"] == "aluminium_cylinder-refine3-v-5"
    assert rp.parse_run_id(v[4]["run_id"]) == (3, "v", None, 5)
    assert rp.parse_run_id("acrylic_box-s0.100-r0.010-1") is None
    assert rp.parse_run_id("acrylic_box-refine2-size_std-abcdef12-1") is None
    # Seeds differ between rounds, kinds and replicates, and never depend on the point.
    seeds = {p["seed"] for p in pts} | {q["seed"] for q in v}
    assert len(seeds) == len(pts) + len(v)


def state(**kw):
    s = {"x": [0.142, 0.0], "verified": False, "worst_z": 2.4, "rejected": False,
         "held_by_window": False, "half_width": [0.1, 0.02], "why": "misses"}
    s.update(kw)
    return s


def test_plan_ends_when_verified_or_rejected_or_spent():
    assert rp.next_plan(2, state(verified=True), REFINE, DESIGN_BOX, 0.5)["outcome"] == "verified"
    assert rp.next_plan(2, state(rejected=True), REFINE, DESIGN_BOX, 0.5)["outcome"] == "rejected"
    assert rp.next_plan(4, state(), REFINE, DESIGN_BOX, 0.5)["outcome"] == "not verified"
    assert rp.next_plan(1, state(), dict(REFINE, rounds=0), DESIGN_BOX, 0.5)["status"] == "done"


def test_plan_moves_when_held_and_halves_when_not():
    moved = rp.next_plan(2, state(held_by_window=True), REFINE, DESIGN_BOX, 0.5)
    assert moved["status"] == "refine"
    assert moved["half_width"] == [0.1, 0.02]
    closer = rp.next_plan(2, state(), REFINE, DESIGN_BOX, 0.5)
    assert closer["half_width"] == [0.05, 0.01]
    assert len(closer["grid"]) == 9
    first = rp.next_plan(1, state(half_width=None), REFINE, DESIGN_BOX, 0.5)
    assert first["half_width"] == [0.1, 0.02]


def test_verification_state_counts_the_worst_container():
    s = rp.verification_state(verification(1, [1.0, -3.0], u=1.5), 2)
    assert s["worst_z"] == pytest.approx(2.0)
    assert s["verified"]
    s = rp.verification_state(verification(1, [1.0, -3.1], u=1.5), 2)
    assert not s["verified"]
    assert rp.verification_state([], 2)["verified"] is False
    s = rp.verification_state(verification(1, [1.0, 1.0], u=float("nan")), 2)
    assert math.isinf(s["worst_z"])
