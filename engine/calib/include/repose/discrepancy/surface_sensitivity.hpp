// Sensitivities to the calibration parameters from the quadratic surfaces fitted over the
// design runs: s = grad y(root) * step, one surface per observable. A surface rests on every
// design run (for the smoke design 9 points over the whole range), so its gradient at the root
// is far steadier than a finite difference of a few common-seed pairs, which granular flow
// barely correlates (docs/discrepancy.md). The price is the quadratic's own bias: a gradient
// of the design-wide fit, not of the model at the root.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "repose/analysis/quadratic_surface.hpp"
#include "repose/discrepancy/residual.hpp"
#include "repose/discrepancy/sensitivity.hpp"

namespace repose::discrepancy {

struct ObservableSurface {
  ObservableKey key;
  analysis::QuadraticSurface surface;
  std::string source;  // the fit file, for errors
};

// The one surface of `key`, with a covariance. Throws InputError naming `option` when it has
// none or two, or naming the fit file when its covariance is missing.
const ObservableSurface& surface_for(const ObservableKey& key,
                                     const std::vector<ObservableSurface>& surfaces,
                                     const std::string& option);

// One sensitivity per calibration parameter (x1, then x2), in the order of `keys`:
// change = d y / d x_k at `root` times steps[k], its standard error from the surface's
// coefficient covariance, pairs 0 (no runs are paired). Throws InputError naming
// `option` when a key has no surface or two, or a surface has no covariance.
std::vector<Sensitivity> surface_sensitivities(const std::vector<ObservableKey>& keys,
                                               const std::vector<ObservableSurface>& surfaces,
                                               const Eigen::Vector2d& root,
                                               const Eigen::Vector2d& steps,
                                               const std::vector<std::string>& names,
                                               const std::string& option);

}  // namespace repose::discrepancy
