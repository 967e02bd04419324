#include "reachgrasp/fcl_convex.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

fcl::Transform3d transform(const Eigen::Matrix3d& rotation, const Vector3d& translation) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = rotation;
  t.translation() = translation;
  return t;
}

// FCL's signed distance and nearest points (object frame) of two shapes.
struct Nearest {
  double distance;
  Vector3d on_first, on_second;
  // Unit: translating the first shape along it increases the distance. Separated, the
  // nearest points are apart along it; meeting (EPA), they are the points of each that
  // lie deepest in the other, apart along minus it.
  Vector3d direction;
};
Nearest nearest(const fcl::CollisionGeometryd& first, const fcl::Transform3d& first_pose,
                const fcl::CollisionGeometryd& second, const fcl::Transform3d& second_pose) {
  fcl::DistanceRequestd request(true, true);  // nearest points, signed distance
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::DistanceResultd result;
  fcl::distance(&first, first_pose, &second, second_pose, request, result);
  Nearest out{result.min_distance, result.nearest_points[0], result.nearest_points[1], Vector3d::UnitZ()};
  const Vector3d apart = out.on_first - out.on_second;
  if (const double length = apart.norm(); length > 0.0)
    out.direction = (out.distance < 0.0 ? -apart : apart) / length;
  return out;
}

// A segment as FCL's capsule of radius 0 (its axis z), or a sphere of radius 0 if a == b.
template <class Visit>
auto with_segment(const Vector3d& a, const Vector3d& b, const Visit& visit) {
  const Vector3d axis = b - a;
  const double length = axis.norm();
  if (!(length > 0.0)) return visit(fcl::Sphered(0.0), transform(Eigen::Matrix3d::Identity(), a));
  const Eigen::Matrix3d rotation = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis / length).toRotationMatrix();
  return visit(fcl::Capsuled(0.0, length), transform(rotation, 0.5 * (a + b)));
}

BoxPair pair_of(const Nearest& n) { return {n.distance, n.on_first, n.on_second, n.on_first, n.direction, 1.0}; }

const fcl::Convex<double>& fcl_shape_of(const ConvexBody& body) {
  const auto* fcl_body = dynamic_cast<const FclConvexBody*>(&body);
  if (fcl_body == nullptr) throw std::logic_error("FCL's distances need a convex body of FCL's (FclConvexBody)");
  return fcl_body->shape();
}

}  // namespace

FclConvexBody::FclConvexBody(std::vector<Vector3d> vertices, std::vector<EdgeIndices> edges,
                             std::shared_ptr<const fcl::Convex<double>> shape, Eigen::Matrix4Xd planes)
    : ConvexBody(std::move(vertices), std::move(edges)), shape_(std::move(shape)), planes_(std::move(planes)) {}

std::shared_ptr<const FclConvexBody> FclConvexBody::hull_of(const Eigen::Matrix3Xd& points) {
  if (points.cols() < 4) throw std::invalid_argument("fewer than 4 points span no solid");
  const ConvexHull hull{points};
  if (!hull.full_dimensional()) throw std::invalid_argument("the points span no solid: " + hull.message());
  // The hull's vertices, renumbered; each facet's in counter-clockwise order seen from
  // outside (FCL's face encoding), by angle around the facet's centre.
  std::map<std::size_t, int> index;
  auto vertices = std::make_shared<std::vector<Vector3d>>();
  for (const std::size_t v : hull.vertices()) {
    index[v] = static_cast<int>(vertices->size());
    vertices->push_back(points.col(static_cast<Eigen::Index>(v)));
  }
  auto faces = std::make_shared<std::vector<int>>();
  std::vector<EdgeIndices> edges;
  Eigen::Matrix4Xd planes(4, static_cast<Eigen::Index>(hull.facets().size()));
  for (const HullFacet& facet : hull.facets()) {
    planes.col(static_cast<Eigen::Index>(&facet - hull.facets().data())) << facet.normal.head<3>(), facet.offset;
    const Vector3d normal = facet.normal.head<3>();
    Vector3d centre = Vector3d::Zero();
    for (const std::size_t v : facet.vertices) centre += points.col(static_cast<Eigen::Index>(v));
    centre /= static_cast<double>(facet.vertices.size());
    const Vector3d u = (points.col(static_cast<Eigen::Index>(facet.vertices.front())) - centre).normalized();
    const Vector3d w = normal.cross(u);
    std::vector<std::pair<double, int>> around;
    for (const std::size_t v : facet.vertices) {
      const Vector3d d = points.col(static_cast<Eigen::Index>(v)) - centre;
      around.emplace_back(std::atan2(d.dot(w), d.dot(u)), index.at(v));
    }
    std::sort(around.begin(), around.end());
    faces->push_back(static_cast<int>(around.size()));
    for (std::size_t k = 0; k < around.size(); ++k) {
      faces->push_back(around[k].second);
      const int next = around[(k + 1) % around.size()].second;
      edges.push_back({static_cast<std::uint32_t>(std::min(around[k].second, next)),
                       static_cast<std::uint32_t>(std::max(around[k].second, next))});
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto shape = std::make_shared<const fcl::Convex<double>>(vertices, static_cast<int>(hull.facets().size()), faces);
  return std::make_shared<const FclConvexBody>(*vertices, std::move(edges), std::move(shape), std::move(planes));
}

SegmentBox FclConvexBody::segment(const BodyPose& pose, const Vector3d& a, const Vector3d& b) const {
  if (a == b) {  // a point: inside, its facet planes
    const Vector3d local = pose.rotation.transpose() * (a - pose.a);
    Eigen::Index facet = 0;
    const double height = (planes_.topRows<3>().transpose() * local + planes_.row(3).transpose()).maxCoeff(&facet);
    if (height <= 0.0) {
      const Vector3d normal = pose.rotation * planes_.col(facet).head<3>();
      return {height, 0.0, a, a - height * normal, normal, 1.0};
    }
  }
  const Nearest n = with_segment(a, b, [&](const auto& segment, const fcl::Transform3d& at) {
    return nearest(segment, at, *shape_, transform(pose.rotation, pose.a));
  });
  const Vector3d axis = b - a;
  const double squared = axis.squaredNorm();
  const double t = squared > 0.0 ? std::clamp((n.on_first - a).dot(axis) / squared, 0.0, 1.0) : 0.0;
  return {n.distance, t, n.on_first, n.on_second, n.direction, 1.0};
}

BoxPair FclConvexBody::box(const BodyPose& pose, const Vector3d& centre, const Eigen::Matrix3d& rotation,
                           const Vector3d& half_extents) const {
  return pair_of(nearest(*shape_, transform(pose.rotation, pose.a), fcl::Boxd(2.0 * half_extents),
                         transform(rotation, centre)));
}

BoxPair FclConvexBody::convex(const BodyPose& pose, const ConvexBody& other, const BodyPose& other_pose) const {
  return pair_of(nearest(*shape_, transform(pose.rotation, pose.a), fcl_shape_of(other),
                         transform(other_pose.rotation, other_pose.a)));
}

FclSolid::FclSolid(const Eigen::Matrix3Xd& points) : hull_(FclConvexBody::hull_of(points)) {
  lower_ = hull_->box_centre() - hull_->box_half_extents();
  upper_ = hull_->box_centre() + hull_->box_half_extents();
}

// The hull's own answers (FclConvexBody's), turned to the query's side: a polytope pair has
// the hull first, so the query moves the other way.
Solid::Distance FclSolid::point(const Vector3d& x) const { return segment(x, x); }

Solid::Distance FclSolid::segment(const Vector3d& a, const Vector3d& b, double) const {
  const SegmentBox r = hull_->segment(BodyPose{}, a, b);
  return {r.distance, r.on_segment, r.direction, r.slope};
}

Solid::Distance FclSolid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents) const {
  const BoxPair r = hull_->box(BodyPose{}, centre, rotation, half_extents);
  return {r.distance, r.on_second, -r.direction, r.slope};
}

Solid::Distance FclSolid::convex(const ConvexBody& body, const BodyPose& pose) const {
  const BoxPair r = hull_->convex(BodyPose{}, body, pose);
  return {r.distance, r.on_second, -r.direction, r.slope};
}

}  // namespace reachgrasp
