// The base model's refit of the calibration parameters on the fitted surfaces themselves,
// nonlinear and inside the design box, instead of the one linear step about the root that
// attribute() takes. With a root far from the best point the linear step misses the surfaces'
// curvature and overstates chi^2 (docs/discrepancy.md, the null draws); here the residual is
//   r(x) = r - (f(x) - f(root)),
// the verification residual less what moving (mu_s, mu_r) from the root to x changes on each
// observable's surface f, and x minimises r(x)^T W r(x) over the box. The attribution is then
// made about x: its residual r(x), the surfaces' gradients at x. The candidates' sensitivities
// stay those measured at the root.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "repose/analysis/quadratic_surface.hpp"

namespace repose::discrepancy {

struct FactorBox {
  Eigen::Vector2d lower;
  Eigen::Vector2d upper;
};

struct SurfaceRefit {
  Eigen::Vector2d point;     // the minimiser, inside the box
  Eigen::VectorXd residual;  // r(point)
  double chi_square = 0;     // r(point)^T W r(point)
  bool on_boundary = false;  // a bound is active at the minimiser
  int iterations = 0;        // of the Gauss-Newton polish after the grid search
};

// `surfaces[i]` is observable i's (the order of r). The surfaces are quadratic, so chi^2(x) is a
// quartic with possibly several minima in the box: a grid search over the box (the root
// included) picks the basin, and a projected Gauss-Newton step with backtracking polishes it.
// Throws std::invalid_argument for mismatched sizes, a root outside the box or an empty box.
SurfaceRefit refit_on_surfaces(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                               const std::vector<analysis::QuadraticSurface>& surfaces,
                               const Eigen::Vector2d& root, const FactorBox& box);

}  // namespace repose::discrepancy
