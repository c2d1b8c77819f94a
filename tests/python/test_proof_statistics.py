"""The synthetic proof's tails (repose_workflow/proof_statistics.py) against values worked out
by hand: a wrong tail (P(X > k) for P(X >= k), the lower chi-square tail, swapped beta
parameters) moves each of these by far more than the tolerance."""
import math

import pytest

from repose_workflow.proof_statistics import binomial_tail, chi_square_upper_tail, clopper_pearson


def test_binomial_tail_counts_k_itself():
    # P(X >= 1), n = 3, q = 0.05: 1 - 0.95^3; P(X >= 3) = 0.05^3; P(X >= 0) = 1.
    assert binomial_tail(1, 3, 0.05) == pytest.approx(1 - 0.95 ** 3, rel=1e-12)
    assert binomial_tail(3, 3, 0.05) == pytest.approx(0.05 ** 3, rel=1e-12)
    assert binomial_tail(0, 3, 0.05) == pytest.approx(1.0)
    # P(X >= 2), n = 4, q = 0.5: (6 + 4 + 1) / 16.
    assert binomial_tail(2, 4, 0.5) == pytest.approx(11 / 16, rel=1e-12)


def test_chi_square_upper_tail_closed_forms():
    # k = 2: exp(-x/2); k = 1: erfc(sqrt(x/2)); the 95 % point of chi-square(6) is 12.5916.
    assert chi_square_upper_tail(3.0, 2) == pytest.approx(math.exp(-1.5), rel=1e-12)
    assert chi_square_upper_tail(3.0, 1) == pytest.approx(math.erfc(math.sqrt(1.5)), rel=1e-12)
    assert chi_square_upper_tail(12.591587, 6) == pytest.approx(0.05, rel=1e-5)
    assert chi_square_upper_tail(7.03, 6) == pytest.approx(0.318, abs=5e-4)


def test_clopper_pearson_exact_ends():
    # k = n: lower = (alpha/2)^(1/n); k = 0: upper = 1 - (alpha/2)^(1/n).
    lo, hi = clopper_pearson(3, 3)
    assert lo == pytest.approx(0.025 ** (1 / 3), rel=1e-10) and hi == 1.0
    lo, hi = clopper_pearson(0, 3)
    assert lo == 0.0 and hi == pytest.approx(1 - 0.025 ** (1 / 3), rel=1e-10)
    # 1 of 3: each tail of the interval's ends is 0.025 (the definition).
    lo, hi = clopper_pearson(1, 3)
    assert binomial_tail(1, 3, lo) == pytest.approx(0.025, rel=1e-8)
    assert 1 - binomial_tail(2, 3, hi) == pytest.approx(0.025, rel=1e-8)


def test_clopper_pearson_refuses_impossible_counts():
    for k, n in ((4, 3), (-1, 3), (0, 0)):
        with pytest.raises(ValueError, match="clopper_pearson"):
            clopper_pearson(k, n)


def test_clopper_pearson_matches_the_tabulated_intervals():
    # 5 of 10: 0.18709 to 0.81291 (the tabulated value); 2 of 3 from 0.0943 to 0.975^(1/3).
    assert clopper_pearson(5, 10) == pytest.approx((0.18709, 0.81291), abs=5e-6)
    lo, hi = clopper_pearson(2, 3)
    assert lo == pytest.approx(0.0943, abs=5e-5) and hi == pytest.approx(0.975 ** (1 / 3),
                                                                          rel=1e-10)
