#include "reachgrasp/solid.hpp"

#include <cmath>
#include <stdexcept>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/shape_distance.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

const BodyPose kIdentity{};

Solid::Distance from_segment(const SegmentBox& r) { return {r.distance, r.on_segment, r.direction, r.slope}; }
// box_box's and a convex body's pairs with the query first: its direction is the query's.
Solid::Distance from_pair(const BoxPair& r) { return {r.distance, r.at, r.direction, r.slope}; }

}  // namespace

Solid::~Solid() = default;

BallSolid::BallSolid(double radius) : radius_(radius) {
  if (!(std::isfinite(radius) && radius > 0.0)) throw std::invalid_argument("BallSolid: the radius must be finite and > 0");
  lower_ = Vector3d::Constant(-radius);
  upper_ = Vector3d::Constant(radius);
}

Solid::Distance BallSolid::point(const Vector3d& x) const {
  const double norm = x.norm();
  return {norm - radius_, x, norm > 0.0 ? Vector3d(x / norm) : Vector3d::UnitZ(), 1.0};
}

Solid::Distance BallSolid::segment(const Vector3d& a, const Vector3d& b, double) const {
  return point(point_segment(Vector3d::Zero(), a, b).on_segment);
}

// The centre's signed distance to the query (segment_box's, of a zero-length segment at the
// centre), less the radius; translating the query moves the centre the other way.
Solid::Distance BallSolid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents,
                                double) const {
  const SegmentBox r = segment_box(Vector3d::Zero(), Vector3d::Zero(), centre, rotation, half_extents);
  return {r.distance - radius_, r.on_box, -r.direction, r.slope};
}

Solid::Distance BallSolid::convex(const ConvexBody& body, const BodyPose& pose, double) const {
  const SegmentBox r = body.segment(pose, Vector3d::Zero(), Vector3d::Zero());
  return {r.distance - radius_, r.on_box, -r.direction, r.slope};
}

BoxSolid::BoxSolid(const Vector3d& size) : half_(0.5 * size) {
  if (!(size.allFinite() && size.minCoeff() > 0.0)) throw std::invalid_argument("BoxSolid: edge lengths must be finite and > 0");
  lower_ = -half_;
  upper_ = half_;
}

Solid::Distance BoxSolid::point(const Vector3d& x) const { return segment(x, x); }

Solid::Distance BoxSolid::segment(const Vector3d& a, const Vector3d& b, double) const {
  return from_segment(segment_box(a, b, Vector3d::Zero(), Eigen::Matrix3d::Identity(), half_));
}

Solid::Distance BoxSolid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents,
                               double) const {
  return from_pair(box_box(centre, rotation, half_extents, Vector3d::Zero(), Eigen::Matrix3d::Identity(), half_));
}

Solid::Distance BoxSolid::convex(const ConvexBody& body, const BodyPose& pose, double) const {
  return from_pair(body.box(pose, Vector3d::Zero(), Eigen::Matrix3d::Identity(), half_));
}

}  // namespace reachgrasp
