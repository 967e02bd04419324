#pragma once
// A mesh as a convex collision body: the convex hull of its vertices (qhull), with its
// distances to segments, boxes and other such bodies by FCL's GJK and EPA (libccd). It
// lives in the hands/urdf plugin, so that FCL is loaded only with a URDF hand.

#include <memory>

#include <Eigen/Core>

#include "reachgrasp/convex_body.hpp"

namespace fcl {
template <typename S>
class Convex;
}

namespace reachgrasp::urdf_hand {

class FclConvexBody final : public ConvexBody {
 public:
  // The convex hull of `points` (3 x m, body frame). Throws std::invalid_argument when
  // they span no solid (fewer than 4 points, or all on one plane), with qhull's reason.
  static std::shared_ptr<const FclConvexBody> hull_of(const Eigen::Matrix3Xd& points);

  SegmentBox segment(const BodyPose& pose, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override;
  BoxPair box(const BodyPose& pose, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
              const Eigen::Vector3d& half_extents) const override;
  BoxPair convex(const BodyPose& pose, const ConvexBody& other, const BodyPose& other_pose) const override;

  FclConvexBody(std::vector<Eigen::Vector3d> vertices, std::vector<EdgeIndices> edges,
                std::shared_ptr<const fcl::Convex<double>> shape);

 private:
  std::shared_ptr<const fcl::Convex<double>> shape_;
};

}  // namespace reachgrasp::urdf_hand
