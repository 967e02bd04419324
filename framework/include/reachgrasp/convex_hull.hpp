#pragma once
// Convex hull of a wrench set with qhull's reentrant C++ API (DESIGN §1.3).

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace reachgrasp {

// One facet: outward unit normal a and offset b, with a·x + b <= 0 inside the hull.
// `vertices` are column indices of the input points that lie on the facet.
struct HullFacet {
  Eigen::VectorXd normal;
  double offset = 0.0;
  std::vector<std::size_t> vertices;
};

// The convex hull of a finite point set in R^d (d >= 2), computed once, read-only.
//
// A point set that does not span R^d (too few points, all on a hyperplane) has no
// full-dimensional hull: `full_dimensional()` is false, `message()` says why, and there
// are no facets. That is a result, never an exception.
class ConvexHull {
 public:
  // points: d x m, one point per column.
  explicit ConvexHull(const Eigen::Ref<const Eigen::MatrixXd>& points);

  bool full_dimensional() const { return full_dimensional_; }
  const std::string& message() const { return message_; }
  const std::vector<HullFacet>& facets() const { return facets_; }
  // Column indices of the input points that are hull vertices, ascending.
  const std::vector<std::size_t>& vertices() const { return vertices_; }
  // min over facets of (−b): the signed distance from the origin to the nearest facet
  // plane, > 0 iff the origin is strictly inside. -infinity when not full-dimensional.
  double origin_depth() const { return origin_depth_; }

 private:
  bool full_dimensional_ = false;
  std::string message_;
  std::vector<HullFacet> facets_;
  std::vector<std::size_t> vertices_;
  double origin_depth_;
};

}  // namespace reachgrasp
