#include "repose/discrepancy/projection.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace repose::discrepancy {

CalibrationProjection::CalibrationProjection(const Eigen::MatrixXd& weights,
                                             const Eigen::MatrixXd& calibration) {
  const Eigen::Index n = weights.rows();
  if (weights.cols() != n || calibration.rows() != n) {
    throw std::invalid_argument("projection: W must be n x n and J must have n rows");
  }
  Eigen::LLT<Eigen::MatrixXd> llt(weights);
  if (llt.info() != Eigen::Success) {
    throw std::invalid_argument("projection: W is not symmetric positive definite");
  }
  lower_ = llt.matrixL();
  basis_.resize(n, 0);
  if (calibration.cols() == 0) return;
  const Eigen::MatrixXd whitened = lower_.transpose() * calibration;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(whitened, Eigen::ComputeThinU);
  const auto& sigma = svd.singularValues();
  // Directions whose singular value is at rounding level relative to the largest are not a
  // separate parameter: a column that is a combination of the others adds nothing.
  const double tolerance = 1e-10 * (sigma.size() ? sigma[0] : 0.0);
  Eigen::Index rank = 0;
  while (rank < sigma.size() && sigma[rank] > tolerance) ++rank;
  basis_ = svd.matrixU().leftCols(rank);
}

Eigen::MatrixXd CalibrationProjection::matrix() const {
  const Eigen::Index n = lower_.rows();
  const Eigen::MatrixXd whitened_p = Eigen::MatrixXd::Identity(n, n) - basis_ * basis_.transpose();
  // P = L^-T (I - Q Q^T) L^T
  return lower_.transpose().triangularView<Eigen::Upper>().solve(whitened_p * lower_.transpose());
}

Eigen::VectorXd CalibrationProjection::whiten(const Eigen::VectorXd& v) const {
  return lower_.transpose() * v;
}

Eigen::VectorXd CalibrationProjection::unabsorbed(const Eigen::VectorXd& v) const {
  const Eigen::VectorXd w = whiten(v);
  return w - basis_ * (basis_.transpose() * w);
}

double CalibrationProjection::unabsorbed_norm(const Eigen::VectorXd& v) const {
  return unabsorbed(v).norm();
}

double CalibrationProjection::cosine_with_calibration(const Eigen::VectorXd& v) const {
  const Eigen::VectorXd w = whiten(v);
  const double norm = w.norm();
  if (norm == 0.0) return 0.0;
  return std::min(1.0, (basis_.transpose() * w).norm() / norm);
}

}  // namespace repose::discrepancy
