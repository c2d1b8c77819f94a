// Small scenes for the engine's physics tests, built directly (no run file).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "repose/run/simulation_spec.hpp"
#include "repose/solver/solver.hpp"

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

// A sphere scene on a floor (z = 0) under gravity g along -z, with the given rolling model.
inline SimulationSpec floor_scene(double r, double e, double mu_s, double mu_r, double g,
                                  const std::string& rolling) {
  auto spec = sphere_scene(r, e, mu_s, mu_r, 1e8, 0.05);
  spec.gravity = Vec3(0, 0, -g);
  spec.contact[ContactKind::kRolling] = default_selection(ContactKind::kRolling, rolling);
  spec.walls.push_back(plane_wall("floor", Vec3::Zero(), Vec3(0, 0, 1)));
  return spec;
}

// Height at which floor_scene's sphere rests under its weight (Hertz).
inline double resting_height(const SimulationSpec& spec, double r, double g) {
  const double m = spec.templates[0].mass;
  return r - std::pow(3 * m * g / (4 * e_star_same(0.3, 1e8) * std::sqrt(r)), 2.0 / 3.0);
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

// Steps `s` to t1 and returns the least-squares slope of clump 0's x velocity over [t0, t1].
inline double x_velocity_slope(Solver& s, double t0, double t1) {
  std::vector<double> ts, vs;
  while (s.time() < t1) {
    s.step();
    if (s.time() < t0) continue;
    ts.push_back(s.time());
    vs.push_back(s.velocity(0).x());
  }
  return least_squares_slope(ts, vs);
}

}  // namespace repose::test
