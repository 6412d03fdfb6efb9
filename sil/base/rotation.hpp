// The ZYX Euler rotation the sensor models and the navigation share.
#pragma once

#include <Eigen/Geometry>

namespace sil {

/// Rotation body -> {D} of the ZYX Euler angles rpy = (roll phi, pitch theta, heading psi) [rad].
inline Eigen::Matrix3d rot_nb(const double rpy[3]) {
    return (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

}  // namespace sil
