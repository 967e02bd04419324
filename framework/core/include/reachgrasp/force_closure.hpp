#pragma once
// Force closure and the Ferrari–Canny quality of a planar grasp (DESIGN §1.3).

#include <string>

#include <Eigen/Core>

#include "reachgrasp/grasp.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

enum class FcStatus {
  force_closure,      // the origin is strictly inside the hull of the primitive wrenches
  not_force_closure,  // the hull is full-dimensional but the origin is not strictly inside
  degenerate,         // the wrenches do not span wrench space (flat hull): not FC
};
const char* to_string(FcStatus status);

struct GraspQuality {
  FcStatus status = FcStatus::degenerate;
  // Ferrari–Canny ε: radius of the largest origin-centred ball inside the hull of the
  // primitive wrenches (wrench units of WrenchModel). Signed: <= tolerance when not FC;
  // -infinity when degenerate.
  double epsilon = 0.0;
  std::string message;  // why, when degenerate
};

class PlanarHull;

// FC and ε of a wrench set from its convex hull (DESIGN §1.3): degenerate when the hull
// is not full-dimensional (message: why), else FC iff ε = origin_depth > tolerance.
GraspQuality hull_quality(bool full_dimensional, double origin_depth, const std::string& message,
                          double tolerance = 1e-9);
GraspQuality hull_quality(const PlanarHull& hull, double tolerance = 1e-9);

// Whether a line or a plane through the origin leaves every planar wrench on one closed
// side, which proves the grasp is not FC (the origin is not interior to their hull),
// without a hull: the force parts against the lines along the forces, then the wrenches
// against the planes through pairs of them (the normals of the separating planes form a
// cone whose edges are orthogonal to two wrenches). O(n³) for n wrenches, tens of
// nanoseconds for a few. True only when the origin is outside the hull, on its boundary
// or within 1e-12 of the wrenches' size of it (not FC at hull_quality's tolerance); false leaves
// the verdict to the hull, and for full-dimensional wrenches means the origin is not
// outside the hull by more than rounding.
bool certainly_not_force_closure(const GraspWrenches& w);

// FC and ε of the primitive wrenches of a grasp, by their PlanarHull.
GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp,
                                    double tolerance = 1e-9);

}  // namespace reachgrasp
