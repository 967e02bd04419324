#include "reachgrasp/force_closure.hpp"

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

GraspQuality hull_quality(bool full_dimensional, double origin_depth, const std::string& message, double tolerance) {
  GraspQuality quality;
  quality.epsilon = origin_depth;
  if (!full_dimensional) {
    quality.status = FcStatus::degenerate;
    quality.message = message;
  } else {
    quality.status = quality.epsilon > tolerance ? FcStatus::force_closure : FcStatus::not_force_closure;
  }
  return quality;
}

GraspQuality hull_quality(const PlanarHull& hull, double tolerance) {
  return hull_quality(hull.full_dimensional(), hull.origin_depth(), hull.message(), tolerance);
}

GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp, double tolerance) {
  GraspWrenches w;
  wrenches.grasp_wrenches(grasp, w);
  return hull_quality(PlanarHull(w), tolerance);
}

}  // namespace reachgrasp
