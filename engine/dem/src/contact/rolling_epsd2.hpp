// Rolling resistance, LIGGGHTS `epsd2` (Iwashita and Oda 1998): the elastic–plastic spring of
// `epsd` with the rolling stiffness taken from the tangential one, k_r = k_t R*^2
// (k_t = 8 G* a, the Mindlin stiffness), the spring torque capped at M_m = mu_r R* Fn, and no
// viscous torque at all. While elastic, M = -k_r * (accumulated relative rolling angle); once
// mobilised it stays at M_m and unloads elastically when the rolling reverses.
#pragma once
#include "contact/rolling_epsd.hpp"
#include "contact/sub_model.hpp"

namespace repose::contact {

struct RollingEpsd2 {
  static constexpr const char* kName = "epsd2";
  static constexpr const char* kSummary =
      "LIGGGHTS epsd2: spring k_r = k_t R*^2 with history, cap mu_r R* Fn, no dashpot";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 1;  // the rolling spring torque (N m)
  static constexpr std::array<const char*, 1> kPairProperties{"rolling_friction"};
  static constexpr bool kNeedsSpinDirection = false;
  explicit RollingEpsd2(const ContactSelection&) {}

  // kt: the tangential stiffness of the contact.
  static void evaluate(const ContactInput& c, double mu_r, double normal_force, double kt,
                       Vec3& spring, ContactOutput& out) {
    if (mu_r <= 0) return;
    const Vec3& n = c.normal;
    keep_in_tangent_plane(spring, n);
    Vec3 wr = c.omega_i - c.omega_j;
    wr -= wr.dot(n) * n;
    spring -= (kt * c.r_star * c.r_star * c.dt) * wr;
    const double limit = mu_r * c.r_star * normal_force;
    const double s2 = spring.squaredNorm();
    if (s2 > limit * limit) spring *= limit / std::sqrt(s2);
    out.torque_i += spring;
    out.torque_j -= spring;
  }
  void evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& n,
                double normal_force, bool /*j_is_body*/, Vec3* history, ContactOutput& out) const {
    evaluate(c, pk.k.mu_r, normal_force, pk.st_per_a * n.contact_radius, history[0], out);
  }
};

}  // namespace repose::contact
