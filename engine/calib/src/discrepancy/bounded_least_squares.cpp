#include "repose/discrepancy/bounded_least_squares.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace repose::discrepancy {

bool BoundedFit::any_active() const {
  for (const auto b : active)
    if (b != Bound::free) return true;
  return false;
}

BoundedFit bounded_least_squares(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                                 const Eigen::MatrixXd& design, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper) {
  const Eigen::Index n = r.size(), m = design.cols();
  if (lower.size() != m || upper.size() != m)
    throw std::invalid_argument("bounded least squares: one lower and one upper bound a column");
  if (m > kMaxBoundedCoefficients)
    throw std::invalid_argument("bounded least squares: too many coefficients to enumerate");
  for (Eigen::Index j = 0; j < m; ++j)
    if (!(lower[j] <= upper[j]))
      throw std::invalid_argument("bounded least squares: a lower bound above its upper bound");
  // The unbounded fit first: it checks the sizes and the rank, and is the answer when feasible.
  const LinearFit unbounded = weighted_least_squares(r, weights, design);

  std::optional<BoundedFit> best;
  std::vector<Bound> active(static_cast<std::size_t>(m), Bound::free);
  int splits = 1;
  for (Eigen::Index j = 0; j < m; ++j) splits *= 3;
  for (int code = 0; code < splits; ++code) {
    bool possible = true;
    int c = code;
    for (Eigen::Index j = 0; j < m; ++j, c /= 3) {
      active[j] = static_cast<Bound>(c % 3);
      if ((active[j] == Bound::lower && !std::isfinite(lower[j])) ||
          (active[j] == Bound::upper && !std::isfinite(upper[j])))
        possible = false;
    }
    if (!possible) continue;
    Eigen::VectorXd held = Eigen::VectorXd::Zero(m);
    std::vector<Eigen::Index> free;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (active[j] == Bound::free)
        free.push_back(j);
      else
        held[j] = active[j] == Bound::lower ? lower[j] : upper[j];
    }
    Eigen::MatrixXd x(n, static_cast<Eigen::Index>(free.size()));
    for (std::size_t k = 0; k < free.size(); ++k)
      x.col(static_cast<Eigen::Index>(k)) = design.col(free[k]);
    const LinearFit part = free.size() == static_cast<std::size_t>(m)
                               ? unbounded
                               : weighted_least_squares(r - design * held, weights, x);
    Eigen::VectorXd b = held;
    bool feasible = true;
    for (std::size_t k = 0; k < free.size(); ++k) {
      const double v = part.coefficients[static_cast<Eigen::Index>(k)];
      feasible = feasible && v >= lower[free[k]] && v <= upper[free[k]];
      b[free[k]] = v;
    }
    if (!feasible) continue;
    // The minimiser is unique (full rank); splits that reach it alike (a free coefficient landing
    // on its bound) differ by rounding, and the first one found is kept.
    if (best && part.chi_square >= best->fit.chi_square) continue;
    BoundedFit out;
    out.active = active;
    out.fit = part;
    out.fit.coefficients = b;
    out.fit.covariance = Eigen::MatrixXd::Zero(m, m);
    for (std::size_t k = 0; k < free.size(); ++k)
      for (std::size_t l = 0; l < free.size(); ++l)
        out.fit.covariance(free[k], free[l]) =
            part.covariance(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(l));
    out.fit.corrected_residual = r - design * b;
    best = std::move(out);
  }
  // The split with every bounded coefficient held is always feasible, so best is set.
  return *best;
}

}  // namespace repose::discrepancy
