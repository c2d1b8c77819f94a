#include <catch2/catch.hpp>

#include <cmath>

#include "repose/clump/mass_properties.hpp"

using namespace repose;
using Catch::Matchers::WithinRel;

TEST_CASE("single sphere: volume, mass and inertia equal the closed forms", "[clump]") {
  const double r = 0.004, rho = 1180;
  auto p = union_mass_properties({{Vec3(0.001, -0.002, 0.003), r}}, rho);
  const double V = 4.0 / 3.0 * M_PI * r * r * r;
  CHECK_THAT(p.volume, WithinRel(V, 1e-3));
  CHECK_THAT(p.mass, WithinRel(rho * V, 1e-3));
  CHECK(p.center_of_mass.isApprox(Vec3(0.001, -0.002, 0.003), 1e-6));
  const double I = 0.4 * rho * V * r * r;
  for (int k = 0; k < 3; ++k) CHECK_THAT(p.inertia(k, k), WithinRel(I, 1e-3));
  CHECK(std::abs(p.inertia(0, 1)) < 1e-6 * I);
}

TEST_CASE("two overlapping spheres: the lens is counted once", "[clump]") {
  // Equal spheres of radius r with centres a distance d apart on the x axis.
  const double r = 0.003, d = 0.003, rho = 1000;
  auto p = union_mass_properties({{Vec3(-d / 2, 0, 0), r}, {Vec3(d / 2, 0, 0), r}}, rho);
  const double Vs = 4.0 / 3.0 * M_PI * r * r * r;
  const double lens = M_PI * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  CHECK_THAT(p.volume, WithinRel(2 * Vs - lens, 1e-3));
  CHECK(p.volume < 2 * Vs * 0.9);  // summing the spheres would be wrong by the lens
  CHECK(p.center_of_mass.norm() < 1e-7);

  // Independent calculation of Ixx (about the x axis, the symmetry axis): integrate discs
  // 1/2 rho pi rho_disc^4 dx along x, with the union's radius at each x.
  const int n = 200000;
  double ixx = 0, iyy_axial = 0, vol = 0;
  const double x0 = -d / 2 - r, x1 = d / 2 + r, dx = (x1 - x0) / n;
  for (int i = 0; i < n; ++i) {
    const double x = x0 + (i + 0.5) * dx;
    const double a = std::max(r * r - (x + d / 2) * (x + d / 2), r * r - (x - d / 2) * (x - d / 2));
    if (a <= 0) continue;
    const double area = M_PI * a;
    vol += area * dx;
    ixx += 0.5 * rho * area * a * dx;
    iyy_axial += rho * (area * a / 4 + area * x * x) * dx;
  }
  CHECK_THAT(p.volume, WithinRel(vol, 1e-3));
  CHECK_THAT(p.inertia(0, 0), WithinRel(ixx, 1e-3));
  CHECK_THAT(p.inertia(1, 1), WithinRel(iyy_axial, 1e-3));
  CHECK_THAT(p.inertia(2, 2), WithinRel(iyy_axial, 1e-3));
}

TEST_CASE("principal axes diagonalise a rotated inertia tensor", "[clump]") {
  Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  Mat3 I = R * Vec3(1.0, 2.0, 3.0).asDiagonal() * R.transpose();
  auto pa = principal_axes(I);
  CHECK(pa.moments.isApprox(Vec3(1, 2, 3), 1e-12));
  CHECK(pa.rotation.determinant() == Approx(1.0));
  Mat3 back = pa.rotation * pa.moments.asDiagonal() * pa.rotation.transpose();
  CHECK(back.isApprox(I, 1e-12));
}
