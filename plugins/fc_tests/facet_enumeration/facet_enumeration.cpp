// Force closure of planar grasps by enumerating the supporting planes of the wrench set:
// every plane through three of the m wrenches that has all the others on one side bounds
// the convex hull, and the origin is strictly inside iff it is strictly inside all of
// them. ε (the margin) is the smallest distance from the origin to those planes, as for
// the hull test. O(m⁴) with no allocation: for the few wrenches of a planar grasp
// (m = 2n <= 16) it is an order of magnitude faster than building a hull.
// A set whose points all lie on one plane is `degenerate`.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <boost/program_options/options_description.hpp>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::FcResult;
using reachgrasp::FcStatus;

constexpr std::size_t kMaxWrenches = 16;

class FacetEnumerationTest final : public reachgrasp::ForceClosureTest {
 public:
  void declare_options(boost::program_options::options_description& options) override {
    options.add_options()("tolerance", reachgrasp::option(&tolerance_),
                          "smallest ε that counts as force closure (wrench units, >= 0)");
  }
  std::optional<reachgrasp::OptionProblem> validate() const override {
    if (!(std::isfinite(tolerance_) && tolerance_ >= 0.0))
      return reachgrasp::OptionProblem{"tolerance", "expected a finite number >= 0"};
    return std::nullopt;
  }
  reachgrasp::Capability supports(std::size_t fingers, std::size_t per_contact, std::size_t dimension) const override {
    if (dimension == 3 && fingers * per_contact <= kMaxWrenches) return reachgrasp::Capability::yes();
    return reachgrasp::Capability::no("planar grasps (wrenches in R^3) of at most 16 primitive wrenches only");
  }
  std::string capabilities() const override { return "planar grasps of at most 16 primitive wrenches (8 fingers)"; }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t per_contact) const override {
    const Eigen::Index m = wrenches.cols();
    const reachgrasp::Capability capability =
        supports(static_cast<std::size_t>(m) / per_contact, per_contact, static_cast<std::size_t>(wrenches.rows()));
    if (!capability.supported) return {FcStatus::degenerate, 0.0, capability.reason};
    constexpr double kFlat = 1e-12;  // wrench units: points this close to a plane lie on it
    const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxWrenches> w = wrenches;
    double depth = std::numeric_limits<double>::infinity();
    bool bounded = false;
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = i + 1; j < m; ++j)
        for (Eigen::Index k = j + 1; k < m; ++k) {
          const Eigen::Vector3d a = w.col(i);
          Eigen::Vector3d normal = (w.col(j) - a).cross(w.col(k) - a);
          const double length = normal.norm();
          if (length < 1e-12) continue;  // the three are (nearly) collinear
          normal /= length;
          double low = 0.0, high = 0.0;
          for (Eigen::Index l = 0; l < m; ++l) {
            const double side = normal.dot(w.col(l) - a);
            low = std::min(low, side);
            high = std::max(high, side);
          }
          if (low < -kFlat && high > kFlat) continue;  // not a supporting plane
          if (high - low <= kFlat) return {FcStatus::degenerate, -std::numeric_limits<double>::infinity(),
                                           "the wrenches lie on a plane: their hull is flat"};
          bounded = true;
          const double offset = normal.dot(a);
          depth = std::min(depth, high > kFlat ? -offset : offset);  // outward normal's offset
        }
    if (!bounded)
      return {FcStatus::degenerate, -std::numeric_limits<double>::infinity(), "the wrenches lie on a line"};
    return {depth > tolerance_ ? FcStatus::force_closure : FcStatus::not_force_closure, depth, {}};
  }

 private:
  double tolerance_ = 1e-9;
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, facet_enumeration,
                  "origin strictly inside every supporting plane of the wrenches (planar, exact, fast); margin = ε",
                  FacetEnumerationTest)
