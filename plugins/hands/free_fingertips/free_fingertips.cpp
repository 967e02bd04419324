// A hand of free fingertips (issue 14): `fingers` points, each anywhere in an axis-aligned
// box of half-edge `reach` around its anchor (object frame), with no bodies and no normals.
// Its variables are the fingertips, q = (x_0, y_0, z_0, x_1, ...), bounded by the boxes;
// its closed form puts each fingertip at the point of its box nearest its contact, so R is
// the summed distance from the contacts to the boxes. With reach = inf (the default) every
// grasp is reachable: a run is then the FC test and the ICRS of its start alone (ICR-only
// studies, and more fingers than the other hands have); with finite boxes the walk must
// bring each contact into its finger's box. In the plane z stays at the contacts' 0.
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::OptionProblem;

class FreeFingertips final : public reachgrasp::Hand {
 public:
  FreeFingertips() {
    options_
        .add<std::size_t>("fingers", &fingers_, "number of fingertips (2..8)",
                          [](std::size_t n) -> std::optional<std::string> {
                            if (n >= 2 && n <= reachgrasp::kMaxFingers) return std::nullopt;
                            return "expected an integer in 2..8";
                          })
        .add<double>("reach", &reach_, "half-edge of each fingertip's box (object units, > 0; inf: anywhere)",
             [](double r) -> std::optional<std::string> {
               if (r > 0) return std::nullopt;
               return "expected a half-edge > 0, or inf";
             })
        .add<std::string>("anchors", &anchors_text_,
             "each box's centre, 'x y z' per finger separated by ',' (object frame); empty: all at the origin");
  }

  std::optional<OptionProblem> validate() const override {
    if (auto problem = Hand::validate()) return problem;
    if (anchors_text_.empty()) return std::nullopt;
    std::size_t count = 0;
    std::istringstream fingers(anchors_text_);
    for (std::string one; std::getline(fingers, one, ',');) {
      std::istringstream numbers(one);
      double x, y, z;
      std::string rest;
      if (!(numbers >> x >> y >> z) || (numbers >> rest) || !std::isfinite(x + y + z))
        return OptionProblem{"anchors", "anchor " + std::to_string(count) + " '" + one + "': expected three finite numbers 'x y z'"};
      ++count;
    }
    if (count != fingers_)
      return OptionProblem{"anchors", std::to_string(count) + " anchors for " + std::to_string(fingers_) +
                                          " fingers: expected one per finger"};
    return std::nullopt;
  }

  std::optional<OptionProblem> configure(const reachgrasp::PluginContext&) override {
    anchors_ = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(fingers_));
    std::istringstream fingers(anchors_text_);
    Eigen::Index i = 0;
    for (std::string one; std::getline(fingers, one, ','); ++i) {
      std::istringstream numbers(one);
      numbers >> anchors_(0, i) >> anchors_(1, i) >> anchors_(2, i);
    }
    return std::nullopt;
  }

  std::size_t do_finger_count() const override { return fingers_; }
  std::vector<std::string> do_finger_names() const override {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < fingers_; ++i) names.push_back("tip" + std::to_string(i));
    return names;
  }
  // Boxes at one centre (or unbounded ones) are alike: one assignment; else every one.
  std::vector<std::vector<std::size_t>> do_distinct_assignments() const override {
    if (!alike()) return Hand::do_distinct_assignments();
    std::vector<std::size_t> identity(fingers_);
    std::iota(identity.begin(), identity.end(), std::size_t{0});
    return {identity};
  }
  std::size_t do_variable_count() const override { return 3 * fingers_; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    const Eigen::Map<const Eigen::VectorXd> centres(anchors().data(), static_cast<Eigen::Index>(3 * fingers_));
    lower = centres.array() - reach_;
    upper = centres.array() + reach_;
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const reachgrasp::ContactTargets& targets) const override {
    return {closed_form_ik(targets)};
  }
  void do_forward_kinematics(const Eigen::VectorXd& q, reachgrasp::FingertipKinematics& out,
                             bool with_jacobian) const override {
    const auto n = static_cast<Eigen::Index>(fingers_);
    out.positions = Eigen::Map<const Eigen::Matrix3Xd>(q.data(), 3, n);
    if (with_jacobian) out.position_jacobian.setIdentity(3 * n, 3 * n);
  }
  bool do_has_closed_form() const override { return true; }
  Eigen::VectorXd do_closed_form_ik(const reachgrasp::ContactTargets& targets) const override {
    Eigen::VectorXd lower, upper;
    do_variable_bounds(lower, upper);
    const Eigen::Map<const Eigen::VectorXd> contacts(targets.points.data(), 3 * targets.points.cols());
    return contacts.cwiseMax(lower).cwiseMin(upper);
  }
  reachgrasp::HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    reachgrasp::HandConfiguration hand;
    hand.joints.assign(q.data(), q.data() + q.size());
    for (std::size_t i = 0; i < fingers_; ++i) {
      for (const char* axis : {"_x", "_y", "_z"}) hand.joint_names.push_back("tip" + std::to_string(i) + axis);
      hand.fingertips.emplace_back(q.segment<3>(static_cast<Eigen::Index>(3 * i)));
    }
    hand.extras = {{"reach", {reach_}}};
    return hand;
  }

 private:
  // The anchors (configure()'s), or the origin for a hand made without configure().
  const Eigen::Matrix3Xd& anchors() const {
    if (anchors_.cols() != static_cast<Eigen::Index>(fingers_)) anchors_ = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(fingers_));
    return anchors_;
  }
  bool alike() const {
    const Eigen::Matrix3Xd& a = anchors();
    return !std::isfinite(reach_) || (a.colwise() - a.col(0)).isZero(0.0);
  }

  std::size_t fingers_ = 3;
  double reach_ = std::numeric_limits<double>::infinity();
  std::string anchors_text_;
  mutable Eigen::Matrix3Xd anchors_;
};

}  // namespace

REACHGRASP_PLUGIN(hand, free_fingertips,
                  "free fingertips, each in a box around its anchor (every grasp reachable with reach = inf)",
                  FreeFingertips)
