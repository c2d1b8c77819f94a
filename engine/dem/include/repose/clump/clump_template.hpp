// A rigid multi-sphere body shape ("clump template"): spheres fixed in a body frame whose origin is
// the centre of mass of their union and whose axes are its principal axes of inertia.
#pragma once
#include <string>
#include <vector>

#include "repose/clump/mass_properties.hpp"
#include "repose/types.hpp"

namespace repose {

struct ClumpTemplate {
  std::string name;
  int material = 0;
  std::vector<Sphere> spheres;            // body frame: COM at origin, principal axes
  double volume = 0;                      // of the union of spheres (m^3)
  double mass = 0;                        // at scale 1
  Vec3 inertia{0, 0, 0};                  // principal moments at scale 1 (ascending)
  double bounding_radius = 0;             // max |c| + r over spheres, from the COM
  Mat3 input_to_body = Mat3::Identity();  // rotation of the input frame into the body frame
  Vec3 input_com{0, 0, 0};                // centre of mass in the input frame

  // Builds the template from spheres given in any frame; the union's mass properties are
  // integrated (overlaps count once) and the spheres moved into the principal frame.
  static ClumpTemplate build(std::string name, int material, const std::vector<Sphere>& spheres,
                             double density);
  double min_radius() const;
};

}  // namespace repose
