// Calibration sensitivities from fitted surfaces: the gradient at the root times the step, and
// its standard error from the coefficients' covariance, checked against a finite difference of
// the surface and against the variance of the gradient under sampled coefficients.
#include <catch2/catch.hpp>

#include <random>

#include <Eigen/Cholesky>

#include "repose/discrepancy/surface_sensitivity.hpp"
#include "repose/error.hpp"

using namespace repose::discrepancy;
using repose::analysis::QuadraticCovariance;
using repose::analysis::QuadraticSurface;

namespace {

QuadraticSurface surface(double b0, double b1, double b2, double b12, double b11, double b22,
                         double variance_scale) {
  QuadraticSurface s;
  s.coefficients << b0, b1, b2, b12, b11, b22;
  // A full, correlated covariance: a diagonal one would not test the cross terms.
  Eigen::Matrix<double, 6, 6> a;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = 0.1 * (i + 1) * (j == i ? 3.0 : 0.5 - 0.1 * j);
  s.covariance = QuadraticCovariance(variance_scale * a * a.transpose());
  return s;
}

const std::vector<std::string> kNames = {"static_friction", "rolling_friction"};

}  // namespace

TEST_CASE("Surface sensitivities are the gradient at the root times the step", "[discrepancy]") {
  const std::vector<ObservableKey> keys = {{"acrylic_box", "angle"},
                                           {"aluminium_cylinder", "fill_height"}};
  const std::vector<ObservableSurface> surfaces = {
      {{"aluminium_cylinder", "fill_height"},
       surface(0.08, -0.01, 0.05, 0.2, 0.03, -1.5, 1e-8),
       "cyl.json"},
      {{"acrylic_box", "angle"},
       surface(19.0, 47.6, 124.0, 277.7, -37.1, -1070.8, 1.0),
       "box.json"},
  };
  const Eigen::Vector2d root(0.285, 0.087), steps(0.15, 0.03);
  const auto s = surface_sensitivities(keys, surfaces, root, steps, kNames, "--fit");
  REQUIRE(s.size() == 2);
  CHECK(s[0].parameter == "static_friction");
  CHECK(s[1].parameter == "rolling_friction");
  CHECK(s[0].delta == 0.15);
  CHECK(s[0].method == kSurfaceMethod);
  // Box angle, by hand: d/dx1 = 47.6 + 277.7 x2 + 2 (-37.1) x1 at the root, times 0.15.
  CHECK(s[0].change[0] == Approx((47.6 + 277.7 * 0.087 - 2 * 37.1 * 0.285) * 0.15));
  CHECK(s[1].change[0] == Approx((124.0 + 277.7 * 0.285 - 2 * 1070.8 * 0.087) * 0.03));
  // Against a central difference of the surface itself, for the second key (order of keys,
  // not of surfaces).
  const auto& f = surfaces[0].surface;
  const double h = 1e-6;
  CHECK(s[0].change[1] ==
        Approx((f.value(root[0] + h, root[1]) - f.value(root[0] - h, root[1])) / (2 * h) * 0.15)
            .epsilon(1e-6));
  CHECK(s[1].change[1] ==
        Approx((f.value(root[0], root[1] + h) - f.value(root[0], root[1] - h)) / (2 * h) * 0.03)
            .epsilon(1e-6));

  // The standard error is the spread of the gradient over coefficients drawn from the
  // covariance (the gradient is linear in them, so the match is to sampling error only).
  const auto& box = surfaces[1].surface;
  const Eigen::Matrix<double, 6, 6> l = Eigen::LLT<QuadraticCovariance>(*box.covariance).matrixL();
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  const int draws = 40000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < draws; ++k) {
    Eigen::Matrix<double, 6, 1> z;
    for (int i = 0; i < 6; ++i) z[i] = normal(rng);
    QuadraticSurface drawn;
    drawn.coefficients = box.coefficients + l * z;
    const double g = drawn.gradient(root[0], root[1])[1] * 0.03;
    sum += g;
    sum2 += g * g;
  }
  const double sd = std::sqrt(sum2 / draws - (sum / draws) * (sum / draws));
  CHECK(s[1].standard_error[0] == Approx(sd).epsilon(0.02));
  CHECK(s[1].pairs[0] == 0);
}

TEST_CASE("Surface sensitivities refuse a missing, doubled or covariance-less surface",
          "[discrepancy]") {
  const std::vector<ObservableKey> keys = {{"acrylic_box", "angle"}};
  const Eigen::Vector2d root(0.3, 0.05), steps(0.1, 0.02);
  const auto f = surface(1, 2, 3, 4, 5, 6, 1.0);
  auto message = [&](const std::vector<ObservableSurface>& surfaces) {
    try {
      surface_sensitivities(keys, surfaces, root, steps, kNames, "--fit");
    } catch (const repose::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message({{{"aluminium_cylinder", "angle"}, f, "cyl.json"}}),
             Catch::Contains("--fit") && Catch::Contains("'acrylic_box', observable 'angle'"));
  CHECK_THAT(
      message({{{"acrylic_box", "angle"}, f, "a.json"}, {{"acrylic_box", "angle"}, f, "b.json"}}),
      Catch::Contains("two surfaces") && Catch::Contains("a.json") && Catch::Contains("b.json"));
  auto bare = f;
  bare.covariance.reset();
  CHECK_THAT(message({{{"acrylic_box", "angle"}, bare, "paper.json"}}),
             Catch::Contains("paper.json") && Catch::Contains("surface.covariance"));
}
