#include "reachgrasp/planar_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace reachgrasp {
namespace {

PlanarHull::PointSet point_bit(Eigen::Index c) { return PlanarHull::PointSet{1} << c; }

// The unit normal of the plane through a, b and c, oriented as (b − a) × (c − a); zero
// when they are collinear: one within PlanarHull::kFlatTolerance of the line through
// the others. The cross product is taken of the two shorter edges, so that its rounding
// is relative to the triangle's area, also for a sliver with one short edge (two nearly
// coincident points), where the two long edges would lose it.
Eigen::Vector3d plane_normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, bc = c - b;
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm(), bc2 = bc.squaredNorm();
  Eigen::Vector3d normal;
  double longest2;
  if (bc2 >= ab2 && bc2 >= ac2) {  // the apex a is opposite the longest edge
    normal = ab.cross(ac);
    longest2 = bc2;
  } else if (ac2 >= ab2) {  // apex b: (c − b) × (a − b)
    normal = bc.cross(-ab);
    longest2 = ac2;
  } else {  // apex c: (a − c) × (b − c)
    normal = ac.cross(bc);
    longest2 = ab2;
  }
  // |normal| is twice the area: the longest edge times the height over it.
  const double area2_squared = normal.squaredNorm();
  constexpr double kFlat2 = PlanarHull::kFlatTolerance * PlanarHull::kFlatTolerance;
  if (!(area2_squared > kFlat2 * longest2)) return Eigen::Vector3d::Zero();
  return normal / std::sqrt(area2_squared);
}

}  // namespace

PlanarHull::PlanarHull(const Eigen::Ref<const Eigen::Matrix3Xd>& points)
    : point_count_(static_cast<int>(points.cols())),
      normals_(3, 0),
      offsets_(1, 0),
      origin_depth_(-std::numeric_limits<double>::infinity()) {
  if (point_count_ > kMaxPoints)
    throw std::invalid_argument("PlanarHull: " + std::to_string(point_count_) + " points, at most " +
                                std::to_string(kMaxPoints) + " supported");
  if (point_count_ < 4) {
    give_up(Problem::too_few_points);
    return;
  }
  if (!points.allFinite()) {
    give_up(Problem::non_finite);
    return;
  }
  const Points copy = points;
  enumerate_planes(copy);
  if (problem_ != Problem::none) return;
  find_vertices(copy);
  origin_depth_ = (-offsets_).minCoeff();
}

std::string PlanarHull::message() const {
  switch (problem_) {
    case Problem::none: return {};
    case Problem::too_few_points:
      return std::to_string(point_count_) + " points cannot span a 3-dimensional hull";
    case Problem::non_finite: return "non-finite coordinates";
    case Problem::on_a_plane: return "the wrenches lie on a plane: their hull is flat";
    case Problem::on_a_line: return "the wrenches lie on a line";
    case Problem::inconsistent:
      return "the wrenches are within rounding of a degenerate set: their supporting planes are not the facets of "
             "a polytope of " + std::to_string(point_count_) + " vertices";
  }
  return "unknown";
}

void PlanarHull::give_up(Problem problem) {
  problem_ = problem;
  normals_.resize(3, 0);
  offsets_.resize(1, 0);
  vertices_ = 0;
}

// Every plane through three points that has all points on one side (within
// kFlatTolerance) is a facet plane; three points on a facet found already give it again
// and are skipped, so each facet is found once, through its first three points.
void PlanarHull::enumerate_planes(const Points& points) {
  const Eigen::Index m = points.cols();
  int planes = 0;
  normals_.resize(3, kMaxPlanes);
  offsets_.resize(1, kMaxPlanes);
  const auto on_a_known_plane = [&](PointSet triple) {
    for (int h = 0; h < planes; ++h)
      if ((plane_points_[static_cast<std::size_t>(h)] & triple) == triple) return true;
    return false;
  };
  bool spans_a_plane = false;
  std::array<double, kMaxPoints> side;
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = i + 1; j < m; ++j)
      for (Eigen::Index k = j + 1; k < m; ++k) {
        const PointSet triple = point_bit(i) | point_bit(j) | point_bit(k);
        if (on_a_known_plane(triple)) continue;
        const Eigen::Vector3d normal = plane_normal(points.col(i), points.col(j), points.col(k));
        if (normal.isZero(0.0)) continue;  // collinear
        spans_a_plane = true;
        // Signed distances from the plane; the three are on it by definition, also where
        // the rounding of a sliver's normal (two of them nearly coincident, or all three
        // nearly collinear) says otherwise.
        const double offset = normal.dot(points.col(i));
        double low = 0.0, high = 0.0;
        Eigen::Index c = 0;
        for (; c < m && !(low < -kFlatTolerance && high > kFlatTolerance); ++c) {
          side[static_cast<std::size_t>(c)] = (triple >> c) & 1u ? 0.0 : normal.dot(points.col(c)) - offset;
          low = std::min(low, side[static_cast<std::size_t>(c)]);
          high = std::max(high, side[static_cast<std::size_t>(c)]);
        }
        if (low < -kFlatTolerance && high > kFlatTolerance) continue;  // not a supporting plane
        if (high - low <= kFlatTolerance) return give_up(Problem::on_a_plane);
        if (planes == kMaxPlanes) return give_up(Problem::inconsistent);
        PointSet on_plane = 0;
        for (Eigen::Index c = 0; c < m; ++c)
          if (std::abs(side[static_cast<std::size_t>(c)]) <= kFlatTolerance) on_plane |= point_bit(c);
        const bool outward = high <= kFlatTolerance;  // the points on the normal's inner side
        normals_.col(planes) = outward ? normal : -normal;
        offsets_(planes) = outward ? -offset : offset;
        plane_points_[static_cast<std::size_t>(planes++)] = on_plane;
      }
  normals_.conservativeResize(3, planes);
  offsets_.conservativeResize(1, planes);
  if (!spans_a_plane)
    give_up(Problem::on_a_line);
  else if (planes < 4)  // a full-dimensional hull has four facets at least
    give_up(Problem::inconsistent);
}

// A point on three or more facets is a vertex: an edge lies on exactly two facets and
// a facet-interior point on one, so three facets through a point have normals of rank 3.
void PlanarHull::find_vertices(const Points& points) {
  PointSet on_one = 0, on_two = 0, on_three = 0;  // the points on at least one, two, three planes
  for (int h = 0; h < plane_count(); ++h) {
    on_three |= on_two & plane_points(h);
    on_two |= on_one & plane_points(h);
    on_one |= plane_points(h);
  }
  for (Eigen::Index c = 0; c < points.cols(); ++c) {
    if (!((on_three >> c) & 1u)) continue;
    bool repeats_a_vertex = false;  // coincident points lie on the same planes
    for (Eigen::Index d = 0; d < c && !repeats_a_vertex; ++d)
      repeats_a_vertex = ((vertices_ >> d) & 1u) &&
                         (points.col(c) - points.col(d)).cwiseAbs().maxCoeff() <= kFlatTolerance;
    if (!repeats_a_vertex) vertices_ |= point_bit(c);
  }
}

}  // namespace reachgrasp
