"""Sequential refinement of the calibration (docs/analysis.md, "Refinement").

The paper's calibration fits one quadratic per container over a 3 x 3 design and solves the two
surfaces for the measured angles. When the answer lies outside that design, when no admissible
root exists, or when the root's direct simulation misses a measured mean, the design-wide
quadratic is the wrong tool there: it is an extrapolation, or too stiff to follow the response
near the answer. Each round of refinement therefore runs a small grid around the best admissible
point so far, fits a quadratic to the runs inside that local window only (a surface fitted
where it is used bends as the response does, and the window keeps the old far-away points from
pulling it), solves the bounded two-angle calibration there, and verifies the new point by
direct simulation.

Run ids are fixed patterns, their points are read from the round's files when the run file is
prepared: ``<container>-refine<k>-g<j>-<replicate>`` for grid point j of round k and
``<container>-refine<k>-v-<replicate>`` for round k's verification. A round's grid is laid out
by its plan (checkpoint refine_plan), which also says whether the round is needed at all.
"""
import math

from .design_points import seed_for

REFINE_FIELDS = ["run_id", "stage", "container", "static_friction", "rolling_friction",
                 "replicate", "seed", "root_group"]


def verification_state(rows, tolerance):
    """rows: one verification.csv row per container (error, error_uncertainty). The state of a
    verified point: the largest |error| / u, and whether every container is within tolerance."""
    worst = 0.0
    for r in rows:
        u = float(r["error_uncertainty"])
        err = float(r["error"])
        z = abs(err) / u if u > 0 and math.isfinite(u) else math.inf
        worst = max(worst, z)
    return {"worst_z": worst, "verified": bool(rows) and worst <= tolerance}


def paper_start(roots, summary, tolerance):
    """The point the paper's method ends at, as the loop chooses it: the admissible root group
    inside the design box whose verification is closest to the measured means (sum of (error/u)^2
    over the containers), or the closest of those outside. Returns the group, its point, and why
    it needs refining (None when it is verified inside the design box)."""
    groups = sorted({int(r["root_group"]) for r in summary})
    if not groups:
        return None

    def badness(g):
        total = 0.0
        for r in summary:
            if int(r["root_group"]) == g:
                err, u = float(r["error"]), float(r["error_uncertainty"])
                total += (err / u) ** 2 if u > 0 and math.isfinite(u) else err * err
        return total

    inside = [g for g in groups if roots[g - 1]["inside_design_box"]]
    best = min(inside or groups, key=lambda g: (badness(g), g))
    rows = [r for r in summary if int(r["root_group"]) == best]
    state = verification_state(rows, tolerance)
    root = roots[best - 1]
    if not root["inside_design_box"]:
        why = "the root lies outside the design box, where the surfaces are extrapolations"
    elif root.get("kind", "root") != "root":
        why = "no admissible root lies inside the design box"
    elif not state["verified"]:
        why = (f"its verification misses a measured mean by {state['worst_z']:.2f} combined "
               f"uncertainties (more than {tolerance:g})")
    else:
        why = None
    return {"group": best, "x1": float(root["x1"]), "x2": float(root["x2"]),
            "kind": root.get("kind", "root"), "inside_design_box": root["inside_design_box"],
            "worst_z": state["worst_z"], "verified": state["verified"], "why": why}


def window(centre, half_width, static_friction_min, static_friction_max):
    """The local window [x1lo, x1hi, x2lo, x2hi] about centre, cut to where friction can be: mu_s
    in [static_friction_min, static_friction_max], mu_r >= 0. A window cut at a bound keeps its
    width by shifting away from it, so the grid does not shrink where the answer is."""
    out = []
    limits = [(static_friction_min, static_friction_max), (0.0, math.inf)]
    for c, h, (lo_limit, hi_limit) in zip(centre, half_width, limits):
        lo, hi = c - h, c + h
        if lo < lo_limit:
            lo, hi = lo_limit, min(hi_limit, lo_limit + 2 * h)
        if hi > hi_limit:
            lo, hi = max(lo_limit, hi_limit - 2 * h), hi_limit
        out += [lo, hi]
    return out


def grid(win, levels):
    """levels x levels points spanning the window, mu_s outermost."""
    def span(lo, hi):
        return [lo + (hi - lo) * i / (levels - 1) for i in range(levels)]
    return [(x1, x2) for x1 in span(win[0], win[1]) for x2 in span(win[2], win[3])]


def grid_points(variety, k, points, containers, replicates):
    rows = []
    for container in containers:
        for j, (x1, x2) in enumerate(points, start=1):
            for rep in range(1, replicates + 1):
                rows.append({
                    "run_id": f"{container}-refine{k}-g{j}-{rep}",
                    "stage": "refine", "container": container,
                    "static_friction": x1, "rolling_friction": x2, "replicate": rep,
                    "seed": seed_for(variety, f"{container}|refine{k}|g{j}", 0, 0, rep),
                    "root_group": "",
                })
    return rows


def verification_points(variety, k, x, containers, replicates):
    return [{
        "run_id": f"{container}-refine{k}-v-{rep}",
        "stage": "refine", "container": container,
        "static_friction": x[0], "rolling_friction": x[1], "replicate": rep,
        "seed": seed_for(variety, f"{container}|refine{k}|v", 0, 0, rep),
        "root_group": k,
    } for container in containers for rep in range(1, replicates + 1)]


def parse_run_id(run_id):
    """(round, "g" or "v", grid index or None, replicate) of a refine run id, or None."""
    parts = run_id.rsplit("-", 3)
    if len(parts) != 4 or not parts[1].startswith("refine"):
        return None
    try:
        k = int(parts[1][len("refine"):])
        rep = int(parts[3])
    except ValueError:
        return None
    if parts[2] == "v":
        return k, "v", None, rep
    if parts[2].startswith("g") and parts[2][1:].isdigit():
        return k, "g", int(parts[2][1:]), rep
    return None


def next_plan(k, state, refine, design_box, admissible_x1_max):
    """Round k's plan from the state the round before left.

    state: {"x": [x1, x2], "verified", "worst_z", "rejected", "held_by_window", "half_width",
    "source"} of the last verified point. Returns the plan: status "refine" with the window and
    grid, or "done" with the reason."""
    plan = {"round": k, "start": state}
    if state["verified"]:
        plan.update(status="done", outcome="verified", reason="verified: every container within "
                    f"{refine['tolerance_u']:g} combined uncertainties of its measured mean")
    elif state.get("rejected"):
        plan.update(status="done", outcome="rejected",
                    reason="blocked by the admissible region: no admissible pair "
                    "reproduces both measured angles (the bounded calibration's test rejects)")
    elif k > refine["rounds"]:
        plan.update(status="done", outcome="not verified",
                    reason=f"not verified after {refine['rounds']} round"
                    f"{'' if refine['rounds'] == 1 else 's'} of refinement (refine.rounds)")
    else:
        if k == 1:
            h = [refine["half_width"]["static_friction"], refine["half_width"]["rolling_friction"]]
        elif state.get("held_by_window"):
            h = list(state["half_width"])  # the answer lies beyond: move, keep the size
        else:
            h = [w / 2 for w in state["half_width"]]  # close: look closer
        win = window(state["x"], h, refine["static_friction_min"], admissible_x1_max)
        plan.update(status="refine", outcome=None, half_width=h, window=win,
                    grid=[list(p) for p in grid(win, refine["levels"])],
                    reason=state.get("why") or "the last point was not verified")
    plan["design_box"] = design_box
    return plan
