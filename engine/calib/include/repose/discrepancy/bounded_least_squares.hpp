// Weighted least squares with bounds on the coefficients: the recalibration step kept where its
// Jacobian is known (docs/discrepancy.md, "Recalibrate, in rounds"). The sensitivities to mu_s
// and mu_r are gradients of surfaces fitted over the design box; a Gauss-Newton step that leaves
// the box is taken on extrapolated surfaces, and the next round's gradients there mean nothing
// (the power study's p8: round 1 went to mu_s 0.84, mu_r -0.22 from a root at 0.24, 0.05).
//
// The problem is convex, so its minimiser is the unique point that satisfies the KKT conditions:
// every coefficient either free, or at a bound that the gradient pushes against. With a few
// coefficients (a step has three) every split into free, at-lower and at-upper is tried: the
// free ones solved by weighted least squares with the others held, the feasible outcome of least
// chi^2 kept. Exact, and 3^m small fits.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "repose/discrepancy/attribution.hpp"

namespace repose::discrepancy {

enum class Bound { free, lower, upper };

struct BoundedFit {
  // coefficients within [lower, upper]; covariance: the free coefficients' (X_free^T W X_free)^-1
  // with the others held, zero rows and columns for those at a bound; parameters and dof count
  // the free ones.
  LinearFit fit;
  std::vector<Bound> active;  // per coefficient
  bool any_active() const;
};

inline constexpr int kMaxBoundedCoefficients = 8;  // 3^8 small fits

// lower[j] may be -inf and upper[j] +inf (no bound). Throws std::invalid_argument for
// mismatched sizes, lower > upper, more than kMaxBoundedCoefficients columns, or linearly
// dependent columns.
BoundedFit bounded_least_squares(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                                 const Eigen::MatrixXd& design, const Eigen::VectorXd& lower,
                                 const Eigen::VectorXd& upper);

}  // namespace repose::discrepancy
