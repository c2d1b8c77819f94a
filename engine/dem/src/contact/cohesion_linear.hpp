// Cohesion, simplified JKR (EDEM's "linear cohesion", LIGGGHTS `sjkr`): an attractive normal force
// proportional to the Hertz contact area, F_c = k_c * A with A = pi a^2 = pi R* d and k_c the
// cohesion energy density (J/m^3) of the pair's interaction. It is a candidate effect for closing
// the loop (moist or dusty kernels).
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

struct LinearCohesion {
  static constexpr const char* kName = "linear";
  static constexpr const char* kSummary =
      "simplified JKR, F = k_c pi R* d attractive, k_c per interaction (J/m^3)";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 1> kPairProperties{"cohesion_energy_density"};
  explicit LinearCohesion(const ContactSelection&) {}

  // Magnitude of the attraction (>= 0), to be subtracted from the repulsive normal force.
  static double force(double energy_density, double r_star, double overlap) {
    return energy_density * M_PI * r_star * overlap;
  }
  double force(const PairConstants& pk, const ContactInput& c, const NormalResult&, Vec3*) const {
    return force(pk.k.cohesion, c.r_star, c.overlap);
  }
};

}  // namespace repose::contact
