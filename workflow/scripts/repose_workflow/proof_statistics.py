"""The tail probabilities that rule synthetic_proof judges the synthetic cases with (scipy.stats):
a binomial tail for the null draws flagged, a chi-square tail for their pooled gate, and the
Clopper-Pearson interval of a rate measured on a few draws (how often a hidden effect is named
and repaired)."""
from scipy import stats


def binomial_tail(k, n, q):
    """P(X >= k) for X ~ Binomial(n, q)."""
    return float(stats.binom.sf(k - 1, n, q))


def chi_square_upper_tail(x, k):
    """P(X > x) for X ~ chi-square(k)."""
    return float(stats.chi2.sf(x, k))


def clopper_pearson(k, n, level=0.95):
    """The exact (Clopper-Pearson) interval of a binomial rate from k successes in n draws: the
    q whose tails P(X >= k) and P(X <= k) are each (1 - level) / 2, from the beta quantiles. With
    3 draws it is wide (3 of 3 gives 0.29 to 1), which is why the counts are reported with it."""
    if not 0 <= k <= n or n < 1:
        raise ValueError(f"clopper_pearson: need 0 <= k <= n and n >= 1, got k={k}, n={n}")
    tail = (1 - level) / 2
    lower = 0.0 if k == 0 else float(stats.beta.ppf(tail, k, n - k + 1))
    upper = 1.0 if k == n else float(stats.beta.ppf(1 - tail, k + 1, n - k))
    return lower, upper
