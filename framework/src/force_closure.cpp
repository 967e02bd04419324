#include "reachgrasp/force_closure.hpp"

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/planar_hull.hpp"

namespace reachgrasp {

const char* to_string(FcStatus status) {
  switch (status) {
    case FcStatus::force_closure: return "force_closure";
    case FcStatus::not_force_closure: return "not_force_closure";
    case FcStatus::degenerate: return "degenerate";
  }
  return "unknown";
}

namespace {

template <class Hull>
GraspQuality quality_of(const Hull& hull, double tolerance) {
  GraspQuality quality;
  quality.epsilon = hull.origin_depth();
  if (!hull.full_dimensional()) {
    quality.status = FcStatus::degenerate;
    quality.message = hull.message();
  } else {
    quality.status = quality.epsilon > tolerance ? FcStatus::force_closure : FcStatus::not_force_closure;
  }
  return quality;
}

}  // namespace

GraspQuality hull_quality(const ConvexHull& hull, double tolerance) { return quality_of(hull, tolerance); }

GraspQuality hull_quality(const PlanarHull& hull, double tolerance) { return quality_of(hull, tolerance); }

GraspQuality evaluate_wrench_quality(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double tolerance) {
  return hull_quality(ConvexHull(wrenches), tolerance);
}

GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp, double tolerance) {
  GraspWrenches w;
  wrenches.grasp_wrenches(grasp, w);
  return hull_quality(PlanarHull(w), tolerance);
}

}  // namespace reachgrasp
