// Rolling resistance, elastic–plastic spring–dashpot (Ai et al. 2011, type C; EDEM's "RVD"-like
// EPSD): a rolling spring torque with history, k_r = 2.25 kn mu_r^2 R*^2, accumulated from the
// relative rolling rotation and capped at the fully mobilised torque M_m = mu_r R* Fn, plus a
// viscous damping torque C_r = 2 eta_r sqrt(I_r k_r) while the spring is not fully mobilised.
// I_r, the equivalent rotational inertia about the contact, is taken as 7/5 m* R*^2 (two spheres
// rolling on each other); eta_r is the model's one parameter (0.3, as in Ai et al.).
// Unlike the constant-torque model, the torque vanishes when the rotation stops, so a heap at
// rest carries no torque jitter.
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

// Turns the rolling spring with the pair: keeps it in the current tangent plane at its length.
inline void keep_in_tangent_plane(Vec3& spring, const Vec3& n) {
  const double len = spring.norm();
  spring -= spring.dot(n) * n;
  const double len_after = spring.norm();
  if (len_after > 0) spring *= len / len_after;
}

struct RollingEpsd {
  static constexpr const char* kName = "epsd";
  static constexpr const char* kSummary =
      "elastic-plastic spring-dashpot (type C): k_r = 2.25 kn mu_r^2 R*^2, cap mu_r R* Fn, "
      "viscous while elastic";
  static constexpr std::array<ContactParameter, 1> kParameters{
      {{"damping_ratio", 0.3, 0.0, 1.0, "eta_r, the rolling dashpot's critical damping ratio"}}};
  static constexpr int kHistorySlots = 1;  // the rolling spring torque (N m)
  static constexpr std::array<const char*, 1> kPairProperties{"rolling_friction"};
  static constexpr bool kNeedsSpinDirection = false;
  double damping_ratio = 0.3;
  explicit RollingEpsd(const ContactSelection& s) : damping_ratio(s.parameter("damping_ratio")) {}

  void evaluate(const ContactInput& c, double mu_r, double normal_force, double normal_stiffness,
                Vec3& spring, ContactOutput& out) const {
    if (mu_r <= 0) return;
    const Vec3& n = c.normal;
    keep_in_tangent_plane(spring, n);
    Vec3 wr = c.omega_i - c.omega_j;
    wr -= wr.dot(n) * n;
    const double kr = 2.25 * normal_stiffness * mu_r * mu_r * c.r_star * c.r_star;
    spring -= kr * c.dt * wr;
    const double limit = mu_r * c.r_star * normal_force;
    const double s = spring.norm();
    Vec3 torque = spring;
    if (s > limit) {
      spring *= limit / s;  // fully mobilised: plastic, no damping
      torque = spring;
    } else {
      const double ir = 1.4 * c.m_star * c.r_star * c.r_star;
      torque -= 2.0 * damping_ratio * std::sqrt(ir * kr) * wr;
    }
    out.torque_i += torque;
    out.torque_j -= torque;
  }
  void evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& n,
                double normal_force, bool /*j_is_body*/, Vec3* history, ContactOutput& out) const {
    evaluate(c, pk.k.mu_r, normal_force, n.stiffness, history[0], out);
  }
};

}  // namespace repose::contact
