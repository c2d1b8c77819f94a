"""Which recalibration rounds are kept: the line search of the loop's damped Gauss-Newton
method (docs/discrepancy.md, "Recalibrate, in rounds").

chi2[0] is the chi^2 of the verification runs at the root against the measured data, nothing
refitted; chi2[j] that of round j's runs. A round's step is kept when its runs fit better than
those of its anchor, the last point kept before it (the root for round 1); a rejected step is
retried at half the distance from the same anchor. Both the recalibration (where the next
round goes) and the loop's errors (which model is the one after) read the chain from here.

A round whose runs left an observable the variety measured unmeasured (a flat flank) is not
judged: its chi^2 would be over fewer observables than its anchor's, so it counts as +inf and
its step is never kept (run_discrepancy.py writes why).

A damped round's point lies between two fits, its anchor's and round k - 1's, and is a fit of
neither: line_search_se gives it standard errors it can honestly print.
"""
import math


def runs_chi_square(discrepancy):
    """chi^2 as they stand of the runs a discrepancy.json judged; +inf for runs not judged."""
    at = discrepancy["chi_square"]["at_root"]
    return math.inf if at is None else at["value"]


def anchors(chi2):
    """[(anchor, kept), ...] for rounds j = 1 .. len(chi2) - 1: the round (0: the root) whose
    runs round j's runs were judged against, and whether round j's step was kept."""
    out, anchor = [], 0
    for j in range(1, len(chi2)):
        kept = chi2[j] < chi2[anchor]
        out.append((anchor, kept))
        if kept:
            anchor = j
    return out


def last_kept(chi2):
    """The round whose model the loop ends with: the last one kept; None when none was."""
    kept = [j for j, (_, ok) in enumerate(anchors(chi2), start=1) if ok]
    return kept[-1] if kept else None


def line_search_se(fits, effect):
    """Standard errors of a damped round's point, {parameter: se or None}, from the rounds'
    recalibration.json of the fits it lies between (round k - 1's and its anchor's; the root is
    none): the larger of theirs, since the point is a step of the line search, not a fit. A
    parameter that a fit held at a bound has no spread from it (0, as written), so that fit
    does not count for it; one that no fit gave a spread is unknown (None), not 0."""
    keys = {"static_friction": "static_friction_se", "rolling_friction": "rolling_friction_se",
            effect: "theta_se"}
    out = {}
    for parameter, key in keys.items():
        free = [f["added"][key] for f in fits
                if parameter not in {h["parameter"] for h in f.get("held", [])}]
        out[parameter] = max(free) if free else None
    return out
