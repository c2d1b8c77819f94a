// Sliding and rolling on a plane against rigid-body theory.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"

using namespace repose;

namespace {
constexpr double kR = 0.005, kG = 9.81;

SimulationSpec floor_scene(double mu_s, double mu_r, const std::string& rolling) {
  return test::floor_scene(kR, 0.5, mu_s, mu_r, kG, rolling);
}

double resting_height(const SimulationSpec& spec) {
  return test::resting_height(spec, kR, kG);
}

}  // namespace

TEST_CASE("a sliding sphere decelerates at mu_s g and rolls on at 5/7 of its speed",
          "[engine][friction]") {
  const double mu_s = 0.3, v0 = 1.0;
  auto spec = floor_scene(mu_s, 0.0, "constant_torque");
  Solver s(spec);
  s.add_clump({0, Vec3(0, 0, resting_height(spec)), Quat::Identity(), Vec3(v0, 0, 0)});
  const double t_roll = 2 * v0 / (7 * mu_s * kG);  // theory: sliding ends here
  std::vector<double> ts, vs;
  while (s.time() < 2 * t_roll) {
    s.step();
    if (s.time() > 0.1 * t_roll && s.time() < 0.9 * t_roll) {
      ts.push_back(s.time());
      vs.push_back(s.velocity(0).x());
    }
  }
  CHECK(test::least_squares_slope(ts, vs) == Approx(-mu_s * kG).epsilon(0.01));
  CHECK(s.velocity(0).x() == Approx(5.0 / 7.0 * v0).epsilon(0.005));
  // Rolling without slip: the contact point is at rest.
  const double w = s.angular_velocity(0).y();
  CHECK(w * kR == Approx(s.velocity(0).x()).epsilon(0.005));
}

TEST_CASE("rolling friction decelerates a rolling sphere as the torque law predicts",
          "[engine][friction]") {
  const double mu_r = 0.05, v0 = 0.5;
  for (const std::string model : {"constant_torque", "cdt"}) {
    INFO("model " << model);
    auto spec = floor_scene(0.5, mu_r, model);
    Solver s(spec);
    s.add_clump({0, Vec3(0, 0, resting_height(spec)), Quat::Identity(), Vec3(v0, 0, 0),
                 Vec3(0, v0 / kR, 0)});
    // m a = -F, I dw/dt = F r - mu_r m g r, v = w r  =>  a = -mu_r g m r^2 / (I + m r^2) = -5/7
    // mu_r g
    const double decel = 5.0 / 7.0 * mu_r * kG;
    const double t_stop = v0 / decel;
    std::vector<double> ts, vs;
    while (s.time() < 0.8 * t_stop) {
      s.step();
      if (s.time() > 0.1 * t_stop) {
        ts.push_back(s.time());
        vs.push_back(s.velocity(0).x());
      }
    }
    CHECK(test::least_squares_slope(ts, vs) == Approx(-decel).epsilon(0.02));
    if (model == "constant_torque") {
      // The torque stops the sphere and does not set it rolling backwards.
      double v_min = 1;
      while (s.time() < 1.5 * t_stop) {
        s.step();
        v_min = std::min(v_min, s.velocity(0).x());
      }
      CHECK(std::abs(s.velocity(0).x()) < 1e-3);
      CHECK(v_min > -1e-3);
    }
  }
}
