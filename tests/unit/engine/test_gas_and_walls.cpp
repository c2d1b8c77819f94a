// Many-body checks: an elastic gas conserves energy, lifted walls move as prescribed and push
// the particles under their rims, and a run is reproducible.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "repose/solver/solver.hpp"
#include "spec_builder.hpp"

using namespace repose;

namespace {

constexpr double kR = 0.002;

SimulationSpec gas_box(int threads) {
  auto spec = test::sphere_scene(kR, 1.0, 0.0, 0.0, 1e8, 0.05);
  spec.threads = threads;
  const double L = 0.03;
  spec.walls.push_back(test::plane_wall("x0", Vec3(0, 0, 0), Vec3(1, 0, 0)));
  spec.walls.push_back(test::plane_wall("x1", Vec3(L, 0, 0), Vec3(-1, 0, 0)));
  spec.walls.push_back(test::plane_wall("y0", Vec3(0, 0, 0), Vec3(0, 1, 0)));
  spec.walls.push_back(test::plane_wall("y1", Vec3(0, L, 0), Vec3(0, -1, 0)));
  spec.walls.push_back(test::plane_wall("z0", Vec3(0, 0, 0), Vec3(0, 0, 1)));
  spec.walls.push_back(test::plane_wall("z1", Vec3(0, 0, L), Vec3(0, 0, -1)));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        ParticleInit p;
        p.position = Vec3(0.004 + 0.0055 * i, 0.004 + 0.0055 * j, 0.004 + 0.0055 * k);
        p.velocity = 0.5 * Vec3(u(rng), u(rng), u(rng));
        spec.particles.push_back(p);
      }
  return spec;
}

// Kinetic plus elastic energy (Hertz potential 8/15 E* sqrt(R*) d^(5/2) per contact).
double total_energy(const Solver& s) {
  const auto e = s.energies();
  double pot = 0;
  const double es = test::e_star_same(0.3, 1e8);
  const int n = s.sphere_count();
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double d = 2 * kR - (s.sphere_position(i) - s.sphere_position(j)).norm();
      if (d > 0) pot += 8.0 / 15.0 * es * std::sqrt(kR / 2) * std::pow(d, 2.5);
    }
    for (int w = 0; w < static_cast<int>(s.spec().walls.size()); ++w) {
      Vec3 c;
      const double d = kR - s.spec().walls[w].closest_point(s.sphere_position(i), Vec3::Zero(), c);
      if (d > 0) pot += 8.0 / 15.0 * es * std::sqrt(kR) * std::pow(d, 2.5);
    }
  }
  return e.translational + e.rotational + pot;
}

}  // namespace

TEST_CASE("elastic frictionless gas in a box conserves energy", "[engine][gas]") {
  Solver s(gas_box(1));
  const double e0 = total_energy(s);
  long collisions = 0;
  while (s.time() < 0.3) {
    s.step();
    collisions += s.contacts().particle;
  }
  CHECK(collisions > 1000);  // the gas really collided (contact-steps)
  CHECK(std::abs(total_energy(s) / e0 - 1) < 0.01);
}

TEST_CASE("same input gives the same result", "[engine][determinism]") {
  Solver a(gas_box(2)), b(gas_box(2));
  for (int k = 0; k < 1000; ++k) {
    a.step();
    b.step();
  }
  bool same = true;
  for (int i = 0; i < a.clump_count(); ++i)
    same = same && a.position(i) == b.position(i) && a.velocity(i) == b.velocity(i);
  CHECK(same);
  CHECK(a.position(0) != gas_box(2).particles[0].position);
}

namespace {
// A column of spheres inside a lifted cylinder shell (or behind a lifted plate).
SimulationSpec lifted_wall_scene(bool cylinder) {
  auto spec = test::sphere_scene(kR, 0.5, 0.5, 0.0, 1e7, 0.2);
  spec.gravity = Vec3(0, 0, -9.81);
  spec.threads = 1;
  spec.walls.push_back(test::plane_wall("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  Wall w;
  w.material = 1;
  w.motion.start = 0.15;
  w.motion.velocity = Vec3(0, 0, 0.1);
  if (cylinder) {
    w.name = "cylinder";
    w.type = WallType::kCylinder;
    w.point = Vec3(0, 0, 0);
    w.axis = Vec3(0, 0, 1);
    w.radius = 0.012;
    w.height = 0.06;
  } else {
    // Box 0..0.04 in x with a baffle at x = 0.015: spheres behind it, the rest empty.
    w.name = "baffle";
    w.type = WallType::kPlate;
    w.point = Vec3(0.015, 0.005, 0.03);
    w.u = Vec3(0, 1, 0);
    w.v = Vec3(0, 0, 1);
    w.half_u = 0.007;
    w.half_v = 0.03;
    spec.walls.push_back(test::plane_wall("x0", Vec3(0, 0, 0), Vec3(1, 0, 0)));
    spec.walls.push_back(test::plane_wall("x1", Vec3(0.04, 0, 0), Vec3(-1, 0, 0)));
    spec.walls.push_back(test::plane_wall("y0", Vec3(0, -0.002, 0), Vec3(0, 1, 0)));
    spec.walls.push_back(test::plane_wall("y1", Vec3(0, 0.012, 0), Vec3(0, -1, 0)));
  }
  spec.walls.push_back(w);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (int k = 0; k < 12; ++k)
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        ParticleInit p;
        if (cylinder) {
          if (i * i + j * j > 5) continue;
          p.position = Vec3(0.0042 * i + u(rng), 0.0042 * j + u(rng), 0.003 + 0.0042 * k);
        } else {
          if (i < -1 || i > 1 || j < -1 || j > 1) continue;
          p.position =
              Vec3(0.007 + 0.0045 * i + u(rng), 0.005 + 0.0045 * j + u(rng), 0.003 + 0.0042 * k);
        }
        spec.particles.push_back(p);
      }
  return spec;
}

void check_lifted_wall(bool cylinder) {
  auto spec = lifted_wall_scene(cylinder);
  Solver s(spec);
  const int iw = static_cast<int>(spec.walls.size()) - 1;
  const Wall& wall = spec.walls[iw];
  double worst_overlap = 0;
  while (s.time() < 0.9) {
    s.step();
    for (int k = 0; k < s.sphere_count(); ++k) {
      Vec3 c;
      const double d = wall.closest_point(s.sphere_position(k), s.wall_displacement(iw), c);
      worst_overlap = std::max(worst_overlap, kR - d);
    }
  }
  // The wall moved exactly as prescribed.
  CHECK(s.wall_displacement(iw).z() == Approx(0.1 * (s.time() - 0.15)).epsilon(1e-9));
  CHECK(s.wall_velocity(iw).z() == 0.1);
  // Particles flowed out under the rim...
  int outside = 0;
  for (int i = 0; i < s.clump_count(); ++i) {
    const Vec3 x = s.position(i);
    outside += cylinder ? (std::hypot(x.x(), x.y()) > wall.radius) : (x.x() > 0.015);
  }
  CHECK(outside > s.clump_count() / 5);
  // ...pushed by it, never through it: no sphere ever sank into the wall by more than a small
  // fraction of its radius.
  CHECK(worst_overlap < 0.05 * kR);
}
}  // namespace

TEST_CASE("a lifted cylinder shell moves as prescribed and its rim pushes the particles",
          "[engine][walls]") {
  check_lifted_wall(true);
}

TEST_CASE("a lifted baffle moves as prescribed and its edge pushes the particles",
          "[engine][walls]") {
  check_lifted_wall(false);
}
