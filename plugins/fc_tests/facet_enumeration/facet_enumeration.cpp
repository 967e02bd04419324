// Force closure of planar grasps by enumerating the supporting planes of the wrench set
// (the framework's PlanarHull): every plane through three of the m wrenches that has all
// the others on one side bounds the convex hull, and the origin is strictly inside iff it
// is strictly inside all of them. ε (the margin) is the smallest distance from the origin
// to those planes, as for the hull test. O(m⁴) with no allocation: for the few wrenches
// of a planar grasp (m = 2n <= 16) it is an order of magnitude faster than building a
// hull. A set whose points all lie on one plane is `degenerate`.
#include <cmath>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/planar_hull.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::FcResult;
using reachgrasp::FcStatus;

constexpr std::size_t kMaxWrenches = reachgrasp::PlanarHull::kMaxPoints;

class FacetEnumerationTest final : public reachgrasp::ForceClosureTest {
 public:
  FacetEnumerationTest() {
    options_.add("tolerance", &tolerance_, "smallest ε that counts as force closure (wrench units, >= 0)",
                 reachgrasp::at_least(0.0));
  }
  reachgrasp::Capability supports(std::size_t fingers, std::size_t per_contact, std::size_t dimension) const override {
    if (dimension == 3 && fingers * per_contact <= kMaxWrenches) return reachgrasp::Capability::yes();
    return reachgrasp::Capability::no("planar grasps (wrenches in R^3) of at most 16 primitive wrenches only");
  }
  std::string capabilities() const override { return "planar grasps of at most 16 primitive wrenches (8 fingers)"; }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const reachgrasp::GraspContacts*) const override {
    const reachgrasp::PlanarHull::Points w = wrenches;  // supported: at most 16, fixed capacity, no allocation
    const reachgrasp::GraspQuality quality = reachgrasp::hull_quality(reachgrasp::PlanarHull(w), tolerance_);
    return {quality.status, quality.epsilon, quality.message};
  }

 private:
  double tolerance_ = 1e-9;
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, facet_enumeration,
                  "origin strictly inside every supporting plane of the wrenches (planar, exact, fast); margin = ε",
                  FacetEnumerationTest)
