#include "repose/discrepancy/attribution.hpp"

#include <stdexcept>

#include <gsl/gsl_cdf.h>
#include <Eigen/Cholesky>
#include <Eigen/QR>

#include "repose/discrepancy/projection.hpp"

namespace repose::discrepancy {

std::optional<double> chi_square_p(double chi_square, int dof) {
  if (dof <= 0) return std::nullopt;
  return gsl_cdf_chisq_Q(chi_square, dof);
}

LinearFit weighted_least_squares(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                                 const Eigen::MatrixXd& design) {
  const Eigen::Index n = r.size(), m = design.cols();
  if (design.rows() != n || weights.rows() != n || weights.cols() != n) {
    throw std::invalid_argument("least squares: sizes of r, W and X differ");
  }
  Eigen::LLT<Eigen::MatrixXd> llt(weights);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("least squares: W is not symmetric positive definite");
  }
  // Whitened (x -> L^T x with W = L L^T) the fit is ordinary least squares with unit noise.
  const Eigen::MatrixXd lt = llt.matrixU();
  const Eigen::VectorXd y = lt * r;
  const Eigen::MatrixXd x = lt * design;
  LinearFit fit;
  fit.parameters = static_cast<int>(m);
  fit.coefficients = Eigen::VectorXd::Zero(m);
  fit.covariance = Eigen::MatrixXd::Zero(m, m);
  if (m > 0) {
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
    if (qr.rank() < m) {
      throw std::invalid_argument("least squares: the columns of X are linearly dependent");
    }
    fit.coefficients = qr.solve(y);
    // X P = Q R  =>  Cov(b) = P R^-1 R^-T P^T.
    const Eigen::MatrixXd r_inv =
        qr.matrixR().topLeftCorner(m, m).triangularView<Eigen::Upper>().solve(
            Eigen::MatrixXd::Identity(m, m));
    const Eigen::MatrixXd permuted = r_inv * r_inv.transpose();
    fit.covariance = qr.colsPermutation() * permuted * qr.colsPermutation().transpose();
  }
  fit.corrected_residual = r - design * fit.coefficients;
  fit.chi_square = (lt * fit.corrected_residual).squaredNorm();
  fit.dof = static_cast<int>(n - m);
  fit.p = chi_square_p(fit.chi_square, fit.dof);
  fit.aic = fit.chi_square + 2.0 * static_cast<double>(m);
  return fit;
}

Attribution attribute(const Eigen::VectorXd& r, const Eigen::MatrixXd& weights,
                      const Eigen::MatrixXd& calibration,
                      const std::vector<CandidateSignature>& candidates) {
  const CalibrationProjection projection(weights, calibration);
  if (r.size() != projection.observables()) {
    throw std::invalid_argument("attribution: r and W differ in size");
  }
  if (projection.rank() < calibration.cols()) {
    throw std::invalid_argument(
        "attribution: the calibration parameters' sensitivities are linearly dependent");
  }
  Attribution a;
  a.observables = projection.observables();
  a.calibration_parameters = static_cast<int>(calibration.cols());
  a.calibration_rank = projection.rank();
  a.chi_square_at_root = projection.whiten(r).squaredNorm();
  a.dof_at_root = a.observables;
  a.p_at_root = chi_square_p(a.chi_square_at_root, a.dof_at_root);
  a.base = weighted_least_squares(r, weights, calibration);

  const Eigen::VectorXd pr = projection.unabsorbed(r);
  for (const auto& c : candidates) {
    if (c.change.size() != r.size()) {
      throw std::invalid_argument("attribution: candidate '" + c.name + "' has the wrong size");
    }
    CandidateScore s;
    s.name = c.name;
    const Eigen::VectorXd ps = projection.unabsorbed(c.change);
    s.unabsorbed_norm = ps.norm();
    s.cosine = projection.cosine_with_calibration(c.change);
    // The second condition keeps rounding out: for a huge s that J mimics exactly, P s is
    // eps * |s| rather than 0, and must not pass for a signature.
    s.identifiable =
        s.unabsorbed_norm >= 1.0 && s.unabsorbed_norm > 1e-9 * projection.whiten(c.change).norm();
    if (s.identifiable) {
      const double projected = ps.dot(pr);
      s.t = projected * projected / ps.squaredNorm();
      s.p = gsl_cdf_chisq_Q(*s.t, 1);
      Eigen::MatrixXd design(r.size(), calibration.cols() + 1);
      design << calibration, c.change;
      s.augmented = weighted_least_squares(r, weights, design);
    }
    a.candidates.push_back(std::move(s));
  }
  return a;
}

}  // namespace repose::discrepancy
