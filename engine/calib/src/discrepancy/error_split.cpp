#include "repose/discrepancy/error_split.hpp"

#include <cmath>

namespace repose::discrepancy {
namespace {

std::optional<double> ratio(double value, const std::optional<double>& se) {
  if (!se || !(*se > 0)) return std::nullopt;
  return value / *se;
}

}  // namespace

std::optional<double> ErrorSplit::surrogate_z() const {
  return ratio(surrogate_error, surrogate_error_se);
}

std::optional<double> ErrorSplit::rest_z() const {
  return ratio(rest, rest_se);
}

ErrorSplit split_error(const ObservableResidual& residual,
                       const analysis::QuadraticSurface& surface, const Eigen::Vector2d& root) {
  ErrorSplit s;
  s.key = residual.key;
  s.root = root;
  s.residual = residual.residual;
  s.surface_at_root = surface.value(root[0], root[1]);
  s.prediction_se = surface.prediction_standard_error(root[0], root[1]);
  s.simulation_se = residual.simulated.standard_error();
  s.measurement_se = residual.measured.standard_error();
  s.surrogate_error = s.surface_at_root - residual.simulated.mean;
  s.rest = residual.measured.mean - s.surface_at_root;
  if (s.prediction_se) {
    const double v = *s.prediction_se * *s.prediction_se;
    s.surrogate_error_se = std::sqrt(v + s.simulation_se * s.simulation_se);
    s.rest_se = std::sqrt(v + s.measurement_se * s.measurement_se);
  }
  return s;
}

}  // namespace repose::discrepancy
