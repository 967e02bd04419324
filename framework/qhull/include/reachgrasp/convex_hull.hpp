#pragma once
// Convex hull of a wrench set with qhull's reentrant C++ API (DESIGN §1.3), for wrench
// sets of any dimension. Its own library, reachgrasp_qhull (target
// reachgrasp::reachgrasp_qhull), so that qhull is loaded only by what uses it (the `qhull`
// FC plugin, the tests); planar grasps use PlanarHull in the core library.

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
  // points: d x m, one point per column. options: qhull's (qhull.org/html/qh-optq.htm),
  // "" for its defaults (which merge coplanar facets; in d >= 5 with exact pre-merges,
  // Qx); "Q0" does not merge: about 40 % faster in R^6, its facets then may be split
  // where the merged hull has one, and rare precision trouble ends in the message.
  explicit ConvexHull(const Eigen::Ref<const Eigen::MatrixXd>& points, const char* options = "");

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

struct GraspQuality;  // force_closure.hpp

// FC and ε of a wrench set from its qhull hull (as hull_quality of force_closure.hpp).
GraspQuality hull_quality(const ConvexHull& hull, double tolerance = 1e-9);

// FC and ε of a wrench set (d x m, one wrench per column) by its convex hull: FC iff
// the hull is full-dimensional and ε > tolerance (tolerance >= 0, wrench units).
GraspQuality evaluate_wrench_quality(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double tolerance = 1e-9);

}  // namespace reachgrasp
