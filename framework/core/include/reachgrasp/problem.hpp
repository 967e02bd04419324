#pragma once
// One grasp problem's immutable data (DESIGN §1.1, §1.2, §1.5).

#include "reachgrasp/object.hpp"
#include "reachgrasp/prism.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

// An object's contact candidates, their primitive wrenches for one friction coefficient,
// and the object as a solid (the prism of `thickness` over its contour): built once, at
// load, and shared read-only by the search, the check of a grasp and the outputs.
// Neither copied nor moved (the wrenches refer to the object); hold it by pointer.
class GraspProblem {
 public:
  // friction: Coulomb μ, finite and >= 0; thickness: > 0 (std::invalid_argument else).
  GraspProblem(Object object, double friction, double thickness)
      : object_(std::move(object)), wrenches_(object_, friction), solid_(object_.points(), thickness) {}
  GraspProblem(const GraspProblem&) = delete;
  GraspProblem& operator=(const GraspProblem&) = delete;

  const Object& object() const { return object_; }
  double friction() const { return wrenches_.friction(); }
  const WrenchModel& wrenches() const { return wrenches_; }
  const Prism& solid() const { return solid_; }

 private:
  Object object_;
  WrenchModel wrenches_;
  Prism solid_;
};

}  // namespace reachgrasp
