// Materials and their pairwise interaction parameters (Hertz–Mindlin as EDEM defines it).
#pragma once
#include <string>
#include <vector>

namespace repose {

struct Material {
  std::string name;
  double poisson_ratio = 0.25;
  double shear_modulus = 1e8;  // Pa
  double density = 1000;       // kg/m^3
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson_ratio); }
};

// What two materials do when they touch; e, mu_s and mu_r are properties of the pair.
struct Interaction {
  double restitution = 0.5;
  double static_friction = 0.5;
  double rolling_friction = 0.0;
  double cohesion_energy_density = 0.0;  // J/m^3, linear cohesion (0: none)
};

// Coefficients of one material pair, precomputed once (stiffness scale already applied).
struct PairCoefficients {
  double e_star = 0;  // 1/E* = (1-v1^2)/E1 + (1-v2^2)/E2
  double g_star = 0;  // 1/G* = (2-v1)/G1 + (2-v2)/G2
  double beta = 0;    // |ln e| / sqrt(ln^2 e + pi^2), the damping ratio (>= 0)
  double mu_s = 0;
  double mu_r = 0;
  double cohesion = 0;  // energy density k_c (J/m^3)
};

class MaterialTable {
 public:
  // Adds a material; returns its index.
  int add(Material m);
  int index_of(const std::string& name) const;  // -1 if absent
  const Material& operator[](int i) const { return materials_[i]; }
  int size() const { return static_cast<int>(materials_.size()); }

  void set_interaction(int a, int b, const Interaction& in);
  bool has_interaction(int a, int b) const;
  const Interaction& interaction(int a, int b) const;

  // Coefficients of every pair, with G (and so E) multiplied by stiffness_scale.
  std::vector<PairCoefficients> pair_coefficients(double stiffness_scale) const;
  int pair_index(int a, int b) const { return a * size() + b; }

 private:
  std::vector<Material> materials_;
  std::vector<Interaction> interactions_;  // size()*size(), symmetric
  std::vector<bool> defined_;
};

// Rayleigh time of a sphere of radius r: pi r sqrt(rho/G) / (0.1631 nu + 0.8766).
double rayleigh_time(double radius, const Material& m, double stiffness_scale);

}  // namespace repose
