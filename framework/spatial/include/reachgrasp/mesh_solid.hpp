#pragma once
// A closed triangle mesh itself as the object's solid, non-convex as it may be (issue 30):
// a cup's inside and a handle's gap are free space. In reachgrasp_spatial.
//
// Two layers. The solid's own queries are exact where they decide: a point's signed
// distance exactly, by its closest surface point (CGAL's AABB tree) and the winding number
// of a ray's crossings (inside where it is positive: overlapping parts are their union);
// whether a segment, a box or a convex body meets the solid exactly (FCL's collision test
// of the mesh's bounding-volume hierarchy, or a point of the body inside), with the
// guide's measure of how far or how deep (at least a millionth of the mesh's size either
// way). Its guide() is a signed-distance grid, fast enough for the IK's inner loop, whose
// distances are close to the exact ones near the surface (distance_grid.hpp);
// Reachability judges with the guide and confirms every configuration it finds
// executable with these queries.

#include <memory>

#include <Eigen/Core>

#include "reachgrasp/mesh.hpp"
#include "reachgrasp/solid.hpp"

namespace reachgrasp {

struct MeshSolidData;  // mesh_solid.cpp: the trees
class DistanceGrid;    // distance_grid.hpp

class MeshSolid final : public Solid {
 public:
  struct Options {
    // Node spacing of the guide's fine grid, object units, > 0; 0: the mesh's bounding-box
    // diagonal / 128, at most 2, coarser where the grid would pass 2e7 nodes (a large
    // object in mm).
    double spacing = 0.0;
    // The fine grid covers every point within `band` of the surface outside it and
    // `inner_band` inside it, both > 0: outside, the largest fingertip or link radius it
    // must measure plus the tolerances; inside, the depths that need more than their sign.
    // Elsewhere the guide's values are a coarser grid's (4 spacings).
    double band = 16.0;
    double inner_band = 4.0;
  };

  // mesh: closed and wound outward (mesh_problem accepts it), object units. Throws
  // std::invalid_argument otherwise or for options out of range.
  MeshSolid(const TriangleMesh& mesh, Options options);
  ~MeshSolid() override;

  Distance point(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  // `body` must be an FclConvexBody (fcl_convex.hpp).
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;
  const Solid& guide() const override;

  // The guide's fine spacing and band, as used.
  double spacing() const;
  double band() const { return options_.band; }
  double inner_band() const { return options_.inner_band; }

 private:
  // The guide's measure with the solid's sign: at most minus a millionth of the mesh's size
  // where they meet, at least that apart.
  Distance judged(Distance guided, bool meets) const;
  Options options_;
  std::unique_ptr<const MeshSolidData> data_;
  std::unique_ptr<const DistanceGrid> grid_;
};

}  // namespace reachgrasp
