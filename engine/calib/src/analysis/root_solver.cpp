#include "repose/analysis/root_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "analysis/polynomial.hpp"

namespace repose::analysis {
namespace {

// f(x1, x2) - y as A x2^2 + B(x1) x2 + C(x1), coefficients polynomial in x1.
struct QuadraticInX2 {
  Polynomial a, b, c;
};

QuadraticInX2 as_quadratic_in_x2(const QuadraticSurface& f, double y) {
  const auto& k = f.coefficients;
  return {{k[5]}, {k[2], k[3]}, {k[0] - y, k[1], k[4]}};
}

// A scale for "is this residual zero": the largest term of f - y at x.
double residual_scale(const QuadraticSurface& f, double y, const Eigen::Vector2d& x) {
  return std::abs(y) + f.coefficients.cwiseProduct(quadratic_basis(x[0], x[1])).cwiseAbs().sum();
}

Eigen::Vector2d residual_at(const QuadraticSurface& f1, double y1, const QuadraticSurface& f2,
                            double y2, const Eigen::Vector2d& x) {
  return {f1.value(x[0], x[1]) - y1, f2.value(x[0], x[1]) - y2};
}

// Candidate x2 for a root x1 of the resultant. d p - a q is linear in x2 and shares the common
// root, which gives it directly; when that combination vanishes (the two quadratics are
// proportional at this x1, so both of their roots are common), both roots of p are taken.
std::vector<double> common_x2(const QuadraticInX2& p, const QuadraticInX2& q, double x1) {
  const double a = evaluate(p.a, x1), b = evaluate(p.b, x1), c = evaluate(p.c, x1);
  const double d = evaluate(q.a, x1), e = evaluate(q.b, x1), f = evaluate(q.c, x1);
  const double slope = b * d - a * e;
  const double slope_scale = std::abs(b * d) + std::abs(a * e);
  if (a == 0.0 && d == 0.0) {
    if (b != 0.0) return {-c / b};
    if (e != 0.0) return {-f / e};
    return {};
  }
  if (std::abs(slope) > 1e-9 * slope_scale) return {(a * f - c * d) / slope};
  // Proportional at this x1: take the roots of whichever has the larger x2^2 coefficient.
  const bool use_p = std::abs(a) >= std::abs(d);
  const double qa = use_p ? a : d, qb = use_p ? b : e, qc = use_p ? c : f;
  const double disc = qb * qb - 4 * qa * qc;
  // A tangency has disc = 0 up to rounding; allow that much negative.
  if (disc < -1e-9 * qb * qb) return {};
  const double s = std::sqrt(std::max(0.0, disc));
  // Stable form: avoid cancelling -b against s.
  const double t = -0.5 * (qb + std::copysign(s, qb));
  if (t == 0.0) return {0.0};
  return {t / qa, qc / t};
}

// |det J| relative to |J|_F^2 is about 1 / condition number, whatever the units of x and y.
std::optional<Eigen::Matrix2d> inverse_if_regular(const Eigen::Matrix2d& J) {
  Eigen::Matrix2d inverse;
  bool invertible = false;
  J.computeInverseWithCheck(inverse, invertible, 1e-13 * J.squaredNorm());
  if (!invertible) return std::nullopt;
  return inverse;
}

Eigen::Vector2d polish(const QuadraticSurface& f1, double y1, const QuadraticSurface& f2, double y2,
                       Eigen::Vector2d x, int steps) {
  Eigen::Vector2d r = residual_at(f1, y1, f2, y2, x);
  for (int i = 0; i < steps; ++i) {
    const auto J_inv = inverse_if_regular(jacobian_at(f1, f2, x));
    if (!J_inv) break;
    const Eigen::Vector2d next = x - *J_inv * r;
    const Eigen::Vector2d r_next = residual_at(f1, y1, f2, y2, next);
    if (!(r_next.norm() <= r.norm())) break;  // Newton only ever keeps an improvement
    x = next;
    r = r_next;
  }
  return x;
}

bool is_admissible(const Eigen::Vector2d& x, const AdmissibleRegion& a) {
  return x[0] > a.x1_lower && x[0] < a.x1_upper && x[1] >= a.x2_lower;
}

bool is_inside(const Eigen::Vector2d& x, const DesignBox& b) {
  return x[0] >= b.x1_min && x[0] <= b.x1_max && x[1] >= b.x2_min && x[1] <= b.x2_max;
}

void add_uncertainty(RootGroup& g, const QuadraticSurface& f1, const Target& t1,
                     const QuadraticSurface& f2, const Target& t2) {
  const auto v1 = f1.prediction_variance(g.x[0], g.x[1]);
  const auto v2 = f2.prediction_variance(g.x[0], g.x[1]);
  if (v1 && v2) g.fit_prediction_variance = Eigen::Vector2d(*v1, *v2);
  const auto J_inv = inverse_if_regular(g.jacobian);
  if (!J_inv) return;
  const auto propagate = [&](const Eigen::Vector2d& variances) -> Eigen::Matrix2d {
    return *J_inv * variances.asDiagonal() * J_inv->transpose();
  };
  const Eigen::Vector2d measured(t1.sd * t1.sd / t1.n, t2.sd * t2.sd / t2.n);
  g.covariance_measurement = propagate(measured);
  g.covariance = *g.covariance_measurement;
  if (g.fit_prediction_variance) {
    g.covariance_fit = propagate(*g.fit_prediction_variance);
    *g.covariance += *g.covariance_fit;
  }
}

}  // namespace

std::vector<double> x2_resultant(const QuadraticSurface& f1, double y1, const QuadraticSurface& f2,
                                 double y2) {
  const auto p = as_quadratic_in_x2(f1, y1);
  const auto q = as_quadratic_in_x2(f2, y2);
  Polynomial first, second;
  if (p.a[0] == 0.0 && q.a[0] == 0.0) {
    // Both linear in x2: the Sylvester matrix is 2x2 and the 4x4 formula vanishes identically.
    first = p.b * q.c;
    second = p.c * q.b;
  } else {
    // Sylvester determinant of a x^2 + b x + c and d x^2 + e x + f:
    // (a f - c d)^2 - (a e - b d)(b f - c e).
    const Polynomial af_cd = p.a * q.c - p.c * q.a;
    first = af_cd * af_cd;
    second = (p.a * q.b - p.b * q.a) * (p.b * q.c - p.c * q.b);
  }
  const double scale = std::max(max_abs_coefficient(first), max_abs_coefficient(second));
  Polynomial r = trimmed(first - second, scale);
  if (r.empty()) {
    throw std::domain_error(
        "the two response curves share a component: the system has infinitely many solutions");
  }
  return r;
}

std::vector<RootGroup> solve_surface_pair(const QuadraticSurface& f1, const Target& t1,
                                          const QuadraticSurface& f2, const Target& t2,
                                          const SolveOptions& options) {
  const double y1 = t1.mean, y2 = t2.mean;
  const auto p = as_quadratic_in_x2(f1, y1);
  const auto q = as_quadratic_in_x2(f2, y2);
  std::vector<RootGroup> groups;
  for (double x1 : real_roots(x2_resultant(f1, y1, f2, y2))) {
    for (double x2 : common_x2(p, q, x1)) {
      const Eigen::Vector2d x = polish(f1, y1, f2, y2, {x1, x2}, options.newton_steps);
      const Eigen::Vector2d r = residual_at(f1, y1, f2, y2, x);
      // The resultant's real roots are only candidates (a split double root, a root of a
      // degenerate factor): a group must actually solve both equations.
      if (std::abs(r[0]) > 1e-7 * (1 + residual_scale(f1, y1, x)) ||
          std::abs(r[1]) > 1e-7 * (1 + residual_scale(f2, y2, x))) {
        continue;
      }
      const bool duplicate = std::any_of(groups.begin(), groups.end(), [&](const RootGroup& g) {
        return (g.x - x).norm() <= 1e-7 * (1 + x.norm());
      });
      if (duplicate) continue;
      RootGroup g;
      g.x = x;
      g.residual = r;
      g.jacobian = jacobian_at(f1, f2, x);
      const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(g.jacobian).singularValues();
      g.condition_number = sv[1] > 0 ? sv[0] / sv[1] : std::numeric_limits<double>::infinity();
      g.admissible = is_admissible(x, options.admissible);
      g.inside_design_box = is_inside(x, options.design_box);
      add_uncertainty(g, f1, t1, f2, t2);
      groups.push_back(std::move(g));
    }
  }
  std::sort(groups.begin(), groups.end(),
            [](const RootGroup& a, const RootGroup& b) { return a.x[0] > b.x[0]; });
  return groups;
}

bool lacks_admissible_root_in_design_box(const std::vector<RootGroup>& groups) {
  return std::none_of(groups.begin(), groups.end(),
                      [](const RootGroup& g) { return g.admissible && g.inside_design_box; });
}

std::optional<RootGroup> closest_admissible_point(const QuadraticSurface& f1, const Target& t1,
                                                  const QuadraticSurface& f2, const Target& t2,
                                                  const SolveOptions& options) {
  const auto& box = options.design_box;
  const auto& adm = options.admissible;
  double lo1 = std::max(box.x1_min, adm.x1_lower), hi1 = std::min(box.x1_max, adm.x1_upper);
  const double lo2 = std::max(box.x2_min, adm.x2_lower), hi2 = box.x2_max;
  if (!(lo1 < hi1) || !(lo2 <= hi2)) return std::nullopt;
  // The x1 bounds of the admissible region are exclusive: stay a hair inside them.
  const double inset = 1e-9 * (hi1 - lo1);
  if (lo1 == adm.x1_lower) lo1 += inset;
  if (hi1 == adm.x1_upper) hi1 -= inset;
  const auto scale = [](const QuadraticSurface& f, const Target& t, const Eigen::Vector2d& x) {
    const double v = f.prediction_variance(x[0], x[1]).value_or(0.0) + t.sd * t.sd / t.n;
    return v > 0 ? std::sqrt(v) : 1.0;
  };
  const auto misfit = [&](const Eigen::Vector2d& x) {
    const Eigen::Vector2d r = residual_at(f1, t1.mean, f2, t2.mean, x);
    return std::pow(r[0] / scale(f1, t1, x), 2) + std::pow(r[1] / scale(f2, t2, x), 2);
  };
  constexpr int kCells = 100;
  Eigen::Vector2d best(lo1, lo2), lo(lo1, lo2), hi(hi1, hi2);
  double best_misfit = std::numeric_limits<double>::infinity();
  for (int pass = 0; pass < 6; ++pass) {
    const Eigen::Vector2d step = (hi - lo) / kCells;
    for (int i = 0; i <= kCells; ++i) {
      for (int j = 0; j <= kCells; ++j) {
        // Clamped: lo + kCells * step may round past hi, out of the region.
        const Eigen::Vector2d x =
            Eigen::Vector2d(lo[0] + i * step[0], lo[1] + j * step[1]).cwiseMin(hi);
        const double v = misfit(x);
        if (v < best_misfit) {
          best_misfit = v;
          best = x;
        }
      }
    }
    // Refine over the two cells either side of the best point, inside the region.
    lo = (best - 2 * step).cwiseMax(Eigen::Vector2d(lo1, lo2));
    hi = (best + 2 * step).cwiseMin(Eigen::Vector2d(hi1, hi2));
  }
  RootGroup g;
  g.exact = false;
  g.x = best;
  g.residual = residual_at(f1, t1.mean, f2, t2.mean, best);
  g.jacobian = jacobian_at(f1, f2, best);
  const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(g.jacobian).singularValues();
  g.condition_number = sv[1] > 0 ? sv[0] / sv[1] : std::numeric_limits<double>::infinity();
  g.admissible = is_admissible(best, adm);
  g.inside_design_box = is_inside(best, box);
  add_uncertainty(g, f1, t1, f2, t2);
  return g;
}

}  // namespace repose::analysis
