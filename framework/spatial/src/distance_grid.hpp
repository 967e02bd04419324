#pragma once
// A signed-distance grid as a Solid: MeshSolid's guide (mesh_solid.hpp), the fast stand-in
// the IK's inner loop queries.
//
// A lattice of nodes `spacing` apart over the mesh's bounding box grown by band + 5
// spacings, each holding a signed distance and its gradient, built in three steps:
// 1. every face gives its exact distance to the nodes within 1.5 spacings of its box;
// 2. a wavefront carries each node's closest face to its 6 neighbours, which keep it
//    where it is closer than theirs (a closest-point transform), nearest first, out to `band`
//    outside the surface and `inner_band` inside it: a node's face is then the closest
//    one but where the closest faces of two sheets meet between nodes (medial points),
//    where it is a face at most a little farther;
// and each node's sign is the winding number's (ExactDistance::crossings), row by row.
// Nodes the wavefront does not reach are left out; every node of a coarser lattice of 4
// spacings holds the exact distance (ExactDistance::at).
//
// A point's value is the trilinear blend of its cell's 8 corners' first-order expansions
// halved, Σ w_i (s_i + ½ g_i · (x − n_i)), which reproduces any quadratic exactly (the
// errors of plain trilinear interpolation and of the blend of full expansions are equal
// and opposite); its gradient the trilinear blend of theirs. Where a corner is beyond the
// band, the coarse lattice's trilinear value; beyond the lattice, the value where the way
// out leaves it plus the way's length. point_bound is max_i (s_i − |x − n_i|) over the
// cell's corners (sound where the nodes are exact, as sd is 1-Lipschitz); beyond the
// lattice, the distance to the surface's box.
//
// Bodies are measured by their least value over samples: a segment's at most a spacing
// apart, striding over what cannot come below the least so far or the cutoff, the least
// refined by golden-section search; a box's faces by branch and bound (a patch whose
// centre's value less its half-diagonal cannot come below the least so far or the cutoff
// is dropped; a leaf, at most 2 spacings round, by its centre and the corner its gradient
// falls to); a convex body's vertices and edges a spacing apart. Meeting, the least value
// is minus the deepest sample's depth. Immutable and thread-safe once built.

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/mesh.hpp"
#include "reachgrasp/solid.hpp"

namespace reachgrasp {

// What a grid needs of the exact signed distance (MeshSolid's). Called from up to
// std::thread::hardware_concurrency() threads at once.
struct SurfaceDistance {
  double distance = 0.0;
  Eigen::Vector3d gradient = Eigen::Vector3d::UnitX();  // unit
};
class ExactDistance {
 public:
  virtual ~ExactDistance() = default;
  virtual SurfaceDistance at(const Eigen::Vector3d& x) const = 0;
  // Where the line (·, y, z) crosses the surface, and +1 where it leaves the solid going
  // +x, −1 where it enters it (the winding number at a point is the sum ahead of it).
  virtual void crossings(double y, double z, std::vector<std::pair<double, int>>& out) const = 0;
};

class DistanceGrid final : public Solid {
 public:
  // mesh: closed and wound outward; spacing, band and inner_band > 0. Throws
  // std::invalid_argument when the lattice would exceed kMaxNodes.
  DistanceGrid(const TriangleMesh& mesh, double spacing, double band, double inner_band, const ExactDistance& exact);

  static constexpr double kMaxNodes = 2e7;

  Distance point(const Eigen::Vector3d& x) const override;
  double point_bound(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

  double spacing() const { return spacing_; }

  // The value at x and its gradient.
  struct Value {
    double value;
    Eigen::Vector3d gradient;
  };
  Value value(const Eigen::Vector3d& x) const;
  double level(const Eigen::Vector3d& x) const;  // the value alone

 private:
  // A lattice of nodes `step` apart from origin_, `counts` along each axis.
  struct Lattice {
    double step = 1.0;
    Eigen::Vector3i counts = Eigen::Vector3i::Constant(2);
    std::size_t index(int i, int j, int k) const {
      return (static_cast<std::size_t>(k) * static_cast<std::size_t>(counts[1]) + static_cast<std::size_t>(j)) *
                 static_cast<std::size_t>(counts[0]) +
             static_cast<std::size_t>(i);
    }
    std::size_t size() const {
      return static_cast<std::size_t>(counts[0]) * static_cast<std::size_t>(counts[1]) * static_cast<std::size_t>(counts[2]);
    }
  };
  // The cell of x in `lattice` (its lowest corner) and x in cell units, or false beyond it.
  bool locate(const Lattice& lattice, const Eigen::Vector3d& x, Eigen::Vector3i& cell, Eigen::Vector3d& local) const;
  template <bool kGradient>
  Value sample(const Eigen::Vector3d& x) const;
  Distance as_distance(const Eigen::Vector3d& x, const Value& v) const;
  static Distance far(const Eigen::Vector3d& at);  // beyond the cutoff: +inf
  void build_fine(const TriangleMesh& mesh, double band, double inner_band, const ExactDistance& exact);

  double spacing_;
  Eigen::Vector3d origin_, far_corner_;  // the lattices' box
  Lattice fine_lattice_, coarse_lattice_;
  std::vector<std::array<float, 4>> fine_;  // per node: sd and gradient; NaN beyond the band
  std::vector<float> coarse_;               // per coarse node: sd
};

}  // namespace reachgrasp
