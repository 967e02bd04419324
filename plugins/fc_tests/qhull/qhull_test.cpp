// Force closure by the convex hull of the primitive wrenches (qhull, DESIGN §1.3):
// FC iff the hull is full-dimensional and every facet has offset b < −tolerance.
// Its margin is the Ferrari–Canny ε = min(−b).
#include <cmath>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class QhullForceClosureTest final : public reachgrasp::ForceClosureTest {
 public:
  QhullForceClosureTest() {
    options_.add("tolerance", &tolerance_, "smallest ε that counts as force closure (wrench units, >= 0)",
                 reachgrasp::at_least(0.0));
  }
  std::string capabilities() const override {
    return "any number of contacts, any wrench space (qhull); in R^6 milliseconds a call (4.5 ms for 4 contacts x 8 "
           "cone edges, fc_benchmark)";
  }

 protected:
  reachgrasp::FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                                   const reachgrasp::GraspContacts*) const override {
    const reachgrasp::GraspQuality quality = reachgrasp::evaluate_wrench_quality(wrenches, tolerance_);
    return {quality.status, quality.epsilon, quality.message};
  }

 private:
  double tolerance_ = 1e-9;
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, qhull, "origin strictly inside the qhull convex hull of the primitive wrenches; margin = Ferrari-Canny epsilon",
                  QhullForceClosureTest)
