"""The tail probabilities that rule synthetic_proof judges the synthetic cases with, in the
standard library alone (the workflow's interpreter has numpy, not scipy): a binomial tail for the
null draws flagged, a chi-square tail for their pooled gate, and the Clopper-Pearson interval of
a rate measured on a few draws (how often a hidden effect is named and repaired)."""
import math


def binomial_tail(k, n, q):
    """P(X >= k) for X ~ Binomial(n, q)."""
    return sum(math.comb(n, j) * q ** j * (1 - q) ** (n - j) for j in range(k, n + 1))


def chi_square_upper_tail(x, k):
    """P(X > x) for X ~ chi-square(k), k a positive integer: the closed forms in Poisson terms
    (even k) and with erfc (odd k)."""
    h = x / 2
    if h <= 0:
        return 1.0
    if k % 2 == 0:
        return sum(math.exp(i * math.log(h) - h - math.lgamma(i + 1)) for i in range(k // 2))
    odd_terms = range(1, (k + 1) // 2)
    return math.erfc(math.sqrt(h)) + sum(
        math.exp((i - 0.5) * math.log(h) - h - math.lgamma(i + 0.5)) for i in odd_terms)


def _solve_increasing(f, target):
    """The q in [0, 1] where the increasing f(q) reaches target, by bisection: the binomial tails
    are polynomials in q, monotone, and 60 halvings put q within 1e-18 of the root."""
    lo, hi = 0.0, 1.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if f(mid) < target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def clopper_pearson(k, n, level=0.95):
    """The exact (Clopper-Pearson) interval of a binomial rate from k successes in n draws: the
    q whose tails P(X >= k) and P(X <= k) are each (1 - level) / 2. With 3 draws it is wide
    (3 of 3 gives 0.29 to 1), which is why the counts are reported with it."""
    if not 0 <= k <= n or n < 1:
        raise ValueError(f"clopper_pearson: need 0 <= k <= n and n >= 1, got k={k}, n={n}")
    tail = (1 - level) / 2
    lower = 0.0 if k == 0 else _solve_increasing(lambda q: binomial_tail(k, n, q), tail)
    # P(X <= k) = 1 - P(X >= k + 1) falls as q grows: its complement rises to 1 - tail.
    upper = 1.0 if k == n else _solve_increasing(lambda q: binomial_tail(k + 1, n, q), 1 - tail)
    return lower, upper
