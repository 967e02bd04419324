#pragma once
// A convex polytope as a collision body of a hand (BodyShape::convex): a mesh's convex
// hull, say. The core knows its vertices and edges; the exact distances that involve it
// are the hand's to supply, through this interface, so that the collision library behind
// them (hands/urdf: FCL's GJK and EPA) is loaded only with the hand that needs it.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/shape_distance.hpp"

namespace reachgrasp {

struct BodyPose;  // hand.hpp

class ConvexBody {
 public:
  using EdgeIndices = std::array<std::uint32_t, 2>;

  // In the body frame: a vertex v is at pose.a + pose.rotation · v in the object frame.
  // vertices: at least 4 finite points; edges: pairs of distinct indices into them, at
  // least 6. Throws std::invalid_argument otherwise (not checked: convexity, which the
  // subclass's distances assume, and that the edges are the polytope's).
  ConvexBody(std::vector<Eigen::Vector3d> vertices, std::vector<EdgeIndices> edges);
  virtual ~ConvexBody();
  ConvexBody(const ConvexBody&) = delete;
  ConvexBody& operator=(const ConvexBody&) = delete;

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<EdgeIndices>& edges() const { return edges_; }
  // The body-frame box [centre − half_extents, centre + half_extents] that holds every
  // vertex, and the radius of the ball around the body-frame origin that does.
  const Eigen::Vector3d& box_centre() const { return box_centre_; }
  const Eigen::Vector3d& box_half_extents() const { return box_half_extents_; }
  double radius() const { return radius_; }

  // The segment [a, b] (object frame) against the body at `pose`, with segment_box's
  // fields and signs (on_box: the body's point). Separated: the exact distance, to the
  // subclass's tolerance. Meeting: minus the penetration depth, the shortest translation
  // of the segment that separates them; 0 at contact, continuous in the pose.
  virtual SegmentBox segment(const BodyPose& pose, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const = 0;
  // The body at `pose` against a solid box, and against another convex body, with
  // box_box's fields and signs (the body is the first); meeting: minus the penetration
  // depth.
  virtual BoxPair box(const BodyPose& pose, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
                      const Eigen::Vector3d& half_extents) const = 0;
  virtual BoxPair convex(const BodyPose& pose, const ConvexBody& other, const BodyPose& other_pose) const = 0;

 private:
  std::vector<Eigen::Vector3d> vertices_;
  std::vector<EdgeIndices> edges_;
  Eigen::Vector3d box_centre_, box_half_extents_;
  double radius_ = 0.0;
};

}  // namespace reachgrasp
