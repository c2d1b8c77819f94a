#include "repose/clump/clump_template.hpp"

#include <algorithm>
#include <stdexcept>

namespace repose {

ClumpTemplate ClumpTemplate::build(std::string name, int material,
                                   const std::vector<Sphere>& spheres, double density) {
  if (spheres.empty()) throw std::invalid_argument("clump template '" + name + "' has no spheres");
  ClumpTemplate t;
  t.name = std::move(name);
  t.material = material;
  const MassProperties mp = union_mass_properties(spheres, density);
  const PrincipalAxes pa = principal_axes(mp.inertia);
  t.volume = mp.volume;
  t.mass = mp.mass;
  t.inertia = pa.moments;
  t.input_com = mp.center_of_mass;
  t.input_to_body = pa.rotation.transpose();
  if (spheres.size() == 1) {
    // A single sphere is isotropic: keep the input axes (any frame is principal).
    t.input_to_body = Mat3::Identity();
    t.inertia = Vec3::Constant(mp.inertia.trace() / 3.0);
  }
  for (const auto& s : spheres) {
    Sphere b{t.input_to_body * (s.center - mp.center_of_mass), s.radius};
    t.bounding_radius = std::max(t.bounding_radius, b.center.norm() + b.radius);
    t.spheres.push_back(b);
  }
  return t;
}

double ClumpTemplate::min_radius() const {
  double r = spheres.front().radius;
  for (const auto& s : spheres) r = std::min(r, s.radius);
  return r;
}

}  // namespace repose
