// Walls: geometry (plane, finite rectangular plate, finite open cylinder shell) with a prescribed
// translation. Contacts with a plate or a shell include its edges and rims: the contact point is
// the closest point of the finite surface, so a kernel flowing out under a rising rim is pushed by
// the rim rather than passing through it.
#pragma once
#include <limits>
#include <string>

#include "repose/types.hpp"

namespace repose {

// Constant-velocity translation between start and stop times (stop = infinity: never stops).
struct WallMotion {
  double start = std::numeric_limits<double>::infinity();
  double stop = std::numeric_limits<double>::infinity();
  Vec3 velocity{0, 0, 0};
  bool moves() const { return velocity.squaredNorm() > 0 && start < stop; }
  Vec3 displacement(double t) const;
  Vec3 velocity_at(double t) const;
};

enum class WallType { kPlane, kPlate, kCylinder };
const char* to_string(WallType t);

struct Wall {
  std::string name;
  WallType type = WallType::kPlane;
  int material = 0;
  // Plane: point + normal (contacts on the side the normal points to).
  // Plate: center, axes u and v (unit, orthogonal) and half extents along them; two-sided.
  // Cylinder: base centre, unit axis, radius and height; two-sided, rims included.
  Vec3 point{0, 0, 0};
  Vec3 normal{0, 0, 1};
  Vec3 u{1, 0, 0}, v{0, 1, 0};
  double half_u = 0, half_v = 0;
  Vec3 axis{0, 0, 1};
  double radius = 0, height = 0;
  WallMotion motion;

  // Closest point of the wall surface to x, with the wall displaced by d. Returns the distance
  // from x to the surface and sets `closest`. For a plane the distance is signed (negative
  // behind it); plates and shells are two-sided, distance >= 0.
  double closest_point(const Vec3& x, const Vec3& d, Vec3& closest) const;
  // Lowest z of the wall (displaced by d): used to decide when a lifted wall has cleared the heap.
  double lowest_z(const Vec3& d) const;
};

}  // namespace repose
