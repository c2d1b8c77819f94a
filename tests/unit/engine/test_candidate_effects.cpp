// Engine features that the model lacks by default and that closing the loop can switch on:
// linear cohesion and EPSD rolling resistance, each against its own law.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"

using namespace repose;

namespace {
constexpr double kR = 0.005;

SimulationSpec cohesive_floor(double energy_density, double g) {
  auto spec = test::sphere_scene(kR, 0.37, 0.3, 0.0, 1e7, 0.05);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      Interaction in{0.37, 0.3, 0.0};
      in.cohesion_energy_density = energy_density;
      spec.materials.set_interaction(a, b, in);
    }
  spec.gravity = Vec3(0, 0, g);
  spec.contact[ContactKind::kCohesion] = default_selection(ContactKind::kCohesion, "linear");
  spec.walls.push_back(test::plane_wall("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  return spec;
}
}  // namespace

TEST_CASE("cohesion: a sphere rests at the overlap where Hertz balances weight plus attraction",
          "[engine][effects]") {
  const double k = 2e5;  // J/m^3
  auto spec = cohesive_floor(k, -9.81);
  Solver s(spec);
  s.add_clump({0, Vec3(0, 0, kR), Quat::Identity()});
  while (s.time() < 0.05) s.step();
  const double es = test::e_star_same(0.3, 1e7);
  const double mg = spec.templates[0].mass * 9.81;
  // 4/3 E* sqrt(R) d^1.5 - k pi R d = m g, solved by bisection.
  auto net = [&](double d) {
    return 4.0 / 3.0 * es * std::sqrt(kR) * std::pow(d, 1.5) - k * M_PI * kR * d - mg;
  };
  double lo = 1e-12, hi = 1e-3;
  for (int i = 0; i < 200; ++i) (net(0.5 * (lo + hi)) > 0 ? hi : lo) = 0.5 * (lo + hi);
  const double d_theory = 0.5 * (lo + hi);
  const double d_sim = kR - s.position(0).z();
  CHECK(d_sim == Approx(d_theory).epsilon(0.01));
  // Without cohesion it would sink less: the attraction is really there.
  const double d_dry = std::pow(3 * mg / (4 * es * std::sqrt(kR)), 2.0 / 3.0);
  CHECK(d_theory > 1.5 * d_dry);
}

TEST_CASE("cohesion: a pull below the largest attraction holds, above it detaches",
          "[engine][effects]") {
  const double k = 2e5;
  const double es = test::e_star_same(0.3, 1e7);
  // Largest attraction: d* where k pi R = 2 E* sqrt(R) sqrt(d*).
  const double ds = std::pow(k * M_PI * kR / (2 * es * std::sqrt(kR)), 2);
  const double pull_max = k * M_PI * kR * ds - 4.0 / 3.0 * es * std::sqrt(kR) * std::pow(ds, 1.5);
  const double m = test::sphere_scene(kR, 0.37, 0.3, 0.0).templates[0].mass;
  for (double fraction : {0.8, 1.2}) {
    INFO("pull = " << fraction << " of the largest attraction");
    auto spec = cohesive_floor(k, fraction * pull_max / m);  // "gravity" pulls away from the floor
    // Start at rest where the attraction balances the pull on its stable branch (d > d*; the
    // branch below d* is unstable), or at d* itself when no balance exists.
    auto attraction = [&](double d) {
      return k * M_PI * kR * d - 4.0 / 3.0 * es * std::sqrt(kR) * std::pow(d, 1.5);
    };
    double lo = ds, hi = 2.25 * ds;  // the attraction falls from its top at d* to 0 at 2.25 d*
    for (int i = 0; i < 200 && fraction < 1; ++i)
      (attraction(0.5 * (lo + hi)) > fraction * pull_max ? lo : hi) = 0.5 * (lo + hi);
    Solver s(spec);
    s.add_clump({0, Vec3(0, 0, kR - 0.5 * (lo + hi)), Quat::Identity()});
    while (s.time() < 0.05) s.step();
    const bool attached = s.position(0).z() < kR;
    CHECK(attached == (fraction < 1));
  }
}

TEST_CASE("EPSD rolling resistance decelerates a rolling sphere at 5/7 mu_r g and stops it",
          "[engine][effects]") {
  const double mu_r = 0.05, v0 = 0.5, g = 9.81;
  const auto spec = test::floor_scene(kR, 0.5, 0.5, mu_r, g, "epsd");
  Solver s(spec);
  s.add_clump({0, Vec3(0, 0, test::resting_height(spec, kR, g)), Quat::Identity(), Vec3(v0, 0, 0),
               Vec3(0, v0 / kR, 0)});
  const double decel = 5.0 / 7.0 * mu_r * g, t_stop = v0 / decel;
  CHECK(test::x_velocity_slope(s, 0.1 * t_stop, 0.8 * t_stop) == Approx(-decel).epsilon(0.02));
  double v_min = 1;
  while (s.time() < 1.5 * t_stop) {
    s.step();
    v_min = std::min(v_min, s.velocity(0).x());
  }
  CHECK(std::abs(s.velocity(0).x()) < 1e-3);
  CHECK(v_min > -1e-3);
  CHECK(std::abs(s.angular_velocity(0).y()) < 0.2);  // at rest the spring holds it: no spin left
}
