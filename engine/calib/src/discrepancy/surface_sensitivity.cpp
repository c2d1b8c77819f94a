#include "repose/discrepancy/surface_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

#include "repose/error.hpp"

namespace repose::discrepancy {
namespace {

// d phi / d x_k of the quadratic basis (1, x1, x2, x1 x2, x1^2, x2^2): the gradient's
// component k is this vector dotted with the coefficients, so its variance is d^T Cov d.
analysis::QuadraticCoefficients basis_derivative(int k, double x1, double x2) {
  analysis::QuadraticCoefficients d;
  if (k == 0) {
    d << 0, 1, 0, x2, 2 * x1, 0;
  } else {
    d << 0, 0, 1, x1, 0, 2 * x2;
  }
  return d;
}

}  // namespace

const ObservableSurface& surface_for(const ObservableKey& key,
                                     const std::vector<ObservableSurface>& surfaces,
                                     const std::string& option) {
  const ObservableSurface* found = nullptr;
  for (const auto& s : surfaces) {
    if (!(s.key == key)) continue;
    if (found) {
      throw InputError("command line", option,
                       fmt::format("container '{}', observable '{}' has two surfaces: {} and {}",
                                   key.container, key.observable, found->source, s.source));
    }
    found = &s;
  }
  if (!found) {
    throw InputError("command line", option,
                     fmt::format("no fitted surface for container '{}', observable '{}': the "
                                 "calibration sensitivities need one for every observable of "
                                 "the residual",
                                 key.container, key.observable));
  }
  if (!found->surface.covariance) {
    throw InputError(found->source, "surface.covariance",
                     "missing: the sensitivity's standard error needs the coefficients' "
                     "covariance");
  }
  return *found;
}

std::vector<Sensitivity> surface_sensitivities(const std::vector<ObservableKey>& keys,
                                               const std::vector<ObservableSurface>& surfaces,
                                               const Eigen::Vector2d& root,
                                               const Eigen::Vector2d& steps,
                                               const std::vector<std::string>& names,
                                               const std::string& option) {
  if (names.size() != 2) throw std::invalid_argument("surface sensitivities: two names needed");
  const Eigen::Index n = static_cast<Eigen::Index>(keys.size());
  std::vector<Sensitivity> out;
  for (int k = 0; k < 2; ++k) {
    Sensitivity s{names[k],
                  steps[k],
                  Eigen::VectorXd::Zero(n),
                  Eigen::VectorXd::Zero(n),
                  Eigen::VectorXi::Zero(n),
                  kSurfaceMethod,
                  std::nullopt};
    const auto d = basis_derivative(k, root[0], root[1]);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto& surface = surface_for(keys[i], surfaces, option).surface;
      const double variance = d.dot(*surface.covariance * d);
      s.change[i] = d.dot(surface.coefficients) * steps[k];
      s.standard_error[i] = std::sqrt(std::max(variance, 0.0)) * std::abs(steps[k]);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace repose::discrepancy
