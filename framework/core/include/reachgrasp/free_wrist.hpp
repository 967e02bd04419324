#pragma once
// The free wrist of the hands that have one (hands/sah, hands/urdf): the object-from-palm
// rigid transform x_object = R x_palm + t as six variables, t (object units) and Z-Y-X
// Euler angles (a, b, c), R = Rz(a) Ry(b) Rx(c).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace reachgrasp {

// The six variables' names with their units (Hand::variable_names).
inline constexpr const char* kFreeWristVariableNames[6] = {
    "wrist x (object units)",  "wrist y (object units)",    "wrist z (object units)",
    "wrist yaw about z (rad)", "wrist pitch about y (rad)", "wrist roll about x (rad)"};

inline Eigen::Matrix3d euler_zyx(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(c, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// The Z-Y-X Euler angles of a rotation, b in [-pi/2, pi/2]; at gimbal lock a = 0.
inline Eigen::Vector3d euler_zyx_of(const Eigen::Matrix3d& r) {
  const double cb = std::hypot(r(0, 0), r(1, 0));
  const double b = std::atan2(-r(2, 0), cb);
  if (cb < 1e-12) return {0.0, b, std::atan2(-r(1, 2), r(1, 1))};
  return {std::atan2(r(1, 0), r(0, 0)), b, std::atan2(r(2, 1), r(2, 2))};
}

// The world axes w_k of the three angles at (a, b): d R / d angle_k = [w_k]x R, so a point
// x fixed to the palm moves by w_k × (x − t) per unit of angle k.
struct EulerAxes {
  Eigen::Vector3d w[3];
};
inline EulerAxes euler_zyx_axes(double a, double b) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  return {{Eigen::Vector3d::UnitZ(), Eigen::Vector3d(-sa, ca, 0.0), Eigen::Vector3d(ca * cb, sa * cb, -sb)}};
}

}  // namespace reachgrasp
