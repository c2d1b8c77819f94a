// Small scenes for the engine's physics tests, built directly (no run file).
#pragma once
#include <cmath>
#include <vector>

#include "repose/run/simulation_spec.hpp"

namespace repose::test {

// One material "grain" (and "wall"), one interaction each, single-sphere template of radius r.
inline SimulationSpec sphere_scene(double r, double e, double mu_s, double mu_r,
                                   double shear_modulus = 1e8, double step_fraction = 0.01) {
  SimulationSpec spec;
  Material grain{"grain", 0.3, shear_modulus, 2500};
  Material wall{"wall", 0.3, shear_modulus, 2500};
  const int g = spec.materials.add(grain);
  const int w = spec.materials.add(wall);
  spec.materials.set_interaction(g, g, {e, mu_s, mu_r});
  spec.materials.set_interaction(g, w, {e, mu_s, mu_r});
  spec.materials.set_interaction(w, w, {e, mu_s, mu_r});
  spec.templates.push_back(ClumpTemplate::build("sphere", g, {{Vec3::Zero(), r}}, grain.density));
  spec.rayleigh_time = rayleigh_time(r, grain, 1.0);
  spec.step_fraction = step_fraction;
  spec.time_step = step_fraction * spec.rayleigh_time;
  spec.gravity = Vec3::Zero();
  return spec;
}

inline Wall plane_wall(const std::string& name, Vec3 point, Vec3 normal, int material = 1) {
  Wall w;
  w.name = name;
  w.type = WallType::kPlane;
  w.material = material;
  w.point = point;
  w.normal = normal.normalized();
  return w;
}

// Effective Young's modulus of two identical materials (nu, G).
inline double e_star_same(double nu, double g) {
  const double e = 2 * g * (1 + nu);
  return 1.0 / (2 * (1 - nu * nu) / e);
}

// Least-squares slope of v(t), e.g. a deceleration.
inline double least_squares_slope(const std::vector<double>& t, const std::vector<double>& v) {
  double st = 0, sv = 0, stt = 0, stv = 0;
  const double n = static_cast<double>(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    st += t[k];
    sv += v[k];
    stt += t[k] * t[k];
    stv += t[k] * v[k];
  }
  return (n * stv - st * sv) / (n * stt - st * st);
}

}  // namespace repose::test
