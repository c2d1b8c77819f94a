// Free rotation of an asymmetric clump: energy and angular momentum are invariants.
#include <catch2/catch.hpp>

#include <cmath>

#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"

using namespace repose;

TEST_CASE("torque-free asymmetric clump conserves energy and angular momentum", "[engine][clump]") {
  auto spec = test::sphere_scene(0.004, 0.5, 0.3, 0.0);
  // Three unequal overlapping spheres, not collinear: three different principal moments.
  spec.templates.push_back(ClumpTemplate::build("asym", 0,
                                                {{Vec3(0, 0, 0), 0.004},
                                                 {Vec3(0.005, 0.001, 0), 0.003},
                                                 {Vec3(-0.002, 0.004, 0.002), 0.0025}},
                                                2500));
  const auto& t = spec.templates[1];
  REQUIRE(t.inertia[0] < 0.9 * t.inertia[1]);
  REQUIRE(t.inertia[1] < 0.95 * t.inertia[2]);
  spec.time_step = 2e-5;
  Solver s(spec);
  // Spin mostly about the intermediate axis: the unstable case, which tumbles.
  const Quat q0(Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()));
  const Vec3 w_body(0.5, 60.0, 0.8);
  s.add_clump({1, Vec3(0, 0, 0), q0, Vec3(0.01, 0, 0), q0 * w_body});
  const Vec3 L0 = s.angular_momentum(0);
  const double E0 = s.energies().rotational;
  double e_err = 0, w_min = 1e9, w_max = 0;
  for (int k = 0; k < 100000; ++k) {  // 2 s: many tumbles
    s.step();
    e_err = std::max(e_err, std::abs(s.energies().rotational / E0 - 1));
    const double wy = std::abs((s.orientation(0).conjugate() * s.angular_velocity(0)).y());
    w_min = std::min(w_min, wy);
    w_max = std::max(w_max, wy);
  }
  CHECK((s.angular_momentum(0) - L0).norm() < 1e-12 * L0.norm());
  CHECK(e_err < 1e-4);
  // It really tumbled: the spin about the intermediate axis reversed through zero.
  CHECK(w_min < 0.2 * w_max);
  // omega and L agree with the inertia: L = R I R^T omega.
  const Mat3 R = s.orientation(0).toRotationMatrix();
  const Vec3 L = R * t.inertia.cwiseProduct(R.transpose() * s.angular_velocity(0));
  CHECK((L - s.angular_momentum(0)).norm() < 1e-9 * L0.norm());
  CHECK(s.position(0).x() == Approx(0.01 * s.time()).epsilon(1e-9));
}

TEST_CASE("clump template is moved to its centre of mass and principal axes", "[engine][clump]") {
  std::vector<Sphere> spheres{{Vec3(0.01, 0.02, 0.03), 0.004}, {Vec3(0.016, 0.02, 0.03), 0.004}};
  auto t = ClumpTemplate::build("pair", 0, spheres, 1000);
  CHECK(t.input_com.isApprox(Vec3(0.013, 0.02, 0.03), 1e-6));
  // The long axis of a two-sphere dumbbell has the smallest moment: it is body axis 0.
  const Vec3 a = t.spheres[1].center - t.spheres[0].center;
  CHECK(std::abs(a.normalized().x()) == Approx(1.0).epsilon(1e-9));
  CHECK(t.inertia[0] < t.inertia[1]);
  CHECK(t.inertia[1] == Approx(t.inertia[2]).epsilon(1e-3));
  CHECK(t.bounding_radius == Approx(0.003 + 0.004).epsilon(1e-6));
}
