// The bounded recalibration step: least squares with bounds on the coefficients, checked
// against the optimality (KKT) conditions of the convex problem and against feasible points.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "linear_problem.hpp"
#include "repose/discrepancy/bounded_least_squares.hpp"

using namespace repose::discrepancy;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double chi_square_of(const Eigen::VectorXd& r, const Eigen::MatrixXd& w, const Eigen::MatrixXd& x,
                     const Eigen::VectorXd& b) {
  const Eigen::VectorXd e = r - x * b;
  return e.dot(w * e);
}

// -d(chi^2 / 2)/db: positive where raising the coefficient would lower chi^2.
Eigen::VectorXd descent(const Eigen::VectorXd& r, const Eigen::MatrixXd& w,
                        const Eigen::MatrixXd& x, const Eigen::VectorXd& b) {
  return x.transpose() * (w * (r - x * b));
}

}  // namespace

TEST_CASE("a feasible unbounded fit is returned as it is", "[discrepancy][bounded]") {
  const auto p = linear_problem::make_problem();
  Eigen::MatrixXd x(linear_problem::kObservables, 3);
  x << p.calibration, p.candidates[0].change;
  std::mt19937_64 rng(7);
  const Eigen::VectorXd r = linear_problem::observe(p, Eigen::Vector2d(0.3, -0.5), 0, 2.0, rng);
  const LinearFit free = weighted_least_squares(r, p.weights, x);
  const BoundedFit b = bounded_least_squares(r, p.weights, x, Eigen::Vector3d::Constant(-kInf),
                                             Eigen::Vector3d::Constant(kInf));
  CHECK_FALSE(b.any_active());
  CHECK((b.fit.coefficients - free.coefficients).norm() < 1e-12);
  CHECK(b.fit.chi_square == Approx(free.chi_square));
  CHECK(b.fit.dof == free.dof);
  CHECK((b.fit.covariance - free.covariance).norm() < 1e-12);
}

TEST_CASE("one column bounded below its free value lands on the bound", "[discrepancy][bounded]") {
  // r = 2 x exactly: the free coefficient is 2; bounded to [-1, 0.5] it is 0.5, with nothing
  // left to fit, so no free parameter, zero covariance and n dof.
  Eigen::VectorXd x(4), r(4);
  x << 1.0, 2.0, -1.0, 0.5;
  r = 2.0 * x;
  const Eigen::MatrixXd w = Eigen::MatrixXd::Identity(4, 4);
  const BoundedFit b = bounded_least_squares(r, w, x, Eigen::VectorXd::Constant(1, -1.0),
                                             Eigen::VectorXd::Constant(1, 0.5));
  REQUIRE(b.active.size() == 1);
  CHECK(b.active[0] == Bound::upper);
  CHECK(b.fit.coefficients[0] == 0.5);
  CHECK(b.fit.covariance(0, 0) == 0.0);
  CHECK(b.fit.parameters == 0);
  CHECK(b.fit.dof == 4);
  CHECK(b.fit.chi_square == Approx(1.5 * 1.5 * x.squaredNorm()));
}

TEST_CASE("the other coefficients are refitted, not left where the free fit had them",
          "[discrepancy][bounded]") {
  // Two correlated columns: holding the first at its bound moves the second. Clamping the free
  // fit's first coefficient and keeping its second (what a clamp after the fact does) fits worse.
  const auto p = linear_problem::make_problem();
  Eigen::MatrixXd x(linear_problem::kObservables, 3);
  x << p.calibration, p.candidates[1].change;  // the near-mimic: strongly correlated with J
  std::mt19937_64 rng(11);
  const Eigen::VectorXd r = linear_problem::observe(p, Eigen::Vector2d(1.5, -0.5), 1, 1.0, rng);
  const LinearFit free = weighted_least_squares(r, p.weights, x);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(-kInf), hi = Eigen::Vector3d::Constant(kInf);
  hi[0] = free.coefficients[0] - 0.5;  // the free fit's first coefficient is out of bounds
  const BoundedFit b = bounded_least_squares(r, p.weights, x, lo, hi);
  CHECK(b.active[0] == Bound::upper);
  CHECK(b.fit.coefficients[0] == hi[0]);
  CHECK(std::abs(b.fit.coefficients[1] - free.coefficients[1]) > 0.05);
  Eigen::VectorXd clamped = free.coefficients;
  clamped[0] = hi[0];
  CHECK(chi_square_of(r, p.weights, x, clamped) > b.fit.chi_square + 1e-6);
  CHECK(b.fit.chi_square >= free.chi_square);
  CHECK(b.fit.dof == linear_problem::kObservables - 2);
}

TEST_CASE("random bounded problems meet the optimality conditions", "[discrepancy][bounded]") {
  std::mt19937_64 rng(2021);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int with_bounds_active = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 6, m = 3;
    Eigen::MatrixXd x(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) x(i, j) = normal(rng);
    x.col(2) += 0.8 * x.col(0);  // correlated, as a candidate with mu_s is
    Eigen::VectorXd sd(n), r(n);
    for (int i = 0; i < n; ++i) {
      sd[i] = 0.2 + unit(rng);
      r[i] = 3.0 * normal(rng);
    }
    const Eigen::MatrixXd w = sd.array().square().inverse().matrix().asDiagonal();
    Eigen::Vector3d lo, hi;
    for (int j = 0; j < m; ++j) {
      lo[j] = -unit(rng);
      hi[j] = unit(rng);
    }
    lo[2] = -kInf;  // a strength with no bound of its own here
    const BoundedFit b = bounded_least_squares(r, w, x, lo, hi);
    with_bounds_active += b.any_active();
    const Eigen::VectorXd g = descent(r, w, x, b.fit.coefficients);
    const double scale = std::max(1.0, g.cwiseAbs().maxCoeff());
    for (int j = 0; j < m; ++j) {
      const double v = b.fit.coefficients[j];
      REQUIRE(v >= lo[j]);
      REQUIRE(v <= hi[j]);
      switch (b.active[j]) {
        case Bound::free:
          CHECK(std::abs(g[j]) < 1e-9 * scale);
          break;
        case Bound::lower:
          CHECK(v == lo[j]);
          CHECK(g[j] <= 1e-9 * scale);
          break;
        case Bound::upper:
          CHECK(v == hi[j]);
          CHECK(g[j] >= -1e-9 * scale);
          break;
      }
    }
    // No feasible point fits better.
    for (int k = 0; k < 50; ++k) {
      Eigen::Vector3d y;
      for (int j = 0; j < m; ++j) {
        const double a = std::isfinite(lo[j]) ? lo[j] : hi[j] - 5.0;
        y[j] = a + (hi[j] - a) * unit(rng);
      }
      REQUIRE(chi_square_of(r, w, x, y) >= b.fit.chi_square - 1e-9);
    }
    CHECK(b.fit.chi_square == Approx(chi_square_of(r, w, x, b.fit.coefficients)));
  }
  CHECK(with_bounds_active > 100);  // the bounds were mostly in play
}

TEST_CASE("bad bounds are refused", "[discrepancy][bounded]") {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Identity(3, 2);
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(3);
  const Eigen::MatrixXd w = Eigen::MatrixXd::Identity(3, 3);
  CHECK_THROWS_AS(bounded_least_squares(r, w, x, Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)),
                  std::invalid_argument);
  CHECK_THROWS_AS(bounded_least_squares(r, w, x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()),
                  std::invalid_argument);
  Eigen::MatrixXd dependent(3, 2);
  dependent << 1, 2, 1, 2, 1, 2;
  CHECK_THROWS_AS(
      bounded_least_squares(r, w, dependent, Eigen::Vector2d::Zero(), Eigen::Vector2d::Ones()),
      std::invalid_argument);
}
