// LIGGGHTS's rolling friction `cdt`, for like-for-like comparison with LIGGGHTS:
// w_r = w_i - w_j with its component along the normal removed (no torsion),
// T = mu_r (kn dn) R* w_r/|w_r|, kn dn the elastic normal force only; i gets -T, j gets +T.
// Against a wall the wall's spin is ignored and R* is the sphere's radius.
#pragma once
#include "contact/sub_model.hpp"

namespace repose::contact {

struct RollingCdt {
  static constexpr const char* kName = "cdt";
  static constexpr const char* kSummary =
      "LIGGGHTS cdt: T = mu_r (elastic Fn) R* w_r/|w_r| on the relative rolling rate";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 1> kPairProperties{"rolling_friction"};
  static constexpr bool kNeedsSpinDirection = false;
  explicit RollingCdt(const ContactSelection&) {}

  static void evaluate(const ContactInput& c, double mu_r, double elastic_normal_force,
                       ContactOutput& out) {
    if (mu_r <= 0) return;
    Vec3 wr = c.omega_i - c.omega_j;
    wr -= wr.dot(c.normal) * c.normal;
    const double w = wr.norm();
    if (w <= 0) return;
    const Vec3 t = (mu_r * elastic_normal_force * c.r_star / w) * wr;
    out.torque_i -= t;
    out.torque_j += t;
  }
  void evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& n,
                double /*normal_force*/, bool /*j_is_body*/, Vec3* /*history*/,
                ContactOutput& out) const {
    evaluate(c, pk.k.mu_r, n.force, out);
  }
};

}  // namespace repose::contact
