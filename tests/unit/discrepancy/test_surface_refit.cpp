// The base refit on the surfaces: on exact quadratic surfaces it finds the point the residual
// came from, where one linear step about the root cannot; against the box it stops on the
// bound at the constrained minimum (checked by brute force); on planes it is the linear step.
#include <catch2/catch.hpp>

#include <vector>

#include "repose/discrepancy/attribution.hpp"
#include "repose/discrepancy/surface_refit.hpp"

using namespace repose::discrepancy;
using repose::analysis::QuadraticSurface;

namespace {

QuadraticSurface surface(double b0, double b1, double b2, double b12, double b11, double b22) {
  QuadraticSurface s;
  s.coefficients << b0, b1, b2, b12, b11, b22;
  return s;
}

// Shaped like the smoke design's surfaces over mu_s in [0.1, 0.5], mu_r in [0.01, 0.09]:
// angles in degrees, heights in metres, curved in both factors.
const std::vector<QuadraticSurface> kSurfaces = {surface(10.0, 60.0, 150.0, 200.0, -60.0, -500.0),
                                                 surface(12.0, 70.0, 120.0, -80.0, -70.0, -300.0),
                                                 surface(0.05, 0.04, 0.15, 0.1, -0.03, -0.6),
                                                 surface(0.08, -0.03, 0.1, 0.2, 0.02, -0.4)};
const FactorBox kBox{{0.1, 0.01}, {0.5, 0.09}};

Eigen::MatrixXd weights() {  // 1 / sd^2: 0.5 deg, 0.5 deg, 1 mm, 1 mm
  return Eigen::Vector4d(4.0, 4.0, 1e6, 1e6).asDiagonal();
}

Eigen::VectorXd change(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
  Eigen::VectorXd d(4);
  for (int i = 0; i < 4; ++i)
    d[i] = kSurfaces[i].value(to[0], to[1]) - kSurfaces[i].value(from[0], from[1]);
  return d;
}

double chi_square_at(const Eigen::VectorXd& r, const Eigen::Vector2d& root,
                     const Eigen::Vector2d& x) {
  const Eigen::VectorXd e = r - change(root, x);
  return e.dot(weights() * e);
}

}  // namespace

TEST_CASE("The surface refit finds the point the residual came from", "[discrepancy]") {
  const Eigen::Vector2d root(0.22, 0.075), truth(0.38, 0.035);
  const Eigen::VectorXd r = change(root, truth);  // measured = model at truth, runs at root
  const auto fit = refit_on_surfaces(r, weights(), kSurfaces, root, kBox);
  CHECK(fit.point[0] == Approx(truth[0]).margin(1e-9));
  CHECK(fit.point[1] == Approx(truth[1]).margin(1e-9));
  CHECK(fit.chi_square < 1e-12);
  CHECK(fit.residual.cwiseAbs().maxCoeff() < 1e-7);
  CHECK_FALSE(fit.on_boundary);

  // One linear step about the root leaves a residual (chi^2 0.17 here, against the refit's
  // rounding): the surfaces' curvature over this distance is what the refit has to follow.
  Eigen::MatrixXd j(4, 2);
  for (int i = 0; i < 4; ++i) j.row(i) = kSurfaces[i].gradient(root[0], root[1]);
  const auto linear = weighted_least_squares(r, weights(), j);
  CHECK(linear.chi_square > 0.1);
}

TEST_CASE("The surface refit stops on the bound at the constrained minimum", "[discrepancy]") {
  const Eigen::Vector2d root(0.3, 0.05), truth(0.62, 0.02);  // truth beyond mu_s = 0.5
  const Eigen::VectorXd r = change(root, truth);
  const auto fit = refit_on_surfaces(r, weights(), kSurfaces, root, kBox);
  CHECK(fit.on_boundary);
  CHECK(fit.point[0] == Approx(0.5).margin(1e-12));
  CHECK(fit.chi_square == Approx(chi_square_at(r, root, fit.point)).epsilon(1e-12));
  // No point of a grid ten times finer than the search's is lower.
  double brute = fit.chi_square;
  for (int a = 0; a <= 1000; ++a)
    for (int b = 0; b <= 1000; ++b) {
      const Eigen::Vector2d x(0.1 + 0.4 * a / 1000.0, 0.01 + 0.08 * b / 1000.0);
      brute = std::min(brute, chi_square_at(r, root, x));
    }
  CHECK(fit.chi_square <= brute * (1 + 1e-9));
  CHECK(fit.chi_square > 1.0);  // the bound costs something: the truth is outside
}

TEST_CASE("On planes the surface refit is the linear step", "[discrepancy]") {
  const std::vector<QuadraticSurface> planes = {surface(10, 60, 150, 0, 0, 0),
                                                surface(12, 70, -120, 0, 0, 0),
                                                surface(0.05, 0.04, 0.15, 0, 0, 0)};
  const Eigen::MatrixXd w = Eigen::Vector3d(4.0, 4.0, 1e6).asDiagonal();
  const Eigen::Vector3d r(1.3, -0.4, 0.002);  // not in the span: a residual is left
  const Eigen::Vector2d root(0.3, 0.05);
  const auto fit = refit_on_surfaces(r, w, planes, root, kBox);
  Eigen::MatrixXd j(3, 2);
  for (int i = 0; i < 3; ++i) j.row(i) = planes[i].gradient(0, 0);
  const auto linear = weighted_least_squares(r, w, j);
  REQUIRE_FALSE(fit.on_boundary);
  CHECK(fit.chi_square == Approx(linear.chi_square).epsilon(1e-9));
  CHECK(fit.point[0] - root[0] == Approx(linear.coefficients[0]).epsilon(1e-7));
  CHECK(fit.point[1] - root[1] == Approx(linear.coefficients[1]).epsilon(1e-7));
}

TEST_CASE("The surface refit refuses a root outside the box and mismatched sizes",
          "[discrepancy]") {
  const Eigen::VectorXd r = Eigen::VectorXd::Zero(4);
  CHECK_THROWS_AS(refit_on_surfaces(r, weights(), kSurfaces, {0.6, 0.05}, kBox),
                  std::invalid_argument);
  CHECK_THROWS_AS(
      refit_on_surfaces(r, weights(), kSurfaces, {0.3, 0.05}, FactorBox{{0.5, 0.01}, {0.1, 0.09}}),
      std::invalid_argument);
  CHECK_THROWS_AS(
      refit_on_surfaces(Eigen::VectorXd::Zero(3), weights(), kSurfaces, {0.3, 0.05}, kBox),
      std::invalid_argument);
}
