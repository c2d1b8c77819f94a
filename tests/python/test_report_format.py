"""The report's number formatting (repose_workflow/html_tables.py): p-values, units chosen for
the quantity, the fitted equations written out, points outside the design marked."""
import pytest

from repose_workflow.html_tables import (display_unit, equation_text, outside_design, p_clause, p_text, qty)


@pytest.mark.parametrize("p, text", [(0.0, "< 0.001"), (1e-12, "< 0.001"), (0.00049, "< 0.001"),
                                     (0.001, "0.001"), (0.0123, "0.012"), (0.5, "0.500"),
                                     (None, "–"), ("", "–"), (float("nan"), "–")])
def test_p_values_never_print_as_zero(p, text):
    assert p_text(p) == text
    assert p_text(p) != "0.000"


def test_p_in_a_sentence():
    assert p_clause(0.0) == "p < 0.001"
    assert p_clause(0.04) == "p = 0.040"


def test_lengths_in_mm_energies_in_mj_or_uj():
    assert display_unit("m")[:2] == (1e3, "mm")
    assert qty(0.0012, "m") == "1.20"  # was "0.00" in metres with two decimals
    assert qty(-0.00013, "m") == "-0.13"
    assert display_unit("J", [2e-3])[1] == "mJ"
    assert display_unit("J", [2.5e-5])[1] == "µJ"
    assert qty(2.5e-5, "J") == "25.00"
    assert display_unit("deg")[1] == "°"
    assert qty(0.2267558, "1") == "0.2268"  # a share keeps its digits
    assert qty(None, "m") == "–"


def test_equation_written_out_with_signs_and_terms():
    text = equation_text("θ", [16.04, 38.18, -125.81, 0.5, -20.0, 0.0])
    assert text == "θ = 16.04 + 38.18·x1 − 125.81·x2 + 0.50·x1·x2 − 20.00·x1² + 0.00·x2²"
    assert equation_text("θ", [-1.0, 0.001, 0, 0, 0, 0]).startswith("θ = −1.00 + 0.001·x1")


def test_points_outside_the_design_box_are_named():
    box = {"x1": [0.1, 0.5], "x2": [0.01, 0.09]}
    assert outside_design(0.3, 0.05, box) == ""
    assert outside_design(0.5, 0.01, box) == ""  # on the edge is inside
    assert outside_design(0.18, 0.2896, box) == "μr 0.29 above the design's 0.01–0.09"
    assert outside_design(0.427, 0.0018, [0.1, 0.5, 0.01, 0.09]) == \
        "μr 0.0018 below the design's 0.01–0.09"
    assert "μs 0.6 above" in outside_design(0.6, 0.0018, box)
    assert outside_design(0.6, 0.29, box, short=True) == "μs 0.6 > 0.5; μr 0.29 > 0.09"
