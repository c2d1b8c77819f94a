// Univariate polynomials with real coefficients, lowest degree first: {c0, c1, c2} is
// c0 + c1 x + c2 x^2. Just enough algebra to form a resultant and find its real roots.
#pragma once
#include <vector>

namespace repose::analysis {

using Polynomial = std::vector<double>;

Polynomial operator+(const Polynomial& p, const Polynomial& q);
Polynomial operator-(const Polynomial& p, const Polynomial& q);
Polynomial operator*(const Polynomial& p, const Polynomial& q);
Polynomial operator*(double s, const Polynomial& p);

double evaluate(const Polynomial& p, double x);
double max_abs_coefficient(const Polynomial& p);

// Drops leading coefficients with |c| <= relative_tolerance * scale: they are rounding left
// from cancellation, and keeping them would put spurious roots near infinity.
Polynomial trimmed(Polynomial p, double scale, double relative_tolerance = 1e-12);

// Real roots (with multiplicity, ascending) of a non-zero polynomial: eigenvalues of its
// balanced companion matrix (gsl_poly_complex_solve) whose imaginary part is below
// imaginary_tolerance * max(1, |root|). The tolerance is loose on purpose, because a double
// root comes back as a pair split by ~sqrt(machine epsilon); callers must verify candidates.
std::vector<double> real_roots(const Polynomial& p, double imaginary_tolerance = 1e-6);

}  // namespace repose::analysis
