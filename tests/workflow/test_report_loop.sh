#!/usr/bin/env bash
# The report's closing-the-loop section warns when "within noise" is weak evidence: a loop worked
# at the closest admissible point of the design box (no root inside it) can see a hidden effect
# absorbed by mu_s, mu_r at the end of their range (power-study draw p5, docs/loop-evidence.md).
# On a made-up discrepancy at such a point the section says so with the held-out error; at a
# root inside the box, or with an effect chosen, it does not.
source "$(dirname "$0")/lib.sh"
out=$(cd workflow/scripts && /usr/bin/python3 - <<'PY' 2>&1
from report_loop import loop_section


def section(kind, outcome):
    gate = {"value": 15.6, "dof": 6, "p": 0.14}
    d = {"decision": {"outcome": outcome, "verdict": "made up", "candidate_threshold": 0.0167},
         "residuals": [], "chi_square": {"at_root": {"value": 32.0, "dof": 8, "p": 9e-5},
                                         "after_refit": gate},
         "base_refit": {"aic": 19.6, "method": "linear"}, "calibration": [], "error_split": [],
         "candidates": []}
    s = {"root": {"group": 3, "x1": 0.5, "x2": 0.0446}, "added": None, "rounds": [],
         "outcome": outcome, "clamped": None,
         "held_out_rms_normalised_error": {"before": 4.754, "after": 4.754, "ratio": 1.0}}
    return loop_section(d, [], s, {"kind": kind, "why_no_sensitivities": ""})


edge = section("closest admissible point", "residual within noise")
inside = section("root", "residual within noise")
chosen = section("closest admissible point", "effect chosen")
print("edge:", "Weak evidence" in edge and "off by 4.75 measured sds" in edge,
      "inside:", "Weak evidence" in inside, "chosen:", "Weak evidence" in chosen)
PY
)
[ "$out" = "edge: True inside: False chosen: False" ] \
  && pass "report: 'within noise' at the design box's edge is flagged as weak evidence (held-out 4.75 sd); not at a root inside the box, nor with an effect chosen" \
  || fail "report: weak evidence at the box's edge" "$out"
finish
