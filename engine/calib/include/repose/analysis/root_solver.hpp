// Every real solution of f1(x1, x2) = y1, f2(x1, x2) = y2 for two quadratic surfaces: the
// intersections of two conics, up to four. Found through the resultant (a quartic in x1), so
// that no root depends on a starting guess, then each is classified and given an uncertainty.
#pragma once
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "repose/analysis/quadratic_surface.hpp"

namespace repose::analysis {

// A measured target: the mean of n replicates with sample standard deviation sd. A value
// copied from a paper is a target with sd = 0.
struct Target {
  double mean = 0;
  double sd = 0;
  int n = 1;
};

// Physically valid friction coefficients. The paper discards roots with static friction >= 0.5
// ("static friction of corn is generally < 0.5"); negative coefficients are meaningless.
struct AdmissibleRegion {
  double x1_lower = 0.0;  // exclusive
  double x1_upper = 0.5;  // exclusive
  double x2_lower = 0.0;  // inclusive
};

// Where the quadratic was fitted (inclusive); outside it the surface is an extrapolation.
struct DesignBox {
  double x1_min = 0.1;
  double x1_max = 0.5;
  double x2_min = 0.01;
  double x2_max = 0.09;
};

struct SolveOptions {
  AdmissibleRegion admissible;
  DesignBox design_box;
  int newton_steps = 3;
};

struct RootGroup {
  // false for the closest admissible point, which solves neither equation exactly.
  bool exact = true;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();  // f_i(x) - y_i after polishing
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();  // rows: gradients of f1, f2
  double condition_number = 0;                         // 2-norm; +inf when singular
  bool admissible = false;
  bool inside_design_box = false;
  // Prediction variance of each fitted surface at x; absent for surfaces without covariance.
  std::optional<Eigen::Vector2d> fit_prediction_variance;
  // J^-1 S J^-T for S = diag(prediction variances) (fit) and S = diag(sd_i^2 / n_i)
  // (measurement); `covariance` is their sum, using the fit part only where it is known.
  // All absent when J is singular.
  std::optional<Eigen::Matrix2d> covariance_fit;
  std::optional<Eigen::Matrix2d> covariance_measurement;
  std::optional<Eigen::Matrix2d> covariance;
};

// Resultant with respect to x2 of f1 - y1 and f2 - y2: a polynomial in x1 (degree <= 4,
// lowest first) that vanishes at the x1 of every common solution. Throws std::domain_error
// when it vanishes identically (the two curves share a component: infinitely many solutions).
std::vector<double> x2_resultant(const QuadraticSurface& f1, double y1, const QuadraticSurface& f2,
                                 double y2);

// All real root groups, sorted by x1 descending.
std::vector<RootGroup> solve_surface_pair(const QuadraticSurface& f1, const Target& t1,
                                          const QuadraticSurface& f2, const Target& t2,
                                          const SolveOptions& options = {});

// True when no root group is both admissible and inside the design box: outside the box the
// surfaces are extrapolations, and a calibration there cannot be trusted to be the model's
// best, so closest_admissible_point is wanted too.
bool lacks_admissible_root_in_design_box(const std::vector<RootGroup>& groups);

// For when no root group is admissible in the design box: the point of the design box inside the
// admissible region where the surfaces come closest to their targets, by the sum of
// ((f_i - y_i) / s_i)^2, s_i^2 = prediction variance + sd_i^2 / n_i (1 where both are zero).
// Found by grid search refined around the best cell, so no starting guess decides it. It is
// the calibration that a model unable to meet both targets can do best: the closing-the-loop
// stage can still check it. exact = false; residual = f(x) - y. Absent when the two regions
// do not overlap.
std::optional<RootGroup> closest_admissible_point(const QuadraticSurface& f1, const Target& t1,
                                                  const QuadraticSurface& f2, const Target& t2,
                                                  const SolveOptions& options = {});

}  // namespace repose::analysis
