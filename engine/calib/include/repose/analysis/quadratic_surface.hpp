// Full quadratic response surface in two factors,
//   y = b0 + b1 x1 + b2 x2 + b12 x1 x2 + b11 x1^2 + b22 x2^2,
// fitted by least squares to every observation (replicates included, not only their means) so
// that the residual variance, the standard errors and the lack-of-fit test rest on the real
// scatter of the runs.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace repose::analysis {

inline constexpr int kQuadraticTerms = 6;
using QuadraticCoefficients = Eigen::Matrix<double, kQuadraticTerms, 1>;
using QuadraticCovariance = Eigen::Matrix<double, kQuadraticTerms, kQuadraticTerms>;
// Term names in coefficient order.
inline const std::array<std::string, kQuadraticTerms> kQuadraticTermNames = {
    "1", "x1", "x2", "x1*x2", "x1^2", "x2^2"};

QuadraticCoefficients quadratic_basis(double x1, double x2);

struct Observation {
  double x1 = 0;
  double x2 = 0;
  double y = 0;
};

// A surface that can be evaluated; the covariance of its coefficients is known when it was
// fitted here and unknown for coefficients copied from a paper.
struct QuadraticSurface {
  QuadraticCoefficients coefficients = QuadraticCoefficients::Zero();
  std::optional<QuadraticCovariance> covariance;

  double value(double x1, double x2) const;
  Eigen::Vector2d gradient(double x1, double x2) const;
  // Variance of the fitted mean at (x1, x2): phi^T Cov phi. Unknown without a covariance.
  std::optional<double> prediction_variance(double x1, double x2) const;
  std::optional<double> prediction_standard_error(double x1, double x2) const;
};

// The Jacobian of (f1, f2) at x: row k is f_k's gradient. The root solver's Newton steps and the
// bounded calibration's fit both linearise the two surfaces with it.
Eigen::Matrix2d jacobian_at(const QuadraticSurface& f1, const QuadraticSurface& f2,
                            const Eigen::Vector2d& x);

// Lack of fit against pure error. Pure error is the scatter of replicates at identical
// (x1, x2); lack of fit is what the quadratic leaves unexplained beyond it.
struct LackOfFitTest {
  double ss_lack_of_fit = 0;
  int df_lack_of_fit = 0;  // distinct points - 6
  double ss_pure_error = 0;
  int df_pure_error = 0;  // observations - distinct points
  // Undefined when the replicates agree exactly (pure error zero).
  std::optional<double> f;
  std::optional<double> p;
};

struct QuadraticFit {
  QuadraticSurface surface;  // covariance = residual variance * (X^T X)^-1
  QuadraticCoefficients standard_errors = QuadraticCoefficients::Zero();
  double residual_ss = 0;
  int residual_dof = 0;
  double residual_variance = 0;
  double total_ss = 0;  // about the mean of all observations
  double r_squared = 0;
  double adjusted_r_squared = 0;
  int observations = 0;
  int distinct_points = 0;
  // Absent when nothing is replicated or when fewer than 7 distinct points leave no dof for it.
  std::optional<LackOfFitTest> lack_of_fit;

  // t statistic and two-sided p-value of each coefficient against zero.
  QuadraticCoefficients t_values() const;
  QuadraticCoefficients p_values() const;
};

// Throws std::invalid_argument when the design cannot support the fit: fewer than 7
// observations (no residual dof) or a design matrix of rank < 6 (e.g. only two levels of a
// factor).
QuadraticFit fit_quadratic_surface(const std::vector<Observation>& data);

// Groups of identical (x1, x2), in order of first appearance; exact equality on purpose: the
// design's factor levels are written and read back as the same decimal.
struct DesignPoint {
  double x1 = 0;
  double x2 = 0;
  std::vector<double> ys;
};
std::vector<DesignPoint> group_by_design_point(const std::vector<Observation>& data);

}  // namespace repose::analysis
