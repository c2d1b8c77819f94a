#include "repose/walls/wall.hpp"

#include <algorithm>
#include <cmath>

namespace repose {

Vec3 WallMotion::displacement(double t) const {
  if (!moves() || t <= start) return Vec3::Zero();
  return velocity * (std::min(t, stop) - start);
}

Vec3 WallMotion::velocity_at(double t) const {
  return (moves() && t > start && t <= stop) ? velocity : Vec3::Zero();
}

const char* to_string(WallType t) {
  switch (t) {
    case WallType::kPlane:
      return "plane";
    case WallType::kPlate:
      return "plate";
    case WallType::kCylinder:
      return "cylinder";
  }
  return "?";
}

double Wall::closest_point(const Vec3& x, const Vec3& d, Vec3& closest) const {
  switch (type) {
    case WallType::kPlane: {
      const double s = (x - point - d).dot(normal);
      closest = x - s * normal;
      return s;
    }
    case WallType::kPlate: {
      const Vec3 r = x - point - d;
      const double a = std::clamp(r.dot(u), -half_u, half_u);
      const double b = std::clamp(r.dot(v), -half_v, half_v);
      closest = point + d + a * u + b * v;
      return (x - closest).norm();
    }
    case WallType::kCylinder: {
      const Vec3 base = point + d;
      const Vec3 r = x - base;
      const double t = r.dot(axis);
      Vec3 radial = r - t * axis;
      const double rn = radial.norm();
      // On the axis every direction is equally close; pick one perpendicular to the axis.
      radial = rn > 0 ? Vec3(radial / rn) : axis.unitOrthogonal();
      closest = base + std::clamp(t, 0.0, height) * axis + radius * radial;
      return (x - closest).norm();
    }
  }
  return 0;
}

double Wall::lowest_z(const Vec3& d) const {
  switch (type) {
    case WallType::kPlane:
      return -std::numeric_limits<double>::infinity();
    case WallType::kPlate:
      return point.z() + d.z() - std::abs(u.z()) * half_u - std::abs(v.z()) * half_v;
    case WallType::kCylinder: {
      const Vec3 top = point + d + height * axis;
      const double rim = radius * std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
      return std::min(point.z() + d.z(), top.z()) - rim;
    }
  }
  return 0;
}

}  // namespace repose
