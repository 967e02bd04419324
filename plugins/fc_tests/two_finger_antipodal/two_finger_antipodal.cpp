// Nguyen's closed form for two planar frictional contacts (Nguyen 1988): the grasp is
// FC iff the line joining the contacts lies strictly inside both friction cones, of
// half-angle atan μ about the inward normals: the fingers squeeze along it, or spread
// apart along it (in a notch of a non-convex object). It reads the contacts (points,
// normals, μ) that the framework passes beside the wrenches. Wrenches whose hull is flat
// (frictionless or coincident contacts, two contacts with one normal) are `degenerate`,
// as for the hull test. Margin: the smaller of the two angular slacks
// (half-angle − angle), in radians, of whichever way (squeezing or spreading) has more.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::FcResult;
using reachgrasp::FcStatus;

class TwoFingerAntipodalTest final : public reachgrasp::ForceClosureTest {
 public:
  reachgrasp::Capability supports(std::size_t finger_count, std::size_t wrenches_per_contact,
                                  std::size_t dimension) const override {
    if (finger_count == 2 && wrenches_per_contact == 2 && dimension == 3) return reachgrasp::Capability::yes();
    return reachgrasp::Capability::no("Nguyen's closed form decides two planar frictional contacts only (got " +
                                      std::to_string(finger_count) + " contacts with " +
                                      std::to_string(wrenches_per_contact) + " wrenches in R^" +
                                      std::to_string(dimension) + ")");
  }
  std::string capabilities() const override { return "2 planar contacts only (2 wrenches each in R^3)"; }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const reachgrasp::GraspContacts* contacts) const override {
    if (!contacts) return {FcStatus::degenerate, 0.0, "needs the contacts, not a bare wrench set"};
    Eigen::Matrix<double, 4, 4> affine;  // supported: 2 contacts, 2 wrenches each, in R^3
    affine << wrenches, Eigen::RowVector4d::Ones();
    if (Eigen::FullPivLU<Eigen::Matrix4d>(affine).setThreshold(1e-9).rank() < 4)
      return {FcStatus::degenerate, 0.0, "the wrenches lie on a plane: their hull is flat"};
    if (contacts->friction == 0) return {FcStatus::degenerate, 0.0, "a frictionless contact"};
    const double half_angle = std::atan(std::min(contacts->friction, reachgrasp::WrenchModel::kMaxFriction));
    const Eigen::Vector2d d = (contacts->points.col(1) - contacts->points.col(0)).head<2>();
    if (d.norm() < 1e-12 * contacts->torque_scale) return {FcStatus::not_force_closure, -half_angle, "coincident contacts"};
    const auto angle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    };
    // Squeezing (d in the first cone, −d in the second) or spreading (the other way
    // round, as two fingers in a notch pushing its sides apart).
    const Eigen::Vector2d n0 = contacts->normals.col(0).head<2>(), n1 = contacts->normals.col(1).head<2>();
    const double margin = std::max(std::min(half_angle - angle(d, n0), half_angle - angle(-d, n1)),
                                   std::min(half_angle - angle(-d, n0), half_angle - angle(d, n1)));
    return {margin > 0.0 ? FcStatus::force_closure : FcStatus::not_force_closure, margin, {}};
  }
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, two_finger_antipodal,
                  "Nguyen's closed form: the line between the contacts inside both friction cones (2 planar contacts)",
                  TwoFingerAntipodalTest)
