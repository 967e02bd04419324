#include "reachgrasp/support_plane.hpp"

#include <cmath>
#include <stdexcept>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {

using Eigen::Vector3d;

SupportPlane::SupportPlane(const Vector3d& normal, double offset, double clearance)
    : normal_(normal), offset_(offset), clearance_(clearance) {
  if (!(normal.allFinite() && std::abs(normal.norm() - 1.0) < 1e-9))
    throw std::invalid_argument("SupportPlane: the normal must be a unit vector");
  if (!std::isfinite(offset)) throw std::invalid_argument("SupportPlane: the offset must be finite");
  if (!(std::isfinite(clearance) && clearance >= 0.0))
    throw std::invalid_argument("SupportPlane: the clearance must be finite and >= 0");
  // The half-space's bounding box: unbounded, except below along an axis normal.
  constexpr double inf = std::numeric_limits<double>::infinity();
  lower_ = Vector3d::Constant(-inf);
  upper_ = Vector3d::Constant(inf);
  for (int k = 0; k < 3; ++k)
    if (normal == Vector3d::Unit(k)) upper_[k] = -offset;
    else if (normal == -Vector3d::Unit(k)) lower_[k] = offset;
}

SupportPlane SupportPlane::under(const Eigen::Matrix3Xd& points, const Vector3d& up, double gap, double clearance) {
  if (points.cols() == 0) throw std::invalid_argument("SupportPlane: no point to stand under");
  // Scaled before normalising, so that a huge or tiny finite axis still has a direction.
  const double largest = up.cwiseAbs().maxCoeff();
  if (!(std::isfinite(largest) && largest > 0.0))
    throw std::invalid_argument("SupportPlane: the up direction must be finite and nonzero");
  if (!(std::isfinite(gap) && gap >= 0.0)) throw std::invalid_argument("SupportPlane: the gap must be finite and >= 0");
  const Vector3d normal = (up / largest).normalized();
  return SupportPlane(normal, gap - (normal.transpose() * points).minCoeff(), clearance);
}

Solid::Distance SupportPlane::point(const Vector3d& x) const { return {height(x), x, normal_, 1.0}; }

Solid::Distance SupportPlane::segment(const Vector3d& a, const Vector3d& b, double) const {
  return height(b) < height(a) ? point(b) : point(a);
}

Solid::Distance SupportPlane::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents,
                                  double) const {
  // The lowest corner: each axis taken to the side the normal leaves.
  const Vector3d along = rotation.transpose() * normal_;
  Vector3d corner = centre;
  for (int k = 0; k < 3; ++k) corner -= (along[k] >= 0.0 ? 1.0 : -1.0) * half_extents[k] * rotation.col(k);
  return point(corner);
}

Solid::Distance SupportPlane::convex(const ConvexBody& body, const BodyPose& pose, double) const {
  const Vector3d along = pose.rotation.transpose() * normal_;
  const Vector3d* lowest = &body.vertices().front();
  for (const Vector3d& v : body.vertices())
    if (along.dot(v) < along.dot(*lowest)) lowest = &v;
  return point(pose.a + pose.rotation * *lowest);
}

}  // namespace reachgrasp
