// Root solver on surfaces whose intersections are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/analysis/root_solver.hpp"

using namespace repose::analysis;

namespace {

QuadraticSurface surface(double b0, double b1, double b2, double b12, double b11, double b22) {
  QuadraticSurface s;
  s.coefficients << b0, b1, b2, b12, b11, b22;
  return s;
}

// (p x1 + q x2 + r)(s x1 + t x2 + u) + offset, expanded.
QuadraticSurface line_pair(const double l[3], const double m[3], double offset) {
  return surface(l[2] * m[2] + offset, l[0] * m[2] + l[2] * m[0], l[1] * m[2] + l[2] * m[1],
                 l[0] * m[1] + l[1] * m[0], l[0] * m[0], l[1] * m[1]);
}

// Line through two points as (p, q, r) with p x1 + q x2 + r = 0.
void line_through(const double a[2], const double b[2], double out[3]) {
  out[0] = b[1] - a[1];
  out[1] = a[0] - b[0];
  out[2] = -(out[0] * a[0] + out[1] * a[1]);
}

}  // namespace

TEST_CASE("Two line-pair conics meet at the four chosen points", "[analysis][roots]") {
  // Pencil of conics through four points: (P1P2)(P3P4) and (P1P3)(P2P4).
  const double P[4][2] = {{0.42, 0.071}, {0.33, 0.012}, {0.21, 0.083}, {0.12, 0.034}};
  double l12[3], l34[3], l13[3], l24[3];
  line_through(P[0], P[1], l12);
  line_through(P[2], P[3], l34);
  line_through(P[0], P[2], l13);
  line_through(P[1], P[3], l24);
  const auto f1 = line_pair(l12, l34, 30.0);
  const auto f2 = line_pair(l13, l24, -4.0);
  const auto roots = solve_surface_pair(f1, {30.0, 0, 1}, f2, {-4.0, 0, 1});
  REQUIRE(roots.size() == 4);
  for (int i = 0; i < 4; ++i) {  // P is listed by x1 descending, as the roots are sorted
    CHECK(roots[i].x[0] == Approx(P[i][0]).margin(1e-12));
    CHECK(roots[i].x[1] == Approx(P[i][1]).margin(1e-12));
    CHECK(roots[i].inside_design_box);
    CHECK(roots[i].admissible);
    CHECK(std::isfinite(roots[i].condition_number));
    CHECK(roots[i].condition_number >= 1.0);
  }
}

TEST_CASE("Circle and parabola: only two real intersections", "[analysis][roots]") {
  // x1^2 + x2^2 = 1 and x2 - x1^2 = 0 (linear in x2): x1^2 = (sqrt 5 - 1) / 2.
  const auto circle = surface(0, 0, 0, 0, 1, 1);
  const auto parabola = surface(0, 0, 1, 0, -1, 0);
  const auto roots = solve_surface_pair(circle, {1.0, 0, 1}, parabola, {0.0, 0, 1});
  REQUIRE(roots.size() == 2);
  const double g = (std::sqrt(5.0) - 1) / 2;
  CHECK(roots[0].x[0] == Approx(std::sqrt(g)).epsilon(1e-13));
  CHECK(roots[1].x[0] == Approx(-std::sqrt(g)).epsilon(1e-13));
  for (const auto& r : roots) CHECK(r.x[1] == Approx(g).epsilon(1e-13));
  CHECK_FALSE(roots[0].admissible);  // x1 = 0.786 > 0.5
  CHECK_FALSE(roots[1].admissible);  // x1 < 0
  // Exact Jacobian rows: (2 x1, 2 x2) and (-2 x1, 1).
  CHECK(roots[0].jacobian(0, 0) == Approx(2 * std::sqrt(g)));
  CHECK(roots[0].jacobian(0, 1) == Approx(2 * g));
  CHECK(roots[0].jacobian(1, 0) == Approx(-2 * std::sqrt(g)));
  CHECK(roots[0].jacobian(1, 1) == Approx(1.0));
}

TEST_CASE("Circle and ellipse: symmetric roots from a doubled resultant", "[analysis][roots]") {
  // x1^2 + x2^2 = 1, x1^2/4 + 4 x2^2 = 1: resultant (3 - 15/4 x1^2)^2, double roots at
  // x1 = +-2/sqrt5, each with both x2 = +-1/sqrt5.
  const auto circle = surface(0, 0, 0, 0, 1, 1);
  const auto ellipse = surface(0, 0, 0, 0, 0.25, 4);
  const auto roots = solve_surface_pair(circle, {1.0, 0, 1}, ellipse, {1.0, 0, 1});
  REQUIRE(roots.size() == 4);
  const double a = 2 / std::sqrt(5.0), b = 1 / std::sqrt(5.0);
  int seen[2][2] = {{0, 0}, {0, 0}};
  for (const auto& r : roots) {
    CHECK(std::abs(r.x[0]) == Approx(a).epsilon(1e-9));
    CHECK(std::abs(r.x[1]) == Approx(b).epsilon(1e-9));
    ++seen[r.x[0] > 0][r.x[1] > 0];
  }
  CHECK(seen[0][0] == 1);
  CHECK(seen[0][1] == 1);
  CHECK(seen[1][0] == 1);
  CHECK(seen[1][1] == 1);
}

TEST_CASE("No real intersection and coincident curves", "[analysis][roots]") {
  const auto circle = surface(0, 0, 0, 0, 1, 1);
  const auto far_circle = surface(9, -6, 0, 0, 1, 1);  // (x1 - 3)^2 + x2^2
  CHECK(solve_surface_pair(circle, {1.0, 0, 1}, far_circle, {1.0, 0, 1}).empty());
  const auto scaled = surface(0, 0, 0, 0, 3, 3);
  CHECK_THROWS_AS(solve_surface_pair(circle, {1.0, 0, 1}, scaled, {3.0, 0, 1}), std::domain_error);
}

TEST_CASE("Both surfaces linear in x2", "[analysis][roots]") {
  // x2 = x1^2 - 0.2 and x2 = 0.5 x1 + 0.1: x1^2 - 0.5 x1 - 0.3 = 0.
  const auto f1 = surface(-0.2, 0, -1, 0, 1, 0);
  const auto f2 = surface(0.1, 0.5, -1, 0, 0, 0);
  const auto roots = solve_surface_pair(f1, {0.0, 0, 1}, f2, {0.0, 0, 1});
  REQUIRE(roots.size() == 2);
  const double d = std::sqrt(0.25 + 1.2);
  CHECK(roots[0].x[0] == Approx((0.5 + d) / 2).epsilon(1e-13));
  CHECK(roots[1].x[0] == Approx((0.5 - d) / 2).epsilon(1e-13));
  for (const auto& r : roots) CHECK(r.x[1] == Approx(0.5 * r.x[0] + 0.1).epsilon(1e-13));
}

TEST_CASE("Propagated covariance matches re-solving with perturbed targets", "[analysis][roots]") {
  // Surfaces with a known coefficient covariance, so both parts of the uncertainty exist.
  auto f1 = surface(11.0, 76.6, 78.7, 299.4, -87.2, -601.0);
  auto f2 = surface(13.6, 85.8, 88.7, -46.6, -96.3, -80.0);
  QuadraticCovariance c1 = QuadraticCovariance::Identity() * 0.04;
  QuadraticCovariance c2 = QuadraticCovariance::Identity() * 0.09;
  c1(0, 1) = c1(1, 0) = -0.01;
  f1.covariance = c1;
  f2.covariance = c2;
  const Target t1{22.73, 0.93, 5}, t2{26.56, 1.47, 5};
  const auto roots = solve_surface_pair(f1, t1, f2, t2);
  REQUIRE(roots.size() == 4);
  const auto& r = roots[3];  // the one inside the design box
  REQUIRE(r.inside_design_box);
  // d(root)/d(target) by central differences of the whole solver.
  const double h = 1e-5;
  Eigen::Matrix2d D;
  for (int k = 0; k < 2; ++k) {
    Target up1 = t1, dn1 = t1, up2 = t2, dn2 = t2;
    (k == 0 ? up1 : up2).mean += h;
    (k == 0 ? dn1 : dn2).mean -= h;
    const auto up = solve_surface_pair(f1, up1, f2, up2)[3].x;
    const auto dn = solve_surface_pair(f1, dn1, f2, dn2)[3].x;
    D.col(k) = (up - dn) / (2 * h);
  }
  const Eigen::Vector2d meas(0.93 * 0.93 / 5, 1.47 * 1.47 / 5);
  const Eigen::Matrix2d expected_meas = D * meas.asDiagonal() * D.transpose();
  const Eigen::Vector2d fitvar(f1.prediction_variance(r.x[0], r.x[1]).value(),
                               f2.prediction_variance(r.x[0], r.x[1]).value());
  // phi^T C phi by hand for f2 (C = 0.09 I).
  const auto phi = quadratic_basis(r.x[0], r.x[1]);
  CHECK(fitvar[1] == Approx(0.09 * phi.squaredNorm()).epsilon(1e-12));
  const Eigen::Matrix2d expected_fit = D * fitvar.asDiagonal() * D.transpose();
  REQUIRE(r.covariance_measurement.has_value());
  REQUIRE(r.covariance_fit.has_value());
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      CHECK((*r.covariance_measurement)(i, j) == Approx(expected_meas(i, j)).epsilon(1e-6));
      CHECK((*r.covariance_fit)(i, j) == Approx(expected_fit(i, j)).epsilon(1e-6));
      CHECK((*r.covariance)(i, j) ==
            Approx(expected_meas(i, j) + expected_fit(i, j)).epsilon(1e-6));
    }
  }
}

TEST_CASE("Tangent circles: a singular root, then two ill-conditioned ones", "[analysis][roots]") {
  // x1^2 + x2^2 = 1 and (x1 - 2)^2 + x2^2 = y2: tangent at (1, 0) when y2 = 1.
  const auto left = surface(0, 0, 0, 0, 1, 1);
  const auto right = surface(4, -4, 0, 0, 1, 1);
  const auto touching = solve_surface_pair(left, {1.0, 0, 1}, right, {1.0, 0, 1});
  REQUIRE(touching.size() == 1);
  CHECK(touching[0].x[0] == Approx(1.0).epsilon(1e-12));
  CHECK(touching[0].x[1] == Approx(0.0).margin(1e-12));
  CHECK(std::isinf(touching[0].condition_number));
  CHECK_FALSE(touching[0].covariance.has_value());  // J is singular: nothing to propagate

  // Overlapping by 1e-6: x1 = 1 - 2.5e-7, x2 = +-sqrt(1 - x1^2).
  const auto crossing = solve_surface_pair(left, {1.0, 0, 1}, right, {1.0 + 1e-6, 0, 1});
  REQUIRE(crossing.size() == 2);
  const double x1 = 1 - 2.5e-7;
  for (const auto& r : crossing) {
    CHECK(r.x[0] == Approx(x1).epsilon(1e-12));
    CHECK(std::abs(r.x[1]) == Approx(std::sqrt(1 - x1 * x1)).epsilon(1e-6));
    CHECK(r.condition_number > 1e3);
    CHECK(r.covariance.has_value());
  }
  CHECK(crossing[0].x[1] * crossing[1].x[1] < 0);

  // Apart by 1e-6: no real intersection.
  CHECK(solve_surface_pair(left, {1.0, 0, 1}, right, {1.0 - 1e-6, 0, 1}).empty());
}

TEST_CASE("No admissible root: the closest admissible point, on the bounds", "[analysis][roots]") {
  // f1 = x1, f2 = x1 + x2 with targets 0.6, 0.65: the only root (0.6, 0.05) has x1 >= 0.5.
  // Inside x1 < 0.5, x2 <= 0.09 (unit scales: no covariance, sd 0) the sum of squares
  // (x1 - 0.6)^2 + (x1 + x2 - 0.65)^2 falls towards both bounds, so the answer is their corner.
  const auto f1 = surface(0, 1, 0, 0, 0, 0), f2 = surface(0, 1, 1, 0, 0, 0);
  const Target t1{0.6, 0.0, 1}, t2{0.65, 0.0, 1};
  const auto roots = solve_surface_pair(f1, t1, f2, t2);
  REQUIRE(roots.size() == 1);
  CHECK_FALSE(roots[0].admissible);
  const auto g = closest_admissible_point(f1, t1, f2, t2);
  REQUIRE(g);
  CHECK_FALSE(g->exact);
  CHECK(g->admissible);
  CHECK(g->inside_design_box);
  CHECK(g->x[0] == Approx(0.5).margin(1e-6));
  CHECK(g->x[0] < 0.5);  // the admissible bound is exclusive
  CHECK(g->x[1] == Approx(0.09).margin(1e-9));
  CHECK(g->residual[0] == Approx(-0.1).margin(1e-6));
  CHECK(g->residual[1] == Approx(-0.06).margin(1e-6));
}

TEST_CASE("Closest admissible point: an interior minimum, weighted by the targets' spread",
          "[analysis][roots]") {
  // f1 = x1 + 10 x2, f2 = x1 - 10 x2: the targets (1.2, -0.2) meet only at x1 = 0.5.
  // With sd_1^2 / n = 4 sd_2^2 / n the misfit (x1 + 10 x2 - 1.2)^2 / 4 + (x1 - 10 x2 + 0.2)^2
  // at fixed x1 is least at 10 x2 = (1.2 - x1 + 4 (x1 + 0.2)) / 5 = 0.4 + 0.6 x1, which is
  // inside the box for x1 near 0.5, and the best x1 < 0.5 is then the bound.
  const auto f1 = surface(0, 1, 10, 0, 0, 0), f2 = surface(0, 1, -10, 0, 0, 0);
  const Target t1{1.2, 0.2, 1}, t2{-0.2, 0.1, 1};
  const auto g = closest_admissible_point(f1, t1, f2, t2);
  REQUIRE(g);
  CHECK(g->x[0] == Approx(0.5).margin(1e-6));
  CHECK(g->x[1] == Approx((0.4 + 0.6 * 0.5) / 10).margin(1e-6));
  // A region that misses the design box has no closest point.
  SolveOptions outside;
  outside.admissible.x1_upper = 0.05;
  CHECK_FALSE(closest_admissible_point(f1, t1, f2, t2, outside));
}

TEST_CASE("An admissible root outside the design box still calls for the closest point",
          "[analysis][roots]") {
  // f1 = x1, f2 = x1 + x2 with targets 0.3, 0.5: the one root (0.3, 0.2) is admissible but
  // has x2 > 0.09, out of the design box, where the surfaces are extrapolations. In the box
  // (x1 - 0.3)^2 + (x1 + x2 - 0.5)^2 is least on x2 = 0.09 at x1 = (0.3 + 0.41) / 2.
  const auto f1 = surface(0, 1, 0, 0, 0, 0), f2 = surface(0, 1, 1, 0, 0, 0);
  const Target t1{0.3, 0.0, 1}, t2{0.5, 0.0, 1};
  const auto roots = solve_surface_pair(f1, t1, f2, t2);
  REQUIRE(roots.size() == 1);
  CHECK(roots[0].admissible);
  CHECK_FALSE(roots[0].inside_design_box);
  CHECK(lacks_admissible_root_in_design_box(roots));
  const auto g = closest_admissible_point(f1, t1, f2, t2);
  REQUIRE(g);
  CHECK(g->inside_design_box);
  CHECK(g->x[0] == Approx(0.355).margin(1e-6));
  CHECK(g->x[1] == Approx(0.09).margin(1e-9));
  // The same root inside a wider box needs nothing more.
  SolveOptions wide;
  wide.design_box.x2_max = 0.3;
  CHECK_FALSE(lacks_admissible_root_in_design_box(solve_surface_pair(f1, t1, f2, t2, wide)));
  // A root inside the box but inadmissible (x1 >= the bound) does not do either.
  SolveOptions strict;
  strict.admissible.x1_upper = 0.25;
  strict.design_box.x2_max = 0.3;
  CHECK(lacks_admissible_root_in_design_box(solve_surface_pair(f1, t1, f2, t2, strict)));
}
