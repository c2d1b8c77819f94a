// Rolling friction, constant directional torque (EDEM standard, Ai et al. type A):
// tau_i = -mu_r Fn R_i omega_i/|omega_i|, with R_i the distance from the clump's centre of mass
// to the contact point. Each body gets its own torque from its own spin. The torque may only stop
// a rotation, never reverse it, so it is returned as a "resisting" torque that the integrator
// clamps (see solver/rigid_body_step.hpp). The spin direction omega/|omega| is kept per clump
// by the solver (ContactInput::spin_dir_i), so a contact takes only the lever's length.
#pragma once
#include <cmath>

#include "contact/sub_model.hpp"

namespace repose::contact {

struct RollingConstantTorque {
  static constexpr const char* kName = "constant_torque";
  static constexpr const char* kSummary =
      "EDEM standard (type A): tau_i = -mu_r Fn R_i w_i/|w_i|, clamped so it only stops a spin";
  static constexpr NoParameters kParameters{};
  static constexpr int kHistorySlots = 0;
  static constexpr std::array<const char*, 1> kPairProperties{"rolling_friction"};
  static constexpr bool kNeedsSpinDirection = true;
  explicit RollingConstantTorque(const ContactSelection&) {}

  static void evaluate(const ContactInput& c, double mu_r, double normal_force, bool j_is_body,
                       ContactOutput& out) {
    if (mu_r <= 0 || normal_force <= 0) return;
    const double m = mu_r * normal_force;
    if (c.spin_dir_i.squaredNorm() > 0)
      out.resisting_torque_i -= (m * c.arm_i.norm()) * c.spin_dir_i;
    if (!j_is_body) return;
    if (c.spin_dir_j.squaredNorm() > 0)
      out.resisting_torque_j -= (m * c.arm_j.norm()) * c.spin_dir_j;
  }
  void evaluate(const PairConstants& pk, const ContactInput& c, const NormalResult& /*n*/,
                double normal_force, bool j_is_body, Vec3* /*history*/, ContactOutput& out) const {
    evaluate(c, pk.k.mu_r, normal_force, j_is_body, out);
  }
};

}  // namespace repose::contact
