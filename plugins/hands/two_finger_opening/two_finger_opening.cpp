// The paper's two-finger hand (§4.1): fingertips q1 (thumb) and q2 (index) anywhere in
// the object plane with ‖q1 − q2‖ <= max_opening.
//
// Kinematic model: q = (x, y, r, θ), q1 = (x, y), q2 = q1 + r (cos θ, sin θ), with
// 0 <= r <= max_opening and x, y, θ free. Closed form (paper): q1 = p1, q2 the point of
// the disc around p1 closest to p2, so R = max(0, ‖p2 − p1‖ − max_opening).
#include <cmath>
#include <limits>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class TwoFingerOpeningHand final : public reachgrasp::Hand {
 public:
  TwoFingerOpeningHand() {
    options_.add("max_opening", &max_opening_, "L, largest distance between the two fingertips (object units, > 0)",
                 reachgrasp::above(0.0));
  }

  std::size_t do_finger_count() const override { return 2; }
  std::vector<std::string> do_finger_names() const override { return {"thumb", "index"}; }
  // R is the same under swapping the fingers: one assignment is enough.
  std::vector<std::vector<std::size_t>> do_distinct_assignments() const override { return {{0, 1}}; }

  std::size_t do_variable_count() const override { return 4; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    const double inf = std::numeric_limits<double>::infinity();
    lower = Eigen::Vector4d(-inf, -inf, 0.0, -inf);
    upper = Eigen::Vector4d(inf, inf, max_opening_, inf);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    // Thumb on its contact, fingers half open towards the other contact.
    const Eigen::Vector3d d = targets.points.col(1) - targets.points.col(0);
    return {Eigen::Vector4d(targets.points(0, 0), targets.points(1, 0), 0.5 * max_opening_, std::atan2(d.y(), d.x()))};
  }

  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                          bool with_jacobian) const override {
    const double c = std::cos(q[3]), s = std::sin(q[3]);
    out.positions.resize(3, 2);
    out.positions.col(0) << q[0], q[1], 0.0;
    out.positions.col(1) << q[0] + q[2] * c, q[1] + q[2] * s, 0.0;
    if (!with_jacobian) return;
    out.position_jacobian.setZero(6, 4);
    out.position_jacobian(0, 0) = out.position_jacobian(1, 1) = 1.0;
    out.position_jacobian(3, 0) = out.position_jacobian(4, 1) = 1.0;
    out.position_jacobian(3, 2) = c;
    out.position_jacobian(4, 2) = s;
    out.position_jacobian(3, 3) = -q[2] * s;
    out.position_jacobian(4, 3) = q[2] * c;
  }

  bool do_has_closed_form() const override { return true; }
  Eigen::VectorXd do_closed_form_ik(const reachgrasp::ContactTargets& targets) const override {
    const Eigen::Vector3d d = targets.points.col(1) - targets.points.col(0);
    const double distance = d.head<2>().norm();
    return Eigen::Vector4d(targets.points(0, 0), targets.points(1, 0), std::min(distance, max_opening_),
                           distance > 0.0 ? std::atan2(d.y(), d.x()) : 0.0);
  }

  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    reachgrasp::HandConfiguration hand;
    hand.joint_names = {"thumb_x", "thumb_y", "opening", "opening_angle_rad"};
    hand.joints.assign(q.data(), q.data() + q.size());
    reachgrasp::FingertipKinematics tips;
    forward_kinematics(q, tips, false);
    for (Eigen::Index i = 0; i < 2; ++i) hand.fingertips.emplace_back(tips.positions.col(i));
    hand.extras = {{"max_opening", {max_opening_}}};
    hand.links = {hand.fingertips};
    return hand;
  }

 private:
  double max_opening_ = 6.1;
};

}  // namespace

REACHGRASP_PLUGIN(hand, two_finger_opening,
                  "two fingertips in the object plane at most max_opening apart (paper §4.1)",
                  TwoFingerOpeningHand)
