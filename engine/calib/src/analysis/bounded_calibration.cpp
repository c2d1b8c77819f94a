#include "repose/analysis/bounded_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include <Eigen/LU>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

namespace repose::analysis {
namespace {

struct RngDeleter {
  void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

// The targets as one draw sees them: means and the measured part of each scale.
struct Targets {
  Eigen::Vector2d mean;
  Eigen::Vector2d measured_variance;  // sd^2 / n
};

struct Problem {
  const QuadraticSurface& f1;
  const QuadraticSurface& f2;
  Eigen::Vector2d lo, hi;

  Eigen::Vector2d values(const Eigen::Vector2d& x) const {
    return {f1.value(x[0], x[1]), f2.value(x[0], x[1])};
  }
  Eigen::Vector2d scales(const Eigen::Vector2d& x, const Targets& t) const {
    const double v1 = f1.prediction_variance(x[0], x[1]).value_or(0.0) + t.measured_variance[0];
    const double v2 = f2.prediction_variance(x[0], x[1]).value_or(0.0) + t.measured_variance[1];
    return {v1 > 0 ? std::sqrt(v1) : 1.0, v2 > 0 ? std::sqrt(v2) : 1.0};
  }
  double misfit(const Eigen::Vector2d& x, const Targets& t) const {
    return (values(x) - t.mean).cwiseQuotient(scales(x, t)).squaredNorm();
  }
  // Grid search refined around the best cell: no starting guess decides which minimum is found.
  Eigen::Vector2d minimise(const Targets& t, int cells, int passes) const {
    Eigen::Vector2d best = lo, a = lo, b = hi;
    double best_misfit = std::numeric_limits<double>::infinity();
    for (int pass = 0; pass < passes; ++pass) {
      const Eigen::Vector2d step = (b - a) / cells;
      for (int i = 0; i <= cells; ++i) {
        for (int j = 0; j <= cells; ++j) {
          // Clamped: a + cells * step may round past the bound.
          const Eigen::Vector2d x = Eigen::Vector2d(a[0] + i * step[0], a[1] + j * step[1])
                                        .cwiseMin(hi)
                                        .cwiseMax(lo);
          const double v = misfit(x, t);
          if (v < best_misfit) {
            best_misfit = v;
            best = x;
          }
        }
      }
      a = (best - 2 * step).cwiseMax(lo);
      b = (best + 2 * step).cwiseMin(hi);
    }
    return best;
  }
};

// chi^2 this small is an exact root found by the grid to its resolution, not a misfit.
constexpr double kExactChiSquare = 1e-8;

}  // namespace

const char* to_string(BoundSide side) {
  switch (side) {
    case BoundSide::lower:
      return "lower";
    case BoundSide::upper:
      return "upper";
    default:
      return "none";
  }
}

CalibrationRegion calibration_region(const AdmissibleRegion& admissible, const DesignBox& window) {
  CalibrationRegion r;
  const double adm_lo[2] = {admissible.x1_lower, admissible.x2_lower};
  const double adm_hi[2] = {admissible.x1_upper, std::numeric_limits<double>::infinity()};
  const double win_lo[2] = {window.x1_min, window.x2_min};
  const double win_hi[2] = {window.x1_max, window.x2_max};
  for (int k = 0; k < 2; ++k) {
    r.lower[k] = adm_lo[k] >= win_lo[k] ? CalibrationBound{adm_lo[k], true}
                                        : CalibrationBound{win_lo[k], false};
    r.upper[k] = adm_hi[k] <= win_hi[k] ? CalibrationBound{adm_hi[k], true}
                                        : CalibrationBound{win_hi[k], false};
    if (!(r.lower[k].value < r.upper[k].value))
      throw std::invalid_argument("the admissible region and the window do not overlap");
  }
  return r;
}

bool BoundedCalibration::held_by_window() const {
  for (int k = 0; k < 2; ++k)
    if (at_bound[k] != BoundSide::none && !bound_admissible[k]) return true;
  return false;
}

bool BoundedCalibration::rejected(double alpha) const {
  if (exact || held_by_window()) return false;
  const auto p = p_bootstrap ? p_bootstrap : p_chi_square;
  return p && *p < alpha;
}

BoundedCalibration bounded_calibration(const QuadraticSurface& f1, const Target& t1,
                                       const QuadraticSurface& f2, const Target& t2,
                                       const CalibrationRegion& region,
                                       const CalibrationTestOptions& options) {
  for (const Target* t : {&t1, &t2})
    if (t->n < 1 || !(t->sd >= 0)) throw std::invalid_argument("a target needs n >= 1, sd >= 0");
  const Problem problem{f1, f2,
                        {region.lower[0].value, region.lower[1].value},
                        {region.upper[0].value, region.upper[1].value}};
  const Targets observed{{t1.mean, t2.mean},
                         {t1.sd * t1.sd / t1.n, t2.sd * t2.sd / t2.n}};

  BoundedCalibration c;
  c.x = problem.minimise(observed, 100, 6);
  // An exact admissible root inside the region is the answer, to rounding rather than to the
  // grid's resolution.
  for (const auto& g : solve_surface_pair(f1, t1, f2, t2)) {
    if ((g.x.array() >= problem.lo.array()).all() && (g.x.array() <= problem.hi.array()).all() &&
        problem.misfit(g.x, observed) <= problem.misfit(c.x, observed)) {
      c.x = g.x;
    }
  }
  c.residual = problem.values(c.x) - observed.mean;
  c.scale = problem.scales(c.x, observed);
  c.chi_square = c.residual.cwiseQuotient(c.scale).squaredNorm();
  c.exact = c.chi_square <= kExactChiSquare;
  c.jacobian = jacobian_at(f1, f2, c.x);

  // A parameter is at a bound when the minimum ended on it and moving it inward would raise
  // chi^2 (the bound is active); on a valley floor that runs along a bound it is free.
  const Eigen::Matrix2d W0 = c.scale.cwiseInverse().cwiseAbs2().asDiagonal();
  const Eigen::Vector2d gradient = 2.0 * c.jacobian.transpose() * W0 * c.residual;
  for (int k = 0; k < 2 && !c.exact; ++k) {
    const double range = problem.hi[k] - problem.lo[k];
    const double tolerance = 1e-7 * range;
    const double significant = 1e-6 * (1.0 + c.chi_square);
    if (c.x[k] - problem.lo[k] <= tolerance && gradient[k] * range > significant) {
      c.at_bound[k] = BoundSide::lower;
      c.bound_admissible[k] = region.lower[k].admissible;
    } else if (problem.hi[k] - c.x[k] <= tolerance && -gradient[k] * range > significant) {
      c.at_bound[k] = BoundSide::upper;
      c.bound_admissible[k] = region.upper[k].admissible;
    }
  }
  c.free_parameters = 0;
  for (int k = 0; k < 2; ++k) c.free_parameters += c.at_bound[k] == BoundSide::none ? 1 : 0;
  // Two targets, so 2 - free degrees of freedom; an inexact minimum with both parameters free
  // is where the two surfaces' gradients are parallel: the targets constrain one combination.
  c.dof = c.exact ? 0 : std::max(1, 2 - c.free_parameters);

  // Covariance of the free parameters (W-weighted Gauss-Newton normal matrix).
  {
    const Eigen::Matrix2d W = c.scale.cwiseInverse().cwiseAbs2().asDiagonal();
    Eigen::Matrix2d normal = c.jacobian.transpose() * W * c.jacobian;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    bool ok = true;
    if (c.free_parameters == 2) {
      Eigen::Matrix2d inverse;
      bool invertible = false;
      normal.computeInverseWithCheck(inverse, invertible, 1e-13 * normal.squaredNorm());
      ok = invertible;
      if (ok) cov = inverse;
    } else if (c.free_parameters == 1) {
      const int k = c.at_bound[0] == BoundSide::none ? 0 : 1;
      ok = normal(k, k) > 0;
      if (ok) cov(k, k) = 1.0 / normal(k, k);
    }
    if (ok) c.covariance = cov;
  }

  if (c.dof > 0) {
    c.p_chi_square = gsl_cdf_chisq_Q(c.chi_square, c.dof);
    if (options.draws > 0) {
      // Under "the model holds at x": targets drawn about f(x) with the measured and surface
      // variances, the measured sds redrawn as normal replicates' would be, and the whole
      // bounded minimisation made again. Its chi^2 has the mixture of tails a bound gives.
      std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
      gsl_rng_set(rng.get(), options.seed);
      const Eigen::Vector2d at = problem.values(c.x);
      const Eigen::Vector2d total_sd = c.scale;
      const Target* targets[2] = {&t1, &t2};
      long exceed = 0;
      for (int b = 0; b < options.draws; ++b) {
        Targets drawn;
        for (int i = 0; i < 2; ++i) {
          const Target& t = *targets[i];
          drawn.mean[i] = at[i] + gsl_ran_gaussian(rng.get(), total_sd[i]);
          const double variance =
              t.n > 1 ? t.sd * t.sd * gsl_ran_chisq(rng.get(), t.n - 1) / (t.n - 1) : t.sd * t.sd;
          drawn.measured_variance[i] = variance / t.n;
        }
        const Eigen::Vector2d x = problem.minimise(drawn, 40, 6);
        if (problem.misfit(x, drawn) >= c.chi_square) ++exceed;
      }
      c.draws = options.draws;
      c.p_bootstrap = (1.0 + static_cast<double>(exceed)) / (1.0 + options.draws);
    }
  }
  return c;
}

}  // namespace repose::analysis
