// The FC verdicts of reachgrasp_qhull (convex_hull.hpp), apart from convex_hull.cpp:
// that one file is compiled as C++17 for qhull's headers, the framework's need C++20.
#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/force_closure.hpp"

namespace reachgrasp {

GraspQuality hull_quality(const ConvexHull& hull, double tolerance) {
  return hull_quality(hull.full_dimensional(), hull.origin_depth(), hull.message(), tolerance);
}

GraspQuality evaluate_wrench_quality(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double tolerance) {
  return hull_quality(ConvexHull(wrenches), tolerance);
}

}  // namespace reachgrasp
