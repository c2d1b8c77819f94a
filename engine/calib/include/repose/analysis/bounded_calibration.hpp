// The two-angle calibration as a bounded least-squares problem, and the test that can reject
// the model.
//
// The paper solves f1(x) = y1, f2(x) = y2 exactly, which says nothing when no admissible x
// solves both: two angles and two parameters leave no degrees of freedom only while the answer
// lies inside the admissible region. Here x minimises
//
//     chi^2(x) = sum_i ((f_i(x) - y_i) / s_i(x))^2,  s_i^2 = s_meas,i^2 / n_i + Var f_i(x),
//
// over a rectangle: the admissible region (mu_s <= 0.5, mu_r >= 0) cut to where the surfaces
// are trusted (the design box, or a refinement's local window). At an exact interior root
// chi^2 = 0 and nothing is tested. Otherwise the minimum sits on a bound (or where the two
// surfaces' gradients are parallel), each active bound frees one degree of freedom, and chi^2 is
// tested: against chi^2(dof), and by a parametric bootstrap of the whole minimisation, which
// gives the right mixture of tails when the truth lies on the bound.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "repose/analysis/quadratic_surface.hpp"
#include "repose/analysis/root_solver.hpp"

namespace repose::analysis {

// One side of the rectangle the calibration may move in, and whether it is a bound of the
// physics (a friction the material cannot have) or only of the surrogate (beyond it the
// surfaces are extrapolations, so a point held there asks for more runs, not a verdict).
struct CalibrationBound {
  double value = 0;
  bool admissible = false;
};

struct CalibrationRegion {
  std::array<CalibrationBound, 2> lower;  // x1, x2
  std::array<CalibrationBound, 2> upper;
};

// The rectangle where both the admissible region and `window` hold. A side is admissible when
// the admissible region's bound is the tighter (or equal) one. Throws std::invalid_argument when
// they do not overlap.
CalibrationRegion calibration_region(const AdmissibleRegion& admissible, const DesignBox& window);

enum class BoundSide { none, lower, upper };
const char* to_string(BoundSide side);

struct CalibrationTestOptions {
  int draws = 2000;  // bootstrap draws; 0: only the chi^2(dof) tail
  std::uint64_t seed = 20212;
};

struct BoundedCalibration {
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();  // f_i(x) - y_i
  Eigen::Vector2d scale = Eigen::Vector2d::Ones();     // s_i(x)
  double chi_square = 0;
  std::array<BoundSide, 2> at_bound{BoundSide::none, BoundSide::none};
  // For a parameter at a bound: whether that bound is the physics' (true) or the surrogate's.
  std::array<bool, 2> bound_admissible{false, false};
  bool exact = false;  // chi^2 is zero to rounding: an admissible root inside the region
  int free_parameters = 2;
  int dof = 0;  // targets - free parameters, at least 1 when the fit is not exact
  std::optional<double> p_chi_square;  // upper tail of chi^2(dof); none at dof 0
  std::optional<double> p_bootstrap;   // none at dof 0 or without draws
  int draws = 0;
  // Linearised covariance of the free parameters, (J_f^T W J_f)^-1 with W = diag(1 / s_i^2); a
  // parameter held at a bound has a zero row and column. None when J_f is singular.
  std::optional<Eigen::Matrix2d> covariance;
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();

  // True when the point is held by the surrogate's edge: the answer may lie beyond it.
  bool held_by_window() const;
  // True when a bound of the physics holds the point and the test rejects at alpha: no
  // admissible pair reproduces both targets.
  bool rejected(double alpha) const;
};

// Minimises chi^2 over `region` (a 101 x 101 grid refined five times around the best cell, then
// each parameter checked against its bounds), and tests the minimum. Throws
// std::invalid_argument for a target with n < 1 or a negative sd.
BoundedCalibration bounded_calibration(const QuadraticSurface& f1, const Target& t1,
                                       const QuadraticSurface& f2, const Target& t2,
                                       const CalibrationRegion& region,
                                       const CalibrationTestOptions& options = {});

}  // namespace repose::analysis
