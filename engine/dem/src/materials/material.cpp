#include "repose/materials/material.hpp"

#include <cmath>
#include <stdexcept>

namespace repose {

int MaterialTable::add(Material m) {
  const int n = size();
  materials_.push_back(std::move(m));
  // Grow the square pair tables, keeping existing entries.
  std::vector<Interaction> in((n + 1) * (n + 1));
  std::vector<bool> def((n + 1) * (n + 1), false);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      in[a * (n + 1) + b] = interactions_[a * n + b];
      def[a * (n + 1) + b] = defined_[a * n + b];
    }
  interactions_ = std::move(in);
  defined_ = std::move(def);
  return n;
}

int MaterialTable::index_of(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (materials_[i].name == name) return i;
  return -1;
}

void MaterialTable::set_interaction(int a, int b, const Interaction& in) {
  interactions_[pair_index(a, b)] = in;
  interactions_[pair_index(b, a)] = in;
  defined_[pair_index(a, b)] = defined_[pair_index(b, a)] = true;
}

bool MaterialTable::has_interaction(int a, int b) const {
  return defined_[pair_index(a, b)];
}

const Interaction& MaterialTable::interaction(int a, int b) const {
  if (!has_interaction(a, b))
    throw std::logic_error("no interaction between " + materials_[a].name + " and " +
                           materials_[b].name);
  return interactions_[pair_index(a, b)];
}

std::vector<PairCoefficients> MaterialTable::pair_coefficients(double stiffness_scale) const {
  std::vector<PairCoefficients> out(size() * size());
  for (int a = 0; a < size(); ++a)
    for (int b = 0; b < size(); ++b) {
      if (!has_interaction(a, b)) continue;
      const Material& m1 = materials_[a];
      const Material& m2 = materials_[b];
      const double g1 = m1.shear_modulus * stiffness_scale, g2 = m2.shear_modulus * stiffness_scale;
      const double e1 = 2 * g1 * (1 + m1.poisson_ratio), e2 = 2 * g2 * (1 + m2.poisson_ratio);
      PairCoefficients& c = out[pair_index(a, b)];
      c.e_star = 1.0 / ((1 - m1.poisson_ratio * m1.poisson_ratio) / e1 +
                        (1 - m2.poisson_ratio * m2.poisson_ratio) / e2);
      c.g_star = 1.0 / ((2 - m1.poisson_ratio) / g1 + (2 - m2.poisson_ratio) / g2);
      const Interaction& in = interaction(a, b);
      const double ln_e = std::log(in.restitution);
      c.beta = std::abs(ln_e) / std::sqrt(ln_e * ln_e + M_PI * M_PI);
      c.mu_s = in.static_friction;
      c.mu_r = in.rolling_friction;
      c.cohesion = in.cohesion_energy_density;
    }
  return out;
}

double rayleigh_time(double radius, const Material& m, double stiffness_scale) {
  return M_PI * radius * std::sqrt(m.density / (m.shear_modulus * stiffness_scale)) /
         (0.1631 * m.poisson_ratio + 0.8766);
}

}  // namespace repose
