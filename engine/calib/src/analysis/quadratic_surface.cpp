#include "repose/analysis/quadratic_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>
#include <gsl/gsl_cdf.h>
#include <Eigen/QR>

namespace repose::analysis {

QuadraticCoefficients quadratic_basis(double x1, double x2) {
  QuadraticCoefficients phi;
  phi << 1.0, x1, x2, x1 * x2, x1 * x1, x2 * x2;
  return phi;
}

double QuadraticSurface::value(double x1, double x2) const {
  return coefficients.dot(quadratic_basis(x1, x2));
}

Eigen::Vector2d QuadraticSurface::gradient(double x1, double x2) const {
  const auto& b = coefficients;
  return {b[1] + b[3] * x2 + 2 * b[4] * x1, b[2] + b[3] * x1 + 2 * b[5] * x2};
}

std::optional<double> QuadraticSurface::prediction_variance(double x1, double x2) const {
  if (!covariance) return std::nullopt;
  const auto phi = quadratic_basis(x1, x2);
  return phi.dot(*covariance * phi);
}

std::optional<double> QuadraticSurface::prediction_standard_error(double x1, double x2) const {
  const auto v = prediction_variance(x1, x2);
  if (!v) return std::nullopt;
  return std::sqrt(std::max(0.0, *v));
}

QuadraticCoefficients QuadraticFit::t_values() const {
  return surface.coefficients.cwiseQuotient(standard_errors);
}

QuadraticCoefficients QuadraticFit::p_values() const {
  QuadraticCoefficients p;
  const auto t = t_values();
  for (int i = 0; i < kQuadraticTerms; ++i) {
    p[i] = 2 * gsl_cdf_tdist_Q(std::abs(t[i]), residual_dof);
  }
  return p;
}

std::vector<DesignPoint> group_by_design_point(const std::vector<Observation>& data) {
  std::vector<DesignPoint> points;
  for (const auto& o : data) {
    auto it = std::find_if(points.begin(), points.end(),
                           [&](const DesignPoint& p) { return p.x1 == o.x1 && p.x2 == o.x2; });
    if (it == points.end()) {
      points.push_back({o.x1, o.x2, {o.y}});
    } else {
      it->ys.push_back(o.y);
    }
  }
  return points;
}

namespace {

std::optional<LackOfFitTest> lack_of_fit_test(const std::vector<DesignPoint>& points,
                                              int observations, double residual_ss) {
  const int df_pure = observations - static_cast<int>(points.size());
  const int df_lof = static_cast<int>(points.size()) - kQuadraticTerms;
  if (df_pure <= 0 || df_lof <= 0) return std::nullopt;
  double ss_pure = 0;
  for (const auto& p : points) {
    double mean = 0;
    for (double y : p.ys) mean += y;
    mean /= static_cast<double>(p.ys.size());
    for (double y : p.ys) ss_pure += (y - mean) * (y - mean);
  }
  LackOfFitTest t;
  t.ss_pure_error = ss_pure;
  t.df_pure_error = df_pure;
  // The cell means are the best any model on these points can do, so residual_ss >= ss_pure up
  // to rounding; clamping keeps a perfect fit from printing a tiny negative SS.
  t.ss_lack_of_fit = std::max(0.0, residual_ss - ss_pure);
  t.df_lack_of_fit = df_lof;
  if (ss_pure > 0) {
    t.f = (t.ss_lack_of_fit / df_lof) / (ss_pure / df_pure);
    t.p = gsl_cdf_fdist_Q(*t.f, df_lof, df_pure);
  }
  return t;
}

}  // namespace

QuadraticFit fit_quadratic_surface(const std::vector<Observation>& data) {
  const int n = static_cast<int>(data.size());
  if (n <= kQuadraticTerms) {
    throw std::invalid_argument(fmt::format(
        "a full quadratic needs more than {} observations to estimate its error; got {}",
        kQuadraticTerms, n));
  }
  Eigen::MatrixXd X(n, kQuadraticTerms);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    X.row(i) = quadratic_basis(data[i].x1, data[i].x2).transpose();
    y[i] = data[i].y;
  }
  // QR, not the normal equations: x2^2 is ~1e-4 next to the intercept's 1, and forming X^T X
  // would square that spread.
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < kQuadraticTerms) {
    throw std::invalid_argument(
        "the design cannot determine a full quadratic (each factor needs at least three levels "
        "and the points must not lie on one conic)");
  }
  QuadraticFit fit;
  fit.observations = n;
  fit.surface.coefficients = qr.solve(y);
  const Eigen::VectorXd residuals = y - X * fit.surface.coefficients;
  fit.residual_ss = residuals.squaredNorm();
  fit.residual_dof = n - kQuadraticTerms;
  fit.residual_variance = fit.residual_ss / fit.residual_dof;
  fit.total_ss = (y.array() - y.mean()).square().sum();
  fit.r_squared = fit.total_ss > 0 ? 1 - fit.residual_ss / fit.total_ss : 1.0;
  fit.adjusted_r_squared =
      fit.total_ss > 0 ? 1 - (fit.residual_ss / fit.residual_dof) / (fit.total_ss / (n - 1)) : 1.0;

  // X P = Q R  =>  (X^T X)^-1 = P R^-1 R^-T P^T.
  const Eigen::MatrixXd R =
      qr.matrixR().topLeftCorner(kQuadraticTerms, kQuadraticTerms).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd R_inv = R.triangularView<Eigen::Upper>().solve(
      Eigen::MatrixXd::Identity(kQuadraticTerms, kQuadraticTerms));
  const Eigen::MatrixXd unpermuted = R_inv * R_inv.transpose();
  const QuadraticCovariance xtx_inv =
      qr.colsPermutation() * unpermuted * qr.colsPermutation().transpose();
  fit.surface.covariance = fit.residual_variance * xtx_inv;
  fit.standard_errors = fit.surface.covariance->diagonal().cwiseSqrt();

  const auto points = group_by_design_point(data);
  fit.distinct_points = static_cast<int>(points.size());
  fit.lack_of_fit = lack_of_fit_test(points, n, fit.residual_ss);
  return fit;
}

Eigen::Matrix2d jacobian_at(const QuadraticSurface& f1, const QuadraticSurface& f2,
                            const Eigen::Vector2d& x) {
  Eigen::Matrix2d J;
  J.row(0) = f1.gradient(x[0], x[1]).transpose();
  J.row(1) = f2.gradient(x[0], x[1]).transpose();
  return J;
}

}  // namespace repose::analysis
