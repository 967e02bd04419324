// Nguyen's closed form for two planar frictional contacts (Nguyen 1988): the grasp is
// FC iff the segment joining the contacts lies strictly inside both friction cones.
//
// The plugin sees only the primitive wrenches (f±, τ/ρ) of each contact, so it recovers
// what it needs from them: the cone axis and half-angle from the two edge forces, and
// the contact point (scaled by 1/ρ, which leaves the segment's direction unchanged) as
// the intersection of the two edges' lines of action, p × f± = τ±/ρ. Wrenches whose hull
// is flat (frictionless or coincident contacts, two contacts with one normal) are
// `degenerate`, as for the hull test. Margin: the smaller of the two angular slacks (half-angle − angle), in radians.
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
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t) const override {
    Eigen::Matrix<double, 4, 4> affine;  // supported: 2 contacts, 2 wrenches each, in R^3
    affine << wrenches, Eigen::RowVector4d::Ones();
    if (Eigen::FullPivLU<Eigen::Matrix4d>(affine).setThreshold(1e-9).rank() < 4)
      return {FcStatus::degenerate, 0.0, "the wrenches lie on a plane: their hull is flat"};
    Eigen::Vector2d point[2], axis[2];
    double half_angle[2];
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d f_plus = wrenches.block<2, 1>(0, 2 * c), f_minus = wrenches.block<2, 1>(0, 2 * c + 1);
      // p_x f_y − p_y f_x = τ for both edges.
      Eigen::Matrix2d lines;
      lines << f_plus.y(), -f_plus.x(), f_minus.y(), -f_minus.x();
      const Eigen::Vector2d torques(wrenches(2, 2 * c), wrenches(2, 2 * c + 1));
      if (std::abs(lines.determinant()) < 1e-12) return {FcStatus::degenerate, 0.0, "a frictionless contact"};
      point[c] = lines.inverse() * torques;
      axis[c] = (f_plus.normalized() + f_minus.normalized()).normalized();
      half_angle[c] = 0.5 * std::acos(std::clamp(f_plus.normalized().dot(f_minus.normalized()), -1.0, 1.0));
    }
    const Eigen::Vector2d d = point[1] - point[0];
    if (d.norm() < 1e-12) return {FcStatus::not_force_closure, -half_angle[0], "coincident contacts"};
    const auto angle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
    };
    const double margin = std::min(half_angle[0] - angle(d, axis[0]), half_angle[1] - angle(-d, axis[1]));
    return {margin > 0.0 ? FcStatus::force_closure : FcStatus::not_force_closure, margin, {}};
  }
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, two_finger_antipodal,
                  "Nguyen's closed form: the contact segment inside both friction cones (2 planar contacts)",
                  TwoFingerAntipodalTest)
