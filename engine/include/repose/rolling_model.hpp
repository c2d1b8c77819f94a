#pragma once
#include <string>

namespace repose {
// Which rolling-resistance law a simulation uses.
enum class RollingModel {
  kConstantTorque,  // EDEM standard (type A): tau = -mu_r Fn R_i w_i/|w_i|
  kCdt,             // LIGGGHTS `cdt`: relative spin, R*, elastic normal force
  kEpsd,            // elastic-plastic spring-dashpot (Ai et al. type C)
};
inline const char* to_string(RollingModel m) {
  switch (m) {
    case RollingModel::kCdt:
      return "cdt";
    case RollingModel::kEpsd:
      return "epsd";
    default:
      return "constant_torque";
  }
}
}  // namespace repose
