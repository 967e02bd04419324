#pragma once
// The convex hull of a planar grasp's primitive wrenches (at most 16 points of R^3) by
// enumerating its supporting planes (DESIGN §1.3, §1.4): no approximation, fixed
// capacity, no heap allocation. For so few points it is one to two orders of magnitude
// faster than building a general hull (ConvexHull, qhull), with the same facets
// (coplanar ones merged), vertices and ε.

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

// The hull of m <= kMaxPoints points of R^3 (one per column), computed once, read-only.
//
// Facets are the distinct supporting planes: every plane through three of the points
// that has all the others on one side. Coplanar facets are one plane (as qhull merges
// them), whatever the number of points on it. A vertex is an extreme point: one that
// lies on at least three facets, i.e. on facets whose normals span R^3 (a facet-interior
// point lies on one facet, an edge-interior point on the two of its edge). Of points
// that coincide, only the first is a vertex (qhull takes the one it meets first).
//
// Rounding: a point within kFlatTolerance (wrench units) of a plane lies on it, of a
// line through two others is collinear with them, of another point coincides with it.
// A set that does not span R^3 (fewer than four points, all on one plane or line,
// non-finite coordinates) has no full-dimensional hull: `full_dimensional()` is false,
// `message()` says why and there are no planes; so has a set within a few
// kFlatTolerance of flat that looks like more facets than a polytope can have. That is a
// result, never an exception.
class PlanarHull {
 public:
  static constexpr int kMaxPoints = kPlanarWrenchesPerContact * static_cast<int>(kMaxFingers);
  // The most facets a polytope of kMaxPoints vertices has (Euler: 2V − 4).
  static constexpr int kMaxPlanes = 2 * kMaxPoints - 4;
  static constexpr double kFlatTolerance = 1e-12;

  // Bit c stands for point (column) c.
  using PointSet = std::uint32_t;
  using Points = GraspWrenches;
  using Normals = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxPlanes>;
  using Offsets = Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxPlanes>;

  // points: 3 x m, m <= kMaxPoints (throws std::invalid_argument otherwise).
  explicit PlanarHull(const Eigen::Ref<const Eigen::Matrix3Xd>& points);

  int point_count() const { return point_count_; }
  bool full_dimensional() const { return problem_ == Problem::none; }
  // Why the hull is not full-dimensional; empty when it is.
  std::string message() const;

  int plane_count() const { return static_cast<int>(normals_.cols()); }
  // Plane h: outward unit normal a_h (column h) and offset b_h, a_h·x + b_h <= 0 inside.
  const Normals& normals() const { return normals_; }
  const Offsets& offsets() const { return offsets_; }
  // The points on plane h: its vertices and any points inside its facet or on its edges.
  PointSet plane_points(int h) const { return plane_points_[h]; }
  PointSet vertices() const { return vertices_; }
  bool is_vertex(int c) const { return (vertices_ >> c) & 1u; }

  // min_h (−b_h): the signed distance from the origin to the nearest plane, > 0 iff the
  // origin is strictly inside (the Ferrari–Canny ε). -infinity when not full-dimensional.
  double origin_depth() const { return origin_depth_; }

 private:
  enum class Problem { none, too_few_points, non_finite, on_a_plane, on_a_line, inconsistent };

  void enumerate_planes(const Points& points);
  void find_vertices(const Points& points);
  void give_up(Problem problem);

  int point_count_ = 0;
  Problem problem_ = Problem::none;
  Normals normals_;
  Offsets offsets_;
  std::array<PointSet, kMaxPlanes> plane_points_{};
  PointSet vertices_ = 0;
  double origin_depth_ = 0.0;
};

}  // namespace reachgrasp
