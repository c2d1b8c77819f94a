// What a contact sub-model sees of one sphere–sphere or sphere–wall contact. "i" is the sphere
// the force acts on; "j" is the other sphere or the wall. The normal points from j to i.
#pragma once
#include "repose/types.hpp"

namespace repose::contact {

struct ContactInput {
  Vec3 normal;     // unit, from j to i
  double overlap;  // > 0
  double r_star;   // effective radius (a wall has R = infinity, so R* = r_i)
  double m_star;   // effective mass from the clump masses (a wall has m = infinity)
  Vec3 v_rel;      // velocity of i minus velocity of j at the contact point
  Vec3 omega_i;    // angular velocity of i's clump (world)
  Vec3 omega_j;    // angular velocity of j's clump (zero for a wall)
  Vec3 spin_dir_i;  // omega_i / |omega_i| (zero when i does not spin), kept per clump
  Vec3 spin_dir_j;  // same for j (zero for a wall)
  // Contact point minus i's (j's) clump centre of mass: the lever arm. Its length, R_i in the
  // constant-torque rolling model, is taken only by the model that needs it.
  Vec3 arm_i;
  Vec3 arm_j;  // zero for a wall
  double dt;
};

struct ContactOutput {
  Vec3 force_on_i{0, 0, 0};          // normal + tangential; j gets the opposite
  Vec3 torque_i{0, 0, 0};            // extra torques (not from the force's lever arm) on i
  Vec3 torque_j{0, 0, 0};            // and on j
  Vec3 resisting_torque_i{0, 0, 0};  // torques that may only stop a rotation, never reverse it
  Vec3 resisting_torque_j{0, 0, 0};
  double normal_force = 0;  // magnitude, >= 0
};

}  // namespace repose::contact
