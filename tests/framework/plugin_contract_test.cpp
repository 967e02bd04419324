// The plugin interfaces' entry points against plugins that break their contract
// (issue 12, item 2): whatever a hook throws, or an output of the wrong size or not
// finite, becomes an error or a status naming the plugin and the entry point, never an
// exception that escapes the framework. One test per interface; the sampler's is in
// search_test.cpp (Search.ASamplerThatThrowsOrLeavesItsBoxEndsTheSearchWithPluginError).
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Fault { none, throws, wrong_size, nan };

// Two fingertips free in the plane (q = x0 y0 x1 y1), whose hook `entry` misbehaves.
class FaultyHand final : public Hand {
 public:
  FaultyHand(std::string entry, Fault fault) : entry_(std::move(entry)), fault_(fault) {}

 protected:
  std::size_t do_finger_count() const override { return at("finger_count") == Fault::wrong_size ? 9 : 2; }
  std::vector<std::string> do_finger_names() const override {
    if (at("finger_names") == Fault::wrong_size) return {"one"};
    return {"a", "b"};
  }
  std::vector<std::vector<std::size_t>> do_distinct_assignments() const override {
    if (at("distinct_assignments") == Fault::wrong_size) return {{0, 0}};
    return {{0, 1}};
  }
  std::size_t do_variable_count() const override { return at("variable_count") == Fault::wrong_size ? 0 : 4; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    const Fault f = at("variable_bounds");
    lower.setConstant(f == Fault::wrong_size ? 3 : 4, -10.0);
    upper.setConstant(4, f == Fault::nan ? kNaN : 10.0);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const ContactTargets&) const override {
    const Fault f = at("starting_postures");
    Eigen::VectorXd q = Eigen::VectorXd::Zero(f == Fault::wrong_size ? 3 : 4);
    if (f == Fault::nan) q[1] = kNaN;
    return {q};
  }
  void do_forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const override {
    const Fault f = at("forward_kinematics");
    out.positions.resize(3, f == Fault::wrong_size ? 1 : 2);
    for (Eigen::Index i = 0; i < out.positions.cols(); ++i) out.positions.col(i) << q[2 * i], q[2 * i + 1], 0.0;
    if (with_jacobian) {
      out.position_jacobian.setZero(6, 4);
      for (Eigen::Index i = 0; i < 2; ++i) out.position_jacobian(3 * i, 2 * i) = out.position_jacobian(3 * i + 1, 2 * i + 1) = 1.0;
    }
  }
  bool do_has_closed_form() const override {
    (void)at("has_closed_form");
    return true;
  }
  Eigen::VectorXd do_closed_form_ik(const ContactTargets& targets) const override {
    const Fault f = at("closed_form_ik");
    Eigen::VectorXd q(f == Fault::wrong_size ? 2 : 4);
    for (Eigen::Index i = 0; i < q.size() / 2; ++i) q.segment<2>(2 * i) = targets.points.col(i).head<2>();
    if (f == Fault::nan) q[0] = kNaN;
    return q;
  }
  HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    HandConfiguration hand;
    hand.joints.assign(q.data(), q.data() + q.size());
    hand.joint_names = {"x0", "y0", "x1", "y1"};
    if (at("describe") == Fault::wrong_size) hand.joint_names.pop_back();
    hand.fingertips = {Eigen::Vector3d(q[0], q[1], 0), Eigen::Vector3d(q[2], q[3], 0)};
    return hand;
  }
  std::vector<CollisionBody> do_collision_bodies() const override {
    if (at("collision_bodies") == Fault::wrong_size) return {CollisionBody{"tip", BodyShape::sphere, 0, true, 1.0, {}}};
    return {};
  }

 private:
  // The fault for `entry`: throws here when that is the fault.
  Fault at(const char* entry) const {
    if (entry_ != entry) return Fault::none;
    if (fault_ == Fault::throws) throw std::runtime_error("broken on purpose");
    return fault_;
  }

  std::string entry_;
  Fault fault_;
};

ContactTargets two_targets() {
  ContactTargets t;
  t.points.resize(3, 2);
  t.points << 1, -1, 0, 0, 0, 0;
  t.normals.resize(3, 2);
  t.normals << -1, 1, 0, 0, 0, 0;
  return t;
}

// Each entry point with each fault its hook can have: a PluginError "hand 'unnamed':
// ENTRY: why".
TEST(HandContract, EveryEntryPointNamesTheHandForAThrowOrAWrongOutput) {
  const ContactTargets targets = two_targets();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(4);
  const std::vector<std::pair<std::string, std::function<void(const Hand&)>>> entries = {
      {"finger_count", [](const Hand& h) { h.finger_count(); }},
      {"finger_names", [](const Hand& h) { h.finger_names(); }},
      {"distinct_assignments", [](const Hand& h) { h.distinct_assignments(); }},
      {"variable_count", [](const Hand& h) { h.variable_count(); }},
      {"variable_bounds", [](const Hand& h) { Eigen::VectorXd lo, hi; h.variable_bounds(lo, hi); }},
      {"starting_postures", [&](const Hand& h) { h.starting_postures(targets); }},
      {"forward_kinematics", [&](const Hand& h) { FingertipKinematics k; h.forward_kinematics(q, k, true); }},
      {"has_closed_form", [](const Hand& h) { h.has_closed_form(); }},
      {"closed_form_ik", [&](const Hand& h) { h.closed_form_ik(targets); }},
      {"describe", [&](const Hand& h) { h.describe(q); }},
      {"collision_bodies", [](const Hand& h) { h.collision_bodies(); }},
  };
  for (const auto& [entry, call] : entries) {
    EXPECT_NO_THROW(call(FaultyHand(entry, Fault::none))) << entry;
    for (const Fault fault : {Fault::throws, Fault::wrong_size, Fault::nan}) {
      const FaultyHand hand(entry, fault);
      try {
        call(hand);
        // A hook without that kind of output cannot break it.
        const bool has_sizes = entry != "has_closed_form";
        const bool has_values = entry == "variable_bounds" || entry == "starting_postures" || entry == "closed_form_ik";
        EXPECT_TRUE((fault == Fault::wrong_size && !has_sizes) || (fault == Fault::nan && !has_values))
            << entry << ": fault " << static_cast<int>(fault) << " passed";
      } catch (const PluginError& error) {
        EXPECT_EQ(std::string(error.what()).rfind("hand 'unnamed': " + entry + ": ", 0), 0u) << error.what();
      }
    }
  }
}

// Inside an IK solve the hand's error is the solve's failure, naming the solver and the
// hand, for every generic solver; nothing escapes.
TEST(HandContract, AnIkSolveOfABrokenHandFailsNamingTheHand) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  for (const char* solver : {"lm", "ceres", "nlopt", "closed_form"}) {
    const PluginPtr<IkSolver> ik = loader.load<IkSolver>(solver);
    for (const char* entry : {"forward_kinematics", "starting_postures", "closed_form_ik", "variable_bounds"}) {
      const FaultyHand hand(entry, Fault::throws);
      const Reachability reach(hand, nullptr, ReachCriterion{});
      IkResult result;
      ASSERT_NO_THROW(result = ik->solve(hand, IkRequest{two_targets(), nullptr, &reach, nullptr})) << solver << " " << entry;
      if (std::string(solver) == "closed_form" ? entry == std::string("closed_form_ik") : entry != std::string("closed_form_ik")) {
        EXPECT_EQ(result.status, IkStatus::failed) << solver << " " << entry;
        EXPECT_NE(result.message.find("ik '" + std::string(solver) + "': solve: "), std::string::npos) << result.message;
        EXPECT_NE(result.message.find("hand 'unnamed': " + std::string(entry) + ": broken on purpose"), std::string::npos)
            << solver << ": " << result.message;
      }
    }
  }
}

// A FC test that throws, or says force closure with a margin that is not > 0 and finite;
// it supports two contacts only.
class FaultyFcTest final : public ForceClosureTest {
 public:
  explicit FaultyFcTest(Fault fault) : fault_(fault) {}
  Capability supports(std::size_t contacts, std::size_t, std::size_t) const override {
    return contacts == 2 ? Capability::yes() : Capability::no("two contacts only");
  }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const GraspContacts*) const override {
    if (wrenches.cols() != 4) throw std::logic_error("asked what it does not support");
    if (fault_ == Fault::throws) throw std::runtime_error("broken on purpose");
    return {FcStatus::force_closure, fault_ == Fault::nan ? kNaN : -1.0, ""};
  }

 private:
  Fault fault_;
};

TEST(FcTestContract, AThrowOrAnInvalidMarginIsDegenerateNamingTheTest) {
  const Eigen::MatrixXd wrenches = Eigen::MatrixXd::Identity(3, 4);
  for (const Fault fault : {Fault::throws, Fault::nan, Fault::wrong_size}) {
    const FcResult r = FaultyFcTest(fault).evaluate(wrenches, 2);
    EXPECT_EQ(r.status, FcStatus::degenerate);
    EXPECT_EQ(r.message.rfind("fc_test 'unnamed': evaluate: ", 0), 0u) << r.message;
  }
  // What the test does not support never reaches it (plugins re-checked it themselves).
  const FcResult unsupported = FaultyFcTest(Fault::none).evaluate(Eigen::MatrixXd::Identity(3, 6), 2);
  EXPECT_EQ(unsupported.status, FcStatus::degenerate);
  EXPECT_EQ(unsupported.message, "fc_test 'unnamed': evaluate: two contacts only");
}

TEST(FcTestContract, ContactsThatDoNotMatchTheWrenchesAreDegenerateBeforeTheTestSeesThem) {
  const Eigen::MatrixXd wrenches = Eigen::MatrixXd::Identity(3, 4);
  GraspContacts contacts;
  contacts.points.setZero(3, 2);
  contacts.normals.setZero(3, 2);
  contacts.friction = 0.5;
  // Matching contacts reach the test (whose answer, a margin of -1 for FC, is refused).
  const FcResult reached = FaultyFcTest(Fault::wrong_size).evaluate(wrenches, 2, &contacts);
  EXPECT_EQ(reached.message.rfind("fc_test 'unnamed': evaluate: ", 0), 0u) << reached.message;
  contacts.points.setZero(3, 3);  // three contacts for four wrenches of two each
  const FcResult three = FaultyFcTest(Fault::wrong_size).evaluate(wrenches, 2, &contacts);
  EXPECT_EQ(three.status, FcStatus::degenerate);
  EXPECT_EQ(three.message.rfind("the contacts do not match the wrenches", 0), 0u) << three.message;
  contacts.points.setZero(3, 2);
  contacts.normals(1, 1) = kNaN;
  const FcResult nan = FaultyFcTest(Fault::wrong_size).evaluate(wrenches, 2, &contacts);
  EXPECT_EQ(nan.status, FcStatus::degenerate);
  EXPECT_EQ(nan.message.rfind("non-finite contacts", 0), 0u) << nan.message;
}

// A solver that throws, or returns a configuration of the wrong size or with NaN.
class FaultyIk final : public IkSolver {
 public:
  explicit FaultyIk(Fault fault) : fault_(fault) {}

 protected:
  IkResult do_solve(const Hand&, const IkRequest&) const override {
    if (fault_ == Fault::throws) throw std::runtime_error("broken on purpose");
    IkResult r;
    r.status = IkStatus::solved;
    r.variables = Eigen::VectorXd::Zero(fault_ == Fault::wrong_size ? 3 : 4);
    if (fault_ == Fault::nan) r.variables[0] = kNaN;
    return r;
  }

 private:
  Fault fault_;
};

TEST(IkContract, AThrowOrAnInvalidConfigurationFailsNamingTheSolver) {
  const FaultyHand hand("", Fault::none);
  const Reachability reach(hand, nullptr, ReachCriterion{});
  for (const Fault fault : {Fault::throws, Fault::wrong_size, Fault::nan}) {
    const IkResult r = FaultyIk(fault).solve(hand, IkRequest{two_targets(), nullptr, &reach, nullptr});
    EXPECT_EQ(r.status, IkStatus::failed);
    EXPECT_EQ(r.message.rfind("ik 'unnamed': solve: ", 0), 0u) << r.message;
    EXPECT_FALSE(std::isfinite(r.cost));
  }
}

// In the search, a hand error outside the IK (its assignments) is the search's status.
TEST(HandContract, ABrokenHandOutsideTheIkEndsTheSearchWithPluginError) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const Experiment e = load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex1a_rectangle_open6.1.ini",
                                       {"ik.plugin=lm"}, loader);
  const FaultyHand hand("distinct_assignments", Fault::wrong_size);
  SearchResult r;
  ASSERT_NO_THROW(r = search_reachable_grasp(*e.problem, hand, *e.fc_test, *e.sampler, *e.ik, e.search));
  EXPECT_EQ(r.status, SearchStatus::plugin_error);
  EXPECT_EQ(r.message.rfind("hand 'unnamed': distinct_assignments: ", 0), 0u) << r.message;
}

}  // namespace
}  // namespace reachgrasp
