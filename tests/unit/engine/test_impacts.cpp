// Binary impacts against Hertz theory and the restitution coefficient.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"

using namespace repose;

namespace {

struct ImpactResult {
  double restitution, duration, peak_overlap;
};

// Two equal spheres approaching head-on along x at relative speed v.
ImpactResult sphere_sphere(double e, double v) {
  const double r = 0.004;
  auto spec = test::sphere_scene(r, e, 0.0, 0.0);
  Solver s(spec);
  s.add_clump({0, Vec3(-r - 1e-5, 0, 0), Quat::Identity(), Vec3(0.5 * v, 0, 0)});
  s.add_clump({0, Vec3(r + 1e-5, 0, 0), Quat::Identity(), Vec3(-0.5 * v, 0, 0)});
  double t_start = -1, t_end = -1, peak = 0;
  for (int k = 0; k < 2000000 && t_end < 0; ++k) {
    s.step();
    const double gap = (s.position(1) - s.position(0)).norm() - 2 * r;
    if (gap < 0) {
      if (t_start < 0) t_start = s.time();
      peak = std::max(peak, -gap);
    } else if (t_start >= 0) {
      t_end = s.time();
    }
  }
  REQUIRE(t_end > 0);
  const double v_after = s.velocity(1).x() - s.velocity(0).x();
  return {v_after / v, t_end - t_start, peak};
}

ImpactResult sphere_wall(double e, double v) {
  const double r = 0.004;
  auto spec = test::sphere_scene(r, e, 0.0, 0.0);
  spec.walls.push_back(test::plane_wall("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  Solver s(spec);
  s.add_clump({0, Vec3(0, 0, r + 1e-5), Quat::Identity(), Vec3(0, 0, -v)});
  double t_start = -1, t_end = -1, peak = 0;
  for (int k = 0; k < 2000000 && t_end < 0; ++k) {
    s.step();
    const double gap = s.position(0).z() - r;
    if (gap < 0) {
      if (t_start < 0) t_start = s.time();
      peak = std::max(peak, -gap);
    } else if (t_start >= 0) {
      t_end = s.time();
    }
  }
  REQUIRE(t_end > 0);
  return {s.velocity(0).z() / v, t_end - t_start, peak};
}

// Hertz theory for an elastic impact: peak overlap and duration (2 * integral_0^1 of
// (1 - x^(5/2))^(-1/2) dx = 2.9432 times d_max / v, computed here independently).
struct Hertz {
  double peak, duration;
};
Hertz hertz(double m_star, double r_star, double e_star, double v) {
  const double dmax = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  // substitute x = 1 - u^2 to remove the end-point singularity
  const int n = 200000;
  double integral = 0;
  for (int k = 0; k < n; ++k) {
    const double u = (k + 0.5) / n;
    const double x = 1 - u * u;
    integral += 2 * u / std::sqrt(1 - std::pow(x, 2.5)) / n;
  }
  return {dmax, 2 * integral * dmax / v};
}

}  // namespace

TEST_CASE("sphere-sphere impact restitution equals the input", "[engine][contact]") {
  for (double e : {0.37, 0.5, 0.9}) {
    for (double v : {0.2, 2.0}) {
      INFO("e = " << e << ", v = " << v);
      CHECK(sphere_sphere(e, v).restitution == Approx(e).epsilon(0.005));
    }
  }
}

TEST_CASE("sphere-wall impact restitution equals the input", "[engine][contact]") {
  for (double e : {0.37, 0.5, 0.9}) {
    for (double v : {0.2, 2.0}) {
      INFO("e = " << e << ", v = " << v);
      CHECK(sphere_wall(e, v).restitution == Approx(e).epsilon(0.005));
    }
  }
}

TEST_CASE("elastic impacts: duration and peak overlap follow Hertz", "[engine][contact]") {
  const double r = 0.004, rho = 2500;
  const double m = rho * 4.0 / 3.0 * M_PI * r * r * r;
  const double es = test::e_star_same(0.3, 1e8);
  for (double v : {0.2, 2.0}) {
    INFO("v = " << v);
    auto pp = sphere_sphere(1.0, v);
    auto th = hertz(m / 2, r / 2, es, v);
    CHECK(pp.restitution == Approx(1.0).epsilon(0.002));
    CHECK(pp.duration == Approx(th.duration).epsilon(0.01));
    CHECK(pp.peak_overlap == Approx(th.peak).epsilon(0.01));
    auto pw = sphere_wall(1.0, v);
    auto tw = hertz(m, r, es, v);
    CHECK(pw.duration == Approx(tw.duration).epsilon(0.01));
    CHECK(pw.peak_overlap == Approx(tw.peak).epsilon(0.01));
  }
}
