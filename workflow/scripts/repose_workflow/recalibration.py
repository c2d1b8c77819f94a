"""One round of the loop's recalibration (rule recalibrate, write_recalibration.py): where round k
moves the model, and the runs that check it. The rule's script reads the files and writes the
outputs; this module decides, so that the decision is tested on its own (tests/python).

Round 1 adds the effect `repose discrepancy` chose at the root, with the calibration
parameters it refitted alongside: mu_s + d_mu_s, mu_r + d_mu_r, effect theta. Nothing chosen
(residual within noise, untestable, not identifiable, unexplained): nothing is added, no runs
follow, and the report says why.

Round k >= 2 is one more Gauss-Newton step from round k - 1's runs, with the same
sensitivities: the linear refit is only a step, and a granular flow's response to mu_s is not
linear over the distance the first step may have to go. When round k - 1's runs fit the
measured data no better than those of its anchor (chi^2 as they stand, nothing refitted; the
anchor is the last point kept, the root at first: recalibration_chain.py), its step is
rejected and round k goes half as far from the same anchor instead, a damped step, halved
again while rounds are left. The rounds stop early, adding nothing, when round k - 1's kept
residual is within noise as it stands, or when the effect is no longer identifiable there.

With loop.step_box "design" (the default), `repose discrepancy --step-box` has refitted the
step with mu_s, mu_r after it held inside the design's range, and that step is taken: the
sensitivities to mu_s, mu_r are gradients of surfaces fitted over the design runs, so a step
beyond them is taken on extrapolated surfaces, and the next round's gradients there mean
nothing (the power study's p8, studies/power-smoke). That fit also held the strength in its
range (effect_strengths.py: what the engine accepts, within the candidate's `limit`), so mu_s,
mu_r are fitted for the strength the model gets. The bounds it met are recorded under `held`.

An unbounded step (loop.step_box "none") has a value outside what the engine accepts clamped
to its bound, just inside an exclusive one, and so a strength beyond the candidate's `limit`
(loop.candidates): the step is linear, and a Gauss-Newton step can overshoot to strengths that
are neither plausible nor affordable (size_std near the engine's 1/3 truncates kernels to a
sliver of their size, and the smallest kernel sets the time step). Every clamp is recorded.
"""
from .loop_points import after_points
from .recalibration_chain import anchors, line_search_se, runs_chi_square


def recalibrate(k, root, discrepancies, recalibrations, strength_range, is_switch, variety,
                containers, replicates):
    """Round ``k``'s recalibration.json and its runs' points.

    root: loop/root.json; discrepancies[j]: the discrepancy of the runs of round j (0: the
    verification at the root), the last one of round k - 1's runs; recalibrations: rounds 1 to
    k - 1's recalibration.json; strength_range(effect) -> (lower, upper), None where a side is
    unbounded (effect_strengths.strength_ranges); is_switch(effect) -> whether the engine lists
    it as a switch."""
    d = discrepancies[-1]
    decision = d["decision"]
    chi2 = [runs_chi_square(x) for x in discrepancies]
    previous = recalibrations[-1] if recalibrations else None
    root_point = {"x1": root["x1"], "x2": root["x2"],
                  "effect": previous["added"]["effect"] if previous else decision["chosen"],
                  "theta": 0.0}

    def point_of(j):
        """Round j's point (0: the root, without the effect)."""
        if j == 0:
            return root_point
        a = recalibrations[j - 1]["added"]
        return {"x1": a["static_friction"], "x2": a["rolling_friction"], "effect": a["effect"],
                "theta": a["theta"]}

    if k > 1:
        anchor_round, kept = anchors(chi2)[-1]  # round k - 1's step, judged against its anchor
        start = point_of(k - 1) if kept else point_of(anchor_round)  # a damped step: from the anchor
    else:
        anchor_round, kept, start = 0, True, root_point
    anchor = {"round": k - 1 if k > 1 and kept else anchor_round,
              "chi_square": chi2[k - 1] if k > 1 and kept else chi2[anchor_round]}
    rec = {"round": k,
           "outcome": previous["outcome"] if previous else decision["outcome"],
           "verdict": previous["verdict"] if previous else decision["verdict"],
           "chosen": start["effect"],
           "root": {"group": root["group"], "x1": root["x1"], "x2": root["x2"]},
           "start": start, "anchor": anchor, "damped": None, "residual_here": decision["verdict"],
           "added": None, "clamped": [], "held": [], "stopped": None}
    cand = next((c for c in d["candidates"] if c["parameter"] == start["effect"]), None) \
        if start["effect"] else None
    if k == 1 and not decision["chosen"]:
        rec["stopped"] = "nothing chosen"
    elif not kept:
        against = f"round {anchor_round}'s" if anchor_round else "the verification's at the root"
        if d.get("judged", True):
            why = (f"round {k - 1}'s step made the fit worse: chi2 of its runs {chi2[k - 1]:.3g} "
                   f"against {chi2[anchor_round]:.3g}, {against}")
        else:  # a heap it left unmeasurable: no fit to compare, so no better fit shown
            why = f"round {k - 1}'s step is {d['decision']['verdict']}"
        rec["damped"] = {"from_round": anchor_round, "why": why}
    elif k > 1 and (d["chi_square"]["at_root"]["p"] or 0.0) >= d["inputs"]["alpha"]:
        at = d["chi_square"]["at_root"]
        rec["stopped"] = (f"round {k - 1}'s residual is within noise as it stands: chi2 = "
                          f"{at['value']:.3g} on {at['dof']} dof, p = {at['p']:.3g}")
    elif cand is None or not cand.get("augmented"):
        rec["stopped"] = f"'{start['effect']}' is not identifiable at round {k - 1}'s point"
    points = []
    if rec["damped"]:
        # Half of round k - 1's step, from the anchor.
        name, here, there = start["effect"], start, point_of(k - 1)
        x1, x2 = (here["x1"] + there["x1"]) / 2, (here["x2"] + there["x2"]) / 2
        # A switch is not halved: it stays as round k - 1 had it, and mu_s, mu_r go halfway.
        theta = there["theta"] if is_switch(name) else (here["theta"] + there["theta"]) / 2
        fits = [previous] + ([recalibrations[anchor_round - 1]] if anchor_round else [])
        change = {q: {"change_se": se} for q, se in line_search_se(fits, name).items()}
    elif rec["stopped"] is None:
        step = cand.get("augmented_in_box") or cand["augmented"]
        change = {q["parameter"]: q for q in step["parameters"]}
        rec["step"] = "in the design box" if "augmented_in_box" in cand else "unbounded"
        box = step.get("box")
        for q in step["parameters"]:
            if q.get("at_bound"):
                if q["parameter"] in ("static_friction", "rolling_friction"):
                    c = ["static_friction", "rolling_friction"].index(q["parameter"])
                    value = box[2 * c + (q["at_bound"] == "upper")]
                else:  # the strength, held in its range (--strength-range)
                    value = step["strength_range"][q["at_bound"]]
                rec["held"].append({"parameter": q["parameter"], "bound": q["at_bound"],
                                    "value": value,
                                    "unbounded_change": next(
                                        u["change"] for u in cand["augmented"]["parameters"]
                                        if u["parameter"] == q["parameter"])})
        name = start["effect"]
        # A calibration parameter held at a bound of the admissible region is not refitted: it stays.
        for q in root.get("held", []):
            change[q] = {"parameter": q, "change": 0.0, "change_se": 0.0}
            rec["held"].append({"parameter": q, "bound": "admissible", "value": start[
                "x1" if q == "static_friction" else "x2"], "unbounded_change": 0.0})
        x1 = start["x1"] + change["static_friction"]["change"]
        x2 = start["x2"] + change["rolling_friction"]["change"]
        theta = start["theta"] + change[name]["change"]
    if rec["stopped"] is None:
        lo, hi = strength_range(name)
        if is_switch(name):  # on or off; a step held in the box has set it already
            theta = hi if theta >= (lo + hi) / 2 else lo
        for label, value, bound, clamp in (("static_friction", x1, 0.0, max),
                                           ("rolling_friction", x2, 0.0, max),
                                           (name, theta, lo, max), (name, theta, hi, min)):
            if bound is not None and clamp(value, bound) != value:
                rec["clamped"].append({"parameter": label, "value": value, "bound": bound})
        x1, x2 = max(x1, 0.0), max(x2, 0.0)
        theta = max(theta, lo) if lo is not None else theta
        theta = min(theta, hi) if hi is not None else theta
        rec["added"] = {"effect": name, "theta": theta, "theta_se": change[name]["change_se"],
                        "static_friction": x1, "static_friction_se": change["static_friction"]["change_se"],
                        "rolling_friction": x2, "rolling_friction_se": change["rolling_friction"]["change_se"]}
        points = after_points(variety, {"group": root["group"], "x1": x1, "x2": x2,
                                          "effects": f"{name}={theta!r}"}, containers,
                              replicates, k)
    return rec, points
