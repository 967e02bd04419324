// Example out-of-tree hand plugin: a parallel-jaw gripper in the object plane.
//
// The two jaws (fingertips) move symmetrically about a centre point c, which is free
// in the plane, along a closing direction at angle θ:
//
//   u  = (cos θ, sin θ)
//   q1 = c − (w/2) u      ("left_jaw")
//   q2 = c + (w/2) u      ("right_jaw")
//
// Variables q = (cx, cy, θ, w) with cx, cy, θ free and 0 <= w <= max_width.
//
// Closed form: the best configuration for contacts p1, p2 puts c at their midpoint and
// closes along p1 → p2 with w = min(‖p2 − p1‖, max_width). Each jaw then misses its
// contact by max(0, ‖p2 − p1‖ − max_width) / 2, so R = max(0, ‖p2 − p1‖ − max_width).
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class ParallelJawHand final : public reachgrasp::Hand {
 public:
  // [hand] max_width = ... in an experiment file: declared once, with what it accepts.
  ParallelJawHand() {
    options_.add("max_width", &max_width_, "widest jaw opening, distance between the two jaws (object units, > 0)",
                 reachgrasp::above(0.0));
  }

  std::size_t do_finger_count() const override { return 2; }
  std::vector<std::string> do_finger_names() const override { return {"left_jaw", "right_jaw"}; }
  // Swapping the jaws is θ → θ + π: the cost is the same, one assignment is enough.
  std::vector<std::vector<std::size_t>> do_distinct_assignments() const override { return {{0, 1}}; }

  std::size_t do_variable_count() const override { return 4; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    const double inf = std::numeric_limits<double>::infinity();
    lower = Eigen::Vector4d(-inf, -inf, -inf, 0.0);
    upper = Eigen::Vector4d(inf, inf, inf, max_width_);
  }

  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    // Centred between the contacts, closing along p1 → p2, half open; and the same
    // turned a quarter, for solvers that get stuck on an aligned start.
    const Eigen::Vector3d mid = 0.5 * (targets.points.col(0) + targets.points.col(1));
    const Eigen::Vector3d d = targets.points.col(1) - targets.points.col(0);
    const double theta = d.head<2>().norm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
    return {Eigen::Vector4d(mid.x(), mid.y(), theta, 0.5 * max_width_),
            Eigen::Vector4d(mid.x(), mid.y(), theta + 0.5 * std::numbers::pi, 0.5 * max_width_)};
  }

  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                          bool with_jacobian) const override {
    const double c = std::cos(q[2]), s = std::sin(q[2]), half = 0.5 * q[3];
    out.positions.resize(3, 2);
    out.positions.col(0) << q[0] - half * c, q[1] - half * s, 0.0;
    out.positions.col(1) << q[0] + half * c, q[1] + half * s, 0.0;
    if (!with_jacobian) return;
    // Rows 0..2: jaw 1 (x, y, z); rows 3..5: jaw 2. Columns: cx, cy, θ, w.
    Eigen::MatrixXd& J = out.position_jacobian;
    J.setZero(6, 4);
    J(0, 0) = J(1, 1) = 1.0;  // d q1 / d c
    J(3, 0) = J(4, 1) = 1.0;  // d q2 / d c
    J(0, 2) = half * s;       // d q1 / d θ = −(w/2) (−sin θ, cos θ)
    J(1, 2) = -half * c;
    J(3, 2) = -half * s;      // d q2 / d θ = (w/2) (−sin θ, cos θ)
    J(4, 2) = half * c;
    J(0, 3) = -0.5 * c;       // d q1 / d w = −u / 2
    J(1, 3) = -0.5 * s;
    J(3, 3) = 0.5 * c;        // d q2 / d w = u / 2
    J(4, 3) = 0.5 * s;
  }

  bool do_has_closed_form() const override { return true; }
  Eigen::VectorXd do_closed_form_ik(const reachgrasp::ContactTargets& targets) const override {
    const Eigen::Vector3d mid = 0.5 * (targets.points.col(0) + targets.points.col(1));
    const Eigen::Vector3d d = targets.points.col(1) - targets.points.col(0);
    const double distance = d.head<2>().norm();
    return Eigen::Vector4d(mid.x(), mid.y(), distance > 0.0 ? std::atan2(d.y(), d.x()) : 0.0,
                           std::min(distance, max_width_));
  }

  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    reachgrasp::HandConfiguration hand;
    hand.joint_names = {"centre_x", "centre_y", "closing_angle_rad", "width"};
    hand.joints.assign(q.data(), q.data() + q.size());
    reachgrasp::FingertipKinematics tips;
    forward_kinematics(q, tips, false);
    for (Eigen::Index i = 0; i < 2; ++i) hand.fingertips.emplace_back(tips.positions.col(i));
    hand.extras = {{"max_width", {max_width_}}, {"centre", {q[0], q[1]}}};
    // Drawing: the rail the jaws slide on (its full max_width span) and a short pad
    // across the rail at each jaw.
    const Eigen::Vector3d centre(q[0], q[1], 0.0);
    const Eigen::Vector3d u(std::cos(q[2]), std::sin(q[2]), 0.0);
    const Eigen::Vector3d across = 0.1 * max_width_ * Eigen::Vector3d(-u.y(), u.x(), 0.0);
    hand.links = {{centre - 0.5 * max_width_ * u, centre + 0.5 * max_width_ * u},
                  {hand.fingertips[0] - across, hand.fingertips[0] + across},
                  {hand.fingertips[1] - across, hand.fingertips[1] + across}};
    return hand;
  }

 private:
  double max_width_ = 8.0;
};

}  // namespace

REACHGRASP_PLUGIN(hand, parallel_jaw,
                  "parallel-jaw gripper: two jaws symmetric about a free centre, at most max_width apart "
                  "(out-of-tree example)",
                  ParallelJawHand)
