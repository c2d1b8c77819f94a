#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace repose {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // unit quaternion, rotates body frame into world frame
}  // namespace repose
