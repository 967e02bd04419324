// A test hand: `fingers` fingertips, each free in the object plane (variables x_i, y_i,
// unbounded), with the exact closed form q_i = p_i. Every FC grasp is reachable. It exists
// to run the framework with more than two fingers before a real multi-finger hand does.
#include <limits>
#include <numeric>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class FreeFingertips final : public reachgrasp::Hand {
 public:
  FreeFingertips() {
    options_.add<std::size_t>("fingers", &fingers_, "number of fingertips (2..8)", [](std::size_t n) -> std::optional<std::string> {
      if (n >= 2 && n <= reachgrasp::kMaxFingers) return std::nullopt;
      return "expected an integer in 2..8";
    });
  }
  std::size_t do_finger_count() const override { return fingers_; }
  std::vector<std::string> do_finger_names() const override {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < fingers_; ++i) names.push_back("tip" + std::to_string(i));
    return names;
  }
  std::vector<std::vector<std::size_t>> do_distinct_assignments() const override {
    std::vector<std::size_t> identity(fingers_);
    std::iota(identity.begin(), identity.end(), std::size_t{0});
    return {identity};  // all fingertips are alike
  }
  std::size_t do_variable_count() const override { return 2 * fingers_; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    lower.setConstant(static_cast<Eigen::Index>(2 * fingers_), -std::numeric_limits<double>::infinity());
    upper.setConstant(static_cast<Eigen::Index>(2 * fingers_), std::numeric_limits<double>::infinity());
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    return {closed_form_ik(targets)};
  }
  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out, bool with_jacobian) const override {
    const auto n = static_cast<Eigen::Index>(fingers_);
    out.positions.resize(3, n);
    for (Eigen::Index i = 0; i < n; ++i) out.positions.col(i) << q[2 * i], q[2 * i + 1], 0.0;
    if (!with_jacobian) return;
    out.position_jacobian.setZero(3 * n, 2 * n);
    for (Eigen::Index i = 0; i < n; ++i) out.position_jacobian(3 * i, 2 * i) = out.position_jacobian(3 * i + 1, 2 * i + 1) = 1.0;
  }
  bool do_has_closed_form() const override { return true; }
  Eigen::VectorXd do_closed_form_ik(const reachgrasp::ContactTargets& targets) const override {
    Eigen::VectorXd q(2 * targets.points.cols());
    for (Eigen::Index i = 0; i < targets.points.cols(); ++i) q.segment<2>(2 * i) = targets.points.col(i).head<2>();
    return q;
  }
  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    reachgrasp::HandConfiguration hand;
    hand.joints.assign(q.data(), q.data() + q.size());
    for (std::size_t i = 0; i < fingers_; ++i) {
      hand.joint_names.push_back("tip" + std::to_string(i) + "_x");
      hand.joint_names.push_back("tip" + std::to_string(i) + "_y");
      hand.fingertips.emplace_back(q[static_cast<Eigen::Index>(2 * i)], q[static_cast<Eigen::Index>(2 * i + 1)], 0.0);
    }
    return hand;
  }

 private:
  std::size_t fingers_ = 3;
};

}  // namespace

REACHGRASP_PLUGIN(hand, free_fingertips, "test hand: free fingertips in the plane, every grasp reachable", FreeFingertips)
