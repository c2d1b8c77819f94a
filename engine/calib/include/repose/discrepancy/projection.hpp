// What the calibration parameters can absorb. With W the inverse covariance of the residual
// and J the sensitivities to the calibration parameters (one column each),
//   P = I - J (J^T W J)^-1 J^T W
// removes from a vector everything that a change of the calibration parameters could produce;
// P is a projector (P^2 = P, P J = 0) that is orthogonal in the W inner product (W P is
// symmetric). Computed in whitened coordinates (W = L L^T, x -> L^T x) from an orthonormal
// basis of the span of L^T J, so that a rank-deficient J (two parameters that move the
// observables alike) gives the projector onto what neither can mimic instead of a failed
// inverse.
#pragma once
#include <Eigen/Core>

namespace repose::discrepancy {

class CalibrationProjection {
 public:
  // W: n x n symmetric positive definite; J: n x m, m >= 0 (m = 0: nothing is absorbed).
  // Throws std::invalid_argument for mismatched sizes or a W that is not positive definite.
  CalibrationProjection(const Eigen::MatrixXd& weights, const Eigen::MatrixXd& calibration);

  int observables() const { return static_cast<int>(lower_.rows()); }
  int rank() const { return static_cast<int>(basis_.cols()); }  // numerical rank of L^T J
  int dof() const { return observables() - rank(); }

  Eigen::MatrixXd matrix() const;                          // P in the original coordinates
  Eigen::VectorXd whiten(const Eigen::VectorXd& v) const;  // L^T v: unit noise per component
  // L^T P v: the part of v that the calibration cannot absorb, whitened.
  Eigen::VectorXd unabsorbed(const Eigen::VectorXd& v) const;
  // sqrt(v^T P^T W P v): that part's size in units of the residual noise.
  double unabsorbed_norm(const Eigen::VectorXd& v) const;
  // Cosine of the W-angle between v and the span of J (1: J can mimic v exactly).
  double cosine_with_calibration(const Eigen::VectorXd& v) const;

 private:
  Eigen::MatrixXd lower_;  // L, W = L L^T
  Eigen::MatrixXd basis_;  // orthonormal basis of span(L^T J), n x rank
};

}  // namespace repose::discrepancy
