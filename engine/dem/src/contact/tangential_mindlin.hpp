// Mindlin (no-slip) tangential spring with history and Coulomb cap:
// St = 8 G* sqrt(R* d), Ft = -St dt - c_t v_t, |Ft| <= mu_s Fn.
// The accumulated overlap dt is rotated into the current tangent plane (keeping its length) so
// that a rolling pair does not carry a stale normal component. When the spring alone exceeds the
// Coulomb limit the spring itself is cut back to it (not only the force), so sliding does not
// store energy that would snap back; during sliding the damping term is dropped, as in LIGGGHTS.
//
// Lengths are compared squared, so the square roots are taken only where a length is rescaled:
// one for the tangent-plane rotation, one while sliding.
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

struct MindlinTangential {
  static constexpr const char* kName = "mindlin";
  static constexpr const char* kSummary =
      "Mindlin no-slip spring St = 8 G* a with history, Coulomb cap mu_s Fn";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 1;  // the accumulated tangential overlap (m)
  static constexpr std::array<const char*, 1> kPairProperties{"static_friction"};
  explicit MindlinTangential(const ContactSelection&) {}

  // st: the spring stiffness, damping: its dashpot coefficient.
  static Vec3 evaluate(const ContactInput& c, double st, double damping, double mu_s,
                       double normal_force, Vec3& history) {
    const Vec3& n = c.normal;
    // Rotate the history into the tangent plane, preserving its magnitude.
    const double len2_before = history.squaredNorm();
    if (len2_before > 0) {
      history -= history.dot(n) * n;
      const double len2_after = history.squaredNorm();
      if (len2_after > 0) history *= std::sqrt(len2_before / len2_after);
    }

    const Vec3 vt = c.v_rel - c.v_rel.dot(n) * n;
    history += vt * c.dt;

    Vec3 spring = -st * history;
    const double limit = mu_s * normal_force;  // >= 0
    const double spring2 = spring.squaredNorm();
    if (spring2 > limit * limit) {
      // Sliding: cap the spring at the Coulomb limit (spring2 > 0 here).
      const double ratio = limit / std::sqrt(spring2);
      history *= ratio;
      spring *= ratio;
      return spring;
    }
    return spring - damping * vt;
  }
  Vec3 evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& n,
                double damping, double normal_force, Vec3* history) const {
    return evaluate(c, pk.st_per_a * n.contact_radius, damping, pk.k.mu_s, normal_force,
                    history[0]);
  }
};

}  // namespace repose::contact
