#pragma once
// Convex shapes with FCL's distances (libccd's GJK) and, where they meet, exact penetration
// depths by separating axes, in reachgrasp_spatial: a mesh as a convex body, the convex hull
// of its vertices (qhull), for a URDF hand's mesh links; and a 3-D object's solid
// (spatial_problem.hpp), an FCL primitive or a hull.

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/solid.hpp"

namespace fcl {
template <typename S>
class Convex;
}

namespace reachgrasp {

struct FclPolytope;  // fcl_convex.cpp: the body as its depths read it

class FclConvexBody final : public ConvexBody {
 public:
  // The convex hull of `points` (3 x m, body frame). Throws std::invalid_argument when
  // they span no solid (fewer than 4 points, or all on one plane), with qhull's reason.
  static std::shared_ptr<const FclConvexBody> hull_of(const Eigen::Matrix3Xd& points);
  // The convex hull of `points` when it has at most `max_vertices` vertices; else the
  // polytope that holds it bounded by its supporting planes of max_vertices / 2 + 2
  // directions spread evenly over the sphere, which has at most max_vertices vertices
  // (a dense, rounded mesh: a few hundred vertices where its hull has thousands; it lies
  // outside the hull by a few percent of its size: with 256, 3.6 % of the largest
  // semi-axis of an ellipsoid 10 x 6 x 4, HoldingPolytopes in tests/urdf/fcl_convex_test.cpp).
  // max_vertices >= 8; throws as hull_of. `hull_vertices`, if given: how many the hull had.
  static std::shared_ptr<const FclConvexBody> holding_polytope_of(const Eigen::Matrix3Xd& points,
                                                                  std::size_t max_vertices,
                                                                  std::size_t* hull_vertices = nullptr);

  BoxPair box(const BodyPose& pose, const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
              const Eigen::Vector3d& half_extents) const override;
  BoxPair convex(const BodyPose& pose, const ConvexBody& other, const BodyPose& other_pose) const override;

  // A point (a == b) inside the body is answered by its facet planes alone (minus the
  // distance to the nearest).
  SegmentBox segment(const BodyPose& pose, const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override;

  // planes: the facets' outward unit normals (rows 0-2) and offsets (row 3), n · x + b <= 0
  // inside, body frame; edge_facets: for each edge, the columns of its two facets. Throws
  // std::invalid_argument when edge_facets does not name two facets for each edge.
  FclConvexBody(std::vector<Eigen::Vector3d> vertices, std::vector<EdgeIndices> edges,
                std::shared_ptr<const fcl::Convex<double>> shape, Eigen::Matrix4Xd planes,
                std::vector<std::array<int, 2>> edge_facets);
  const fcl::Convex<double>& shape() const { return *shape_; }
  const FclPolytope& polytope() const { return *polytope_; }

 private:
  std::shared_ptr<const fcl::Convex<double>> shape_;
  Eigen::Matrix4Xd planes_;
  std::shared_ptr<const FclPolytope> polytope_;
};

// A convex hull in the object frame as the object's solid: its queries are FCL's distances
// to the query's shape (a segment as a capsule of radius 0), meeting: minus the penetration
// depth; a point's as FclConvexBody::segment answers it. A convex body
// of a query must be an FclConvexBody.
class FclSolid final : public Solid {
 public:
  // The convex hull of points (3 x m), as FclConvexBody::hull_of.
  explicit FclSolid(const Eigen::Matrix3Xd& points);

  Distance point(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

 private:
  std::shared_ptr<const FclConvexBody> hull_;
};

}  // namespace reachgrasp
