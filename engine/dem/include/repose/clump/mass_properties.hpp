// Mass properties of a union of overlapping spheres (a multi-sphere clump). Overlaps are counted
// once: the union is integrated, never the sum of the spheres.
#pragma once
#include <vector>

#include "repose/types.hpp"

namespace repose {

struct Sphere {
  Vec3 center;
  double radius;
};

struct MassProperties {
  double volume = 0;  // m^3
  double mass = 0;    // kg
  Vec3 center_of_mass{0, 0, 0};
  Mat3 inertia = Mat3::Zero();  // about the centre of mass, in the spheres' frame, kg m^2
};

// Integrates the union on columns of a grid in x-y (spacing = smallest radius / cells_per_radius)
// and exactly along z (the union of the spheres' chords is merged per column), so the error is
// that of a 2-D midpoint rule only. The default resolution gives volume and inertia of a sphere
// to better than 1e-3 relative (the error is set by the columns at the rim).
MassProperties union_mass_properties(const std::vector<Sphere>& spheres, double density,
                                     int cells_per_radius = 64);

// Principal frame: rotation R (columns are principal axes, right-handed) and the principal
// moments, ascending, so that inertia = R * diag(moments) * R^T.
struct PrincipalAxes {
  Mat3 rotation;
  Vec3 moments;
};
PrincipalAxes principal_axes(const Mat3& inertia);

}  // namespace repose
