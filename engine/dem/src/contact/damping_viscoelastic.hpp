// Hertz–Mindlin damping (EDEM): F_d = -2 sqrt(5/6) beta sqrt(S m*) v_rel, for the normal (S = Sn)
// and the tangential (S = St) direction. beta is stored as |ln e| / sqrt(ln^2 e + pi^2) >= 0, so
// the coefficients are >= 0 and the force is -coefficient * v_rel.
//
// Both stiffnesses are a constant times a = sqrt(R* d) (Sn = 2 E* a, St = 8 G* a), so
// sqrt(S m*) = sqrt(2 E*) sqrt(a m*) and sqrt(8 G*) sqrt(a m*): PairConstants keeps
// 2 sqrt(5/6) beta sqrt(2 E*) and 2 sqrt(5/6) beta sqrt(8 G*) per material pair, and a contact
// takes one square root, sqrt(a m*), for both coefficients.
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

inline double damping_coefficient(double beta, double stiffness, double m_star) {
  return kDampingFactor * beta * std::sqrt(stiffness * m_star);
}

struct ViscoelasticDamping {
  static constexpr const char* kName = "viscoelastic";
  static constexpr const char* kSummary =
      "EDEM's Hertz-Mindlin dashpots, 2 sqrt(5/6) beta sqrt(S m*), beta from restitution";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 1> kPairProperties{"restitution"};
  explicit ViscoelasticDamping(const ContactSelection&) {}

  DampingResult evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& n,
                         Vec3* /*history*/) const {
    const double root_am = std::sqrt(n.contact_radius * c.m_star);
    return {pk.damp_n * root_am, pk.damp_t * root_am};
  }
};

}  // namespace repose::contact
