// A test hand that breaks the kinematics contract: two free fingertips whose position
// Jacobian has one row too few (5 x 6 instead of 6 x 6), while positions and everything
// else are right. A solver must not take its starting postures for an answer: the run
// ends with a status naming the hand, never "found" or exit 0.
#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class WrongJacobian final : public reachgrasp::Hand {
 protected:
  std::size_t do_finger_count() const override { return 2; }
  std::vector<std::string> do_finger_names() const override { return {"tip0", "tip1"}; }
  std::size_t do_variable_count() const override { return 6; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    lower = Eigen::VectorXd::Constant(6, -100.0);
    upper = Eigen::VectorXd::Constant(6, 100.0);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets&) const override {
    return {Eigen::VectorXd::Zero(6)};
  }
  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                             bool with_jacobian) const override {
    out.positions = Eigen::Map<const Eigen::Matrix3Xd>(q.data(), 3, 2);
    if (with_jacobian) out.position_jacobian = Eigen::MatrixXd::Identity(5, 6);
  }
  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    reachgrasp::HandConfiguration hand;
    hand.joint_names = {"x0", "y0", "z0", "x1", "y1", "z1"};
    hand.joints.assign(q.data(), q.data() + q.size());
    for (Eigen::Index i = 0; i < 2; ++i) hand.fingertips.emplace_back(q.segment<3>(3 * i));
    return hand;
  }
};

}  // namespace

REACHGRASP_PLUGIN(hand, wrong_jacobian, "test hand whose position Jacobian has one row too few", WrongJacobian)
