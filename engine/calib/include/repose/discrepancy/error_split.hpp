// The verification error of a calibrated observable (one whose fitted surface was used to
// find the root), split into what it is made of:
//
//   residual = measured mean - simulated mean at the root
//            = (surface at the root - simulated mean)   surrogate error
//            + (measured mean - surface at the root)    the rest
//
// The surrogate error is the quadratic's miss against direct simulation; its noise is the
// surface's prediction SE and the simulation mean's SE. The rest is what the root leaves of
// the measured mean; its noise is the measurement mean's SE and the prediction SE. At a root
// solved for these same measured means the rest is zero by construction: the calibration
// absorbs any model-form error on the observables it used, which is why model form can only
// show on observables outside the calibration (the chi^2 of the attribution).
#pragma once
#include <optional>

#include <Eigen/Core>

#include "repose/analysis/quadratic_surface.hpp"
#include "repose/discrepancy/residual.hpp"

namespace repose::discrepancy {

struct ErrorSplit {
  ObservableKey key;
  Eigen::Vector2d root = Eigen::Vector2d::Zero();
  double residual = 0;
  double surface_at_root = 0;
  std::optional<double> prediction_se;  // unknown for a surface without a covariance
  double simulation_se = 0;             // SE of the verification mean
  double measurement_se = 0;            // SE of the measured mean
  double surrogate_error = 0;
  std::optional<double> surrogate_error_se;  // sqrt(prediction var + simulation var)
  double rest = 0;
  std::optional<double> rest_se;  // sqrt(measurement var + prediction var)

  std::optional<double> surrogate_z() const;
  std::optional<double> rest_z() const;
};

ErrorSplit split_error(const ObservableResidual& residual,
                       const analysis::QuadraticSurface& surface, const Eigen::Vector2d& root);

}  // namespace repose::discrepancy
