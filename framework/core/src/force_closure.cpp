#include "reachgrasp/force_closure.hpp"

#include <Eigen/Geometry>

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

bool certainly_not_force_closure(const GraspWrenches& w) {
  const Eigen::Index n = w.cols();
  // A line through the origin with every force on one closed side: the force normal to
  // it, away from them, is resisted by none. It can be turned onto one of the forces.
  for (Eigen::Index i = 0; i < n; ++i) {
    bool left = false, right = false;
    for (Eigen::Index j = 0; j < n && !(left && right); ++j) {
      const double side = w(0, i) * w(1, j) - w(1, i) * w(0, j);
      left = left || side > 0.0;
      right = right || side < 0.0;
    }
    if (!(left && right)) return true;
  }
  // Wrenches within rounding of such a plane count as on it: the origin is then at most
  // 1e-12 of the wrenches' size deep in the hull, far below any FC tolerance.
  const double scale = w.colwise().norm().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector3d normal = w.col(i).cross(w.col(j));
      const double on = 1e-12 * scale * normal.norm();
      if (on == 0.0) continue;
      bool above = false, below = false;
      for (Eigen::Index k = 0; k < n && !(above && below); ++k) {
        const double side = normal.dot(w.col(k));
        above = above || side > on;
        below = below || side < -on;
      }
      if (!(above && below)) return true;
    }
  return false;
}

GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp, double tolerance) {
  GraspWrenches w;
  wrenches.grasp_wrenches(grasp, w);
  return hull_quality(PlanarHull(w), tolerance);
}

}  // namespace reachgrasp
