#pragma once
// The solid of a planar object: its contour extruded to a prism of the object's
// thickness, with exact distances to points, segments, boxes and convex bodies (hand–object
// collision).

#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/solid.hpp"

namespace reachgrasp {


// The solid P × [−h, h] in the object frame: P the closed region bounded by the contour,
// a simple polygon in the plane z = 0, and h = thickness / 2.
//
// Signed distance sd(x) of a point, in object units: outside, the Euclidean distance to
// the solid, sqrt(d_P(x_xy)² + max(|z| − h, 0)²); inside, minus the distance to the
// boundary, max(−d_∂P(x_xy), |z| − h). Every query returns a signed distance whose sign
// is exact up to rounding (<= 0 exactly when the query meets the closed solid).
//
// Built once in the constructor (a bounding-volume hierarchy of axis-aligned rectangles
// over index ranges of the contour edges, O(N log N)); immutable afterwards: queries are
// const, thread-safe and never allocate. Around a 1000-vertex contour (Release, one core
// of a 2.1 GHz machine, benchmarks/prism_benchmark.cpp): a point ~0.45 µs; a segment
// ~2.7 µs separated, ~3.8 µs meeting; a box ~7 µs separated, ~15 µs meeting. The cost
// grows with the number of edges near the query: ~2.5x to 4x for 10000 vertices.
class Prism final : public Solid {
 public:
  // contour: N >= 3 vertices of a simple polygon, in order, either orientation (an edge
  // joins the last vertex to the first), up to ~10^6 of them; consecutive duplicates are
  // ignored, and so are vertices on the straight segment between their neighbours (to within
  // 1e-12 of the contour's extent: the same solid, fewer edges); simplicity is not checked (a self-intersecting contour gives meaningless
  // signs). thickness: the full extent along z, > 0. Throws std::invalid_argument on fewer
  // than 3 distinct vertices, a non-finite value, a thickness <= 0 or not finite, or zero
  // area. Queries take finite coordinates.
  Prism(std::vector<Eigen::Vector2d> contour, double thickness);

  double thickness() const { return 2.0 * half_thickness_; }
  // The vertices as given to the constructor.
  const std::vector<Eigen::Vector2d>& contour() const { return contour_; }

  // Distance (solid.hpp): signed; the magnitude of a meeting query is each query's.

  // sd(x), exact everywhere.
  Distance point(const Eigen::Vector3d& x) const override;

  // The segment [a, b] (a == b allowed). Separated: the exact distance. Meeting: the
  // minimum of sd along the segment, i.e. minus the depth of its deepest point, to within
  // 1e-7 object units (a branch and bound on the segment parameter whose bounds use the
  // convexity, along a line, of the distance to each contour edge). The witness is that
  // deepest point. The bound search is capped; past the cap (never met in the tests) the
  // magnitude is still the depth of a segment point, a lower bound on the deepest depth.
  // With a cutoff, a segment separated from the prism by cutoff or more gives distance
  // +inf (witness and direction then say nothing), and only the contour nearer than the
  // cutoff is searched: the query for a penalty that vanishes beyond a clearance.
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;

  // The solid box centre + rotation·y, |y_k| <= half_extents(k) (rotation orthonormal,
  // half_extents >= 0). Separated: the exact distance. Meeting: the magnitude is the
  // largest depth reached inside the other solid by a point of these segments: the box's
  // 12 edges and its 3 axes through the centre (depth in the prism, as in segment()), and
  // the prism's edges — vertical at the vertices, contour edges at z = ±h — (depth in the
  // box); to within 1e-7. It is continuous in the pose, 0 at contact, and a lower bound
  // on both the depth of the box's deepest point in the prism and the penetration depth
  // (the shortest translation that separates the solids). It is exact when the deepest
  // point lies on one of those segments (a box corner or edge pushed into a face, a box
  // around the prism or across it, the prism's rim in a box); it underestimates when the
  // deepest point of the box is away from them (a face pressed flat into the prism off its
  // axes). The witness is the deepest such point (on a box segment, or on a prism edge
  // inside the box); direction and slope are the derivative of `distance` in the
  // translation of the box.
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;

  // A convex body at `pose` (convex_body.hpp), as box(): its edges for the box's (it has
  // no axes), its vertices for the corners and its own segment query for the prism's
  // edges, whose magnitude meeting is a penetration depth. Separated: the exact distance,
  // to the body's tolerance.
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

 private:
  struct Edge {
    Eigen::Vector2d start, end;
    Eigen::Vector2d outward_normal;  // unit
    double inverse_squared_length;
  };
  // Edges [begin, end) and their bounding rectangle; children at index + 1 and
  // second_child, none when second_child == 0.
  struct Node {
    Eigen::Vector2d lower, upper;
    std::uint32_t begin, end, second_child;
  };
  // The nearest point of the contour to a 2-D point: edge start + parameter·(end − start).
  struct Nearest {
    double distance;
    std::uint32_t edge;
    double parameter;
  };
  // A point of a segment: its parameter, distance to the contour and nearest edge.
  struct Probe {
    double t, distance;
    std::uint32_t edge;
  };
  struct Crossings;
  struct BoxSearch;

  std::uint32_t build(std::uint32_t begin, std::uint32_t end);
  template <class Bound, class Limit, class Leaf>
  void search(const Bound& bound, const Limit& limit, const Leaf& leaf) const;
  Nearest nearest(const Eigen::Vector2d& u) const;
  void crossings(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double from, double to,
                 Crossings& out) const;
  bool deepest_point(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& depth, double& parameter) const;
  void deepest_in_interval(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Probe from, Probe to, double& depth,
                           double& parameter) const;
  Distance separated_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double cutoff) const;
  void box_against_prism_edges(BoxSearch& search) const;
  template <class Segments, class Vertices>
  Distance polytope(BoxSearch& search, const Segments& segments, const Vertices& vertices) const;

  std::vector<Eigen::Vector2d> contour_;
  double half_thickness_;
  std::vector<Edge> edges_;
  std::vector<Node> nodes_;
};

}  // namespace reachgrasp
