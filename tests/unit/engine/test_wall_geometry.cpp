// Closest points of finite walls, including their edges and rims, computed by hand.
#include <catch2/catch.hpp>

#include "repose/walls/wall.hpp"

using namespace repose;

TEST_CASE("plate: face, edge and corner distances", "[engine][walls]") {
  Wall w;
  w.type = WallType::kPlate;
  w.point = Vec3(0, 0, 0.05);
  w.u = Vec3(0, 1, 0);
  w.v = Vec3(0, 0, 1);
  w.half_u = 0.03;
  w.half_v = 0.05;  // spans z 0 .. 0.1
  Vec3 c;
  CHECK(w.closest_point(Vec3(0.002, 0.01, 0.05), Vec3::Zero(), c) == Approx(0.002));
  CHECK(c.isApprox(Vec3(0, 0.01, 0.05)));
  // Below the lower edge: the edge is closest.
  CHECK(w.closest_point(Vec3(0.003, 0.0, -0.004), Vec3::Zero(), c) == Approx(0.005));
  CHECK(c.isApprox(Vec3(0, 0, 0)));
  // Lifted by 0.02: the lower edge is now at z = 0.02.
  CHECK(w.closest_point(Vec3(0.003, 0.0, 0.016), Vec3(0, 0, 0.02), c) == Approx(0.005));
  CHECK(w.lowest_z(Vec3(0, 0, 0.02)) == Approx(0.02));
}

TEST_CASE("cylinder shell: inside, outside and rim distances", "[engine][walls]") {
  Wall w;
  w.type = WallType::kCylinder;
  w.point = Vec3(0, 0, 0);
  w.axis = Vec3(0, 0, 1);
  w.radius = 0.027;
  w.height = 0.3;
  Vec3 c;
  CHECK(w.closest_point(Vec3(0.02, 0, 0.1), Vec3::Zero(), c) == Approx(0.007));
  CHECK(c.isApprox(Vec3(0.027, 0, 0.1)));
  CHECK(w.closest_point(Vec3(0, -0.03, 0.1), Vec3::Zero(), c) == Approx(0.003));
  // Under the rim of the lifted shell: the rim circle is closest.
  const Vec3 lift(0, 0, 0.01);
  CHECK(w.closest_point(Vec3(0.024, 0, 0.006), lift, c) == Approx(0.005));
  CHECK(c.isApprox(Vec3(0.027, 0, 0.01)));
  CHECK(w.lowest_z(lift) == Approx(0.01));
}

TEST_CASE("wall motion starts, moves at constant speed and stops", "[engine][walls]") {
  WallMotion m;
  m.start = 1.0;
  m.stop = 3.0;
  m.velocity = Vec3(0, 0, 0.02);
  CHECK(m.displacement(0.5).norm() == 0);
  CHECK(m.displacement(2.0).z() == Approx(0.02));
  CHECK(m.displacement(5.0).z() == Approx(0.04));
  CHECK(m.velocity_at(2.0).z() == 0.02);
  CHECK(m.velocity_at(4.0).z() == 0);
}
