#pragma once
// FCL's shapes for the queries of a Solid (fcl_convex.cpp's hulls, mesh_solid.cpp's mesh).

#include <Eigen/Geometry>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/constants.h>

namespace reachgrasp::detail {

inline fcl::Transform3d fcl_transform(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = rotation;
  t.translation() = translation;
  return t;
}

// visit(shape, pose) with the segment [a, b] as FCL's capsule of radius 0 (its axis z), or
// a sphere of radius 0 if a == b.
template <class Visit>
auto with_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Visit& visit) {
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (!(length > 0.0)) return visit(fcl::Sphered(0.0), fcl_transform(Eigen::Matrix3d::Identity(), a));
  const Eigen::Matrix3d rotation =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
  return visit(fcl::Capsuled(0.0, length), fcl_transform(rotation, 0.5 * (a + b)));
}

}  // namespace reachgrasp::detail
