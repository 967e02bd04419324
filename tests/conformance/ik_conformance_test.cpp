// Conformance of the generic IK solver plugins: one suite, parameterised over
// (solver, hand). A new solver joins by adding its name to kSolvers and kSolverCases, a
// new hand by adding a row to kHands (the ranges its unbounded variables are drawn from, the tolerance).
//
// Every solve goes through IkSolver::solve, so the cost and the status are the
// framework's own grading (Reachability::evaluate). The round trips' targets are a
// random configuration's own fingertips and normals, with no object: the criterion's
// distance and normal checks apply; the collision checks between fingers are switched
// off (a random configuration may well have fingers through each other; they are the
// subject of tests/conformance/reachability_test.cpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/reachability.hpp"
#include "urdf_hands.hpp"

namespace reachgrasp {
namespace {

const std::string kSolvers[] = {"ceres", "nlopt", "lm"};
// The solvers the suite checks: the plugins, and lm once more with its option
// watch_hinges off (its default is on). A case's plugin and options:
const std::string kSolverCases[] = {"ceres", "nlopt", "lm", "lm_unwatched"};
// The generic solvers try every starting posture here (starts = 0; their default is the
// first 4, what a search needs): the round trips start from any configuration.
std::pair<std::string, std::map<std::string, std::string>> solver_setup(const std::string& solver_case) {
  if (solver_case == "lm_unwatched") return {"lm", {{"watch_hinges", "false"}, {"starts", "0"}}};
  if (solver_case == "closed_form") return {solver_case, {}};
  return {solver_case, {{"starts", "0"}}};
}

struct HandCase {
  std::string name;
  // Random reachable configurations: bounded variables uniform within their bounds; the
  // k-th unbounded variable uniform in ±free_span[k] (the last value repeats).
  std::vector<double> free_span;
  double tolerance;  // on R (object units) for the round trips
  std::string urdf_hand = {};  // for the urdf plugin: the hand under hands/
  std::map<std::string, std::string> keys = {};  // ... and [hand] keys beyond its hand.ini,
  std::string variant = {};                      // named so
  // Solvers held to a lower round-trip rate than kRequiredSuccess on this hand, and why.
  std::map<std::string, double> required = {};
};

const HandCase kHands[] = {
    // q = (x, y, r, θ): x, y in ±10, θ in ±π, r in [0, max_opening].
    {"two_finger_opening", {10.0, 10.0, std::numbers::pi}, 1e-6},
    // q = wrist translation (mm), wrist Z-Y-X Euler angles, then bounded joints and tips.
    {"sah", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2},
    // The URDF hands (hands/): the same wrist variables, then their joints and tip angles.
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "sah"},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "allegro"},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "barrett"},
    // The coupled Barrett: ceres ends in a local minimum from every posture in 3 of the 200
    // round trips (R 5 mm; more iterations do not help), where lm solves all 200.
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "barrett", testing::kBh8Coupling, "bh8", {{"ceres", 0.98}}},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "allegro", testing::kAllegroThreeFingers, "three"},
    // The Shadow (five fingers, 20 joint variables): ceres in 4 of 200, lm in 2 of 200.
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "shadow", {}, "", {{"ceres", 0.98}}},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "leap"},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "dclaw"},
    {"urdf", {100.0, 100.0, 100.0, std::numbers::pi}, 1e-2, "gripper"},
};

std::string case_name(const HandCase& c) {
  return c.name + (c.urdf_hand.empty() ? "" : "_" + c.urdf_hand) + (c.variant.empty() ? "" : "_" + c.variant);
}
void PrintTo(const HandCase& c, std::ostream* os) { *os << case_name(c); }

constexpr int kRoundTrips = 200;
constexpr double kRequiredSuccess = 0.99;

using conformance::plugin_built;

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::string show(const Eigen::VectorXd& q) {
  std::ostringstream text;
  text.precision(17);
  for (Eigen::Index k = 0; k < q.size(); ++k) text << (k ? " " : "") << q[k];
  return text.str();
}

bool within_bounds(const Hand& hand, const Eigen::VectorXd& q) {
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  return q.size() == lower.size() && (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
}

using Param = std::tuple<std::string, HandCase>;

class IkConformance : public ::testing::TestWithParam<Param> {
 protected:
  void SetUp() override {
    const auto& [solver_name, hand_case] = GetParam();
    if (!plugin_built("hand", hand_case.name))
      GTEST_SKIP() << "hand plugin '" << hand_case.name << "' is not built (no library in " << REACHGRASP_PLUGIN_DIR
                   << ")";
    if (!hand_case.urdf_hand.empty()) {
      hand_ = testing::load_urdf_hand(loader_, hand_case.urdf_hand, hand_case.keys);
    } else {
      hand_ = loader_.load<Hand>(hand_case.name);
      const auto hand_problem = configure_plugin_options(*hand_, {});
      ASSERT_FALSE(hand_problem) << hand_problem->key << ": " << hand_problem->message;
    }
    solver_ = make_solver({});
    const Capability capability = solver_->supports(*hand_);
    ASSERT_TRUE(capability.supported) << capability.reason;
    reach_.emplace(*hand_, nullptr, criterion(hand_case.tolerance));
    hand_->variable_bounds(lower_, upper_);
    ASSERT_EQ(lower_.size(), static_cast<Eigen::Index>(hand_->variable_count()));
    ASSERT_EQ(upper_.size(), static_cast<Eigen::Index>(hand_->variable_count()));
  }

  static ReachCriterion criterion(double reach_tolerance) {
    ReachCriterion c;
    c.reach_tolerance = reach_tolerance;
    c.check_fingertip_collision = c.check_hand_self = false;
    return c;
  }
  const std::string& solver_name() const { return std::get<0>(GetParam()); }
  const HandCase& hand_case() const { return std::get<1>(GetParam()); }

  PluginPtr<IkSolver> make_solver(const std::map<std::string, std::string>& values) const {
    auto [plugin, options] = solver_setup(solver_name());
    PluginPtr<IkSolver> solver = loader_.load<IkSolver>(plugin);
    for (const auto& [key, value] : values) options[key] = value;
    const auto problem = configure_plugin_options(*solver, options);
    EXPECT_FALSE(problem) << problem->key << ": " << problem->message;
    return solver;
  }

  // A random configuration within the bounds (see HandCase::free_span).
  Eigen::VectorXd random_configuration(std::mt19937_64& random) const {
    return conformance::random_configuration(*hand_, hand_case().free_span, random);
  }

  // The targets a configuration reaches exactly: its fingertips and (if any) their normals.
  ContactTargets targets_of(const Eigen::VectorXd& q) const {
    FingertipKinematics kinematics;
    hand_->forward_kinematics(q, kinematics, false);
    ContactTargets targets;
    targets.points = kinematics.positions;
    if (hand_->has_fingertip_normals()) {
      targets.normals = kinematics.normals;
    } else {  // unused by the hand: any unit vectors
      targets.normals.setZero(3, kinematics.positions.cols());
      targets.normals.row(0).setOnes();
    }
    return targets;
  }

  // Largest angle between a fingertip normal of q and its target, degrees (0 for a hand
  // without normals).
  double normal_angle_deg(const Eigen::VectorXd& q, const ContactTargets& targets) const {
    if (!hand_->has_fingertip_normals()) return 0.0;
    FingertipKinematics kinematics;
    hand_->forward_kinematics(q, kinematics, false);
    double worst = 0.0;
    for (Eigen::Index i = 0; i < targets.normals.cols(); ++i)
      worst = std::max(worst, std::acos(std::clamp(kinematics.normals.col(i).dot(targets.normals.col(i)), -1.0, 1.0)));
    return worst * 180.0 / std::numbers::pi;
  }

  const PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
  PluginPtr<Hand> hand_;
  PluginPtr<IkSolver> solver_;
  std::optional<Reachability> reach_;  // criterion(hand_case().tolerance) on hand_
  Eigen::VectorXd lower_, upper_;
};

std::string param_name(const ::testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + "_" + case_name(std::get<1>(info.param));
}

// FK -> IK round trips from random reachable configurations, no warm start: the solver
// must put every fingertip on its target with its normal within the criterion's
// tolerance (status solved) in at least 99 % of them.
TEST_P(IkConformance, RoundTripsFromRandomReachableConfigurations) {
  std::mt19937_64 random(20240611);
  int solved = 0, normals_matched = 0;
  std::vector<double> iterations, microseconds, failed_costs;
  for (int trial = 0; trial < kRoundTrips; ++trial) {
    const Eigen::VectorXd truth = random_configuration(random);
    IkRequest request;
    request.targets = targets_of(truth);
    request.reachability = &*reach_;
    const auto begin = std::chrono::steady_clock::now();
    const IkResult result = solver_->solve(*hand_, request);
    microseconds.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
    ASSERT_NE(result.status, IkStatus::failed) << result.message;
    EXPECT_TRUE(within_bounds(*hand_, result.variables)) << "trial " << trial << ": " << show(result.variables);
    iterations.push_back(result.iterations);
    if (result.status == IkStatus::solved) {
      EXPECT_LE(result.cost, hand_case().tolerance);
      ++solved;
      // The fingertip normals are constraints: a solved round trip meets them, which this
      // test recomputes from the hand's kinematics.
      if (normal_angle_deg(result.variables, request.targets) <= reach_->criterion().normal_tolerance_deg)
        ++normals_matched;
    } else {
      failed_costs.push_back(result.cost);
    }
  }
  const double rate = static_cast<double>(solved) / kRoundTrips;
  const double normal_rate = solved ? static_cast<double>(normals_matched) / solved : 0.0;
  std::cout << "[ ik ] " << solver_name() << " on " << case_name(hand_case()) << ": solved " << solved << " / "
            << kRoundTrips << " (" << 100.0 * rate << " %), median iterations " << median(iterations)
            << ", median " << median(microseconds) << " us per solve";
  if (!failed_costs.empty()) std::cout << ", median R of the unsolved " << median(failed_costs);
  std::cout << std::endl;
  RecordProperty("success_rate", std::to_string(rate));
  RecordProperty("median_iterations", std::to_string(median(iterations)));
  RecordProperty("median_microseconds", std::to_string(median(microseconds)));
  const auto lower = hand_case().required.find(solver_name());
  EXPECT_GE(rate, lower == hand_case().required.end() ? kRequiredSuccess : lower->second)
      << solved << " of " << kRoundTrips << " solved";
  EXPECT_GE(normal_rate, 1.0) << normals_matched << " of " << solved
                              << " solved round trips have their normals within the tolerance";
}

// Started at the exact solution, the solver returns it at once.
TEST_P(IkConformance, WarmStartAtTheSolutionReturnsAtOnce) {
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd truth = random_configuration(random);
    IkRequest request;
    request.targets = targets_of(truth);
    request.warm_start = &truth;
    request.reachability = &*reach_;
    const IkResult result = solver_->solve(*hand_, request);
    ASSERT_EQ(result.status, IkStatus::solved) << "trial " << trial << ", R = " << result.cost << ": " << result.message;
    EXPECT_LE(result.iterations, 2) << "trial " << trial << ": " << result.message;
    EXPECT_LE((result.variables - truth).lpNorm<Eigen::Infinity>(), 1e-6) << "trial " << trial;
  }
}

// The solver stops at a start only when the request counts it as reached: with a loose
// tolerance on R but a tight one per finger, it must still put every fingertip within
// the finger tolerance (stopping at the first start with R <= tolerance would not).
TEST_P(IkConformance, StopsOnlyWhenEveryFingerIsWithinItsTolerance) {
  std::mt19937_64 random(23);
  int solved = 0;
  constexpr int kTrials = 50;
  for (int trial = 0; trial < kTrials; ++trial) {
    IkRequest request;
    request.targets = targets_of(random_configuration(random));
    ReachCriterion loose = criterion(1e9);
    loose.finger_tolerance = hand_case().tolerance / 4.0;
    const Reachability reach(*hand_, nullptr, loose);
    request.reachability = &reach;
    const IkResult result = solver_->solve(*hand_, request);
    ASSERT_NE(result.status, IkStatus::failed) << result.message;
    if (result.status == IkStatus::solved) {
      ++solved;
      EXPECT_LE(result.reach.max_distance(), loose.finger_tolerance);
    }
  }
  EXPECT_GE(solved, kTrials - 1) << solved << " of " << kTrials << " solved";
}

// A stop token that has already asked to stop (a time limit passed, an interrupt): the
// solver ends after its first start's first step at most, with the configuration it has,
// on targets it would otherwise work on for all its starts.
TEST_P(IkConformance, AStopRequestEndsTheSolveAtOnce) {
  std::mt19937_64 random(31);
  const StopToken stopped(nullptr, StopToken::Clock::now());
  for (int trial = 0; trial < 5; ++trial) {
    IkRequest request;
    request.targets = targets_of(random_configuration(random));
    request.targets.points(0, 0) += 1000.0;  // far out of reach: every start would run
    request.reachability = &*reach_;
    const IkResult full = solver_->solve(*hand_, request);
    request.stop = &stopped;
    const IkResult result = solver_->solve(*hand_, request);
    ASSERT_NE(result.status, IkStatus::solved) << result.message;
    EXPECT_EQ(result.starts, 1) << result.message;
    EXPECT_LE(result.iterations, 2) << result.message;
    EXPECT_GT(full.iterations, result.iterations) << "the request without the token works longer";
  }
}

// The closest configuration over the starts: on unreachable targets (no early stop),
// trying more of the hand's starting postures never gives a larger merit (R plus the
// violation of the other checks), and takes at least as many iterations.
TEST_P(IkConformance, MoreStartsNeverGiveAWorseConfiguration) {
  std::mt19937_64 random(29);
  IkRequest probe;
  probe.targets = targets_of(random_configuration(random));
  const std::size_t postures = hand_->starting_postures(probe.targets).size();
  for (int trial = 0; trial < 5; ++trial) {
    IkRequest request;
    request.targets = targets_of(random_configuration(random));
    request.targets.points(0, 0) += 1000.0;  // far out of reach
    request.reachability = &*reach_;
    double previous = std::numeric_limits<double>::infinity();
    int previous_iterations = 0;
    for (std::size_t starts = 1; starts <= postures; ++starts) {
      const auto solver = make_solver({{"starts", std::to_string(starts)}});
      const IkResult result = solver->solve(*hand_, request);
      ASSERT_EQ(result.status, IkStatus::approximate) << result.message;
      EXPECT_LE(result.merit(), previous) << "trial " << trial << ", " << starts << " starts";
      EXPECT_GE(result.iterations, previous_iterations) << "trial " << trial << ", " << starts << " starts";
      previous = result.merit();
      previous_iterations = result.iterations;
    }
    EXPECT_EQ(solver_->solve(*hand_, request).merit(), previous) << "trial " << trial << ": starts = 0 is all of them";
  }
}

// A warm start outside the bounds is clamped into them; one of the wrong size is
// ignored; either way the result is within the bounds and the targets are reached.
TEST_P(IkConformance, BadWarmStartsAreClampedOrIgnored) {
  std::mt19937_64 random(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd truth = random_configuration(random);
    IkRequest request;
    request.targets = targets_of(truth);
    request.reachability = &*reach_;
    Eigen::VectorXd outside = truth;
    for (Eigen::Index k = 0; k < outside.size(); ++k)
      if (std::isfinite(upper_[k])) outside[k] = upper_[k] + 1.0;
    const Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(truth.size() + 1);
    for (const Eigen::VectorXd* warm : {static_cast<const Eigen::VectorXd*>(&outside), &wrong_size}) {
      request.warm_start = warm;
      const IkResult result = solver_->solve(*hand_, request);
      ASSERT_NE(result.status, IkStatus::failed) << result.message;
      EXPECT_TRUE(within_bounds(*hand_, result.variables)) << show(result.variables);
    }
  }
}

// The same request gives the same configuration: twice, on another instance, and from
// two threads at once on one instance (solve is const and thread-safe).
TEST_P(IkConformance, DeterministicAndThreadSafe) {
  std::mt19937_64 random(3);
  std::vector<IkRequest> requests(hand_case().name == "sah" ? 16 : 64);
  for (IkRequest& request : requests) {
    request.targets = targets_of(random_configuration(random));
    request.targets.points(0, 0) += 3.0;  // some unreachable: the closest configuration
    request.reachability = &*reach_;
  }
  std::vector<Eigen::VectorXd> first;
  for (const IkRequest& request : requests) first.push_back(solver_->solve(*hand_, request).variables);
  const PluginPtr<IkSolver> other = make_solver({});
  for (std::size_t k = 0; k < requests.size(); ++k) {
    EXPECT_EQ(solver_->solve(*hand_, requests[k]).variables, first[k]) << "request " << k << ", again";
    EXPECT_EQ(other->solve(*hand_, requests[k]).variables, first[k]) << "request " << k << ", other instance";
  }
  std::vector<Eigen::VectorXd> threaded[2];
  const auto work = [&](int t) {
    for (const IkRequest& request : requests) threaded[t].push_back(solver_->solve(*hand_, request).variables);
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  for (int t = 0; t < 2; ++t)
    for (std::size_t k = 0; k < requests.size(); ++k)
      EXPECT_EQ(threaded[t][k], first[k]) << "request " << k << ", thread " << t;
}

// Where the hand has a closed form, the generic solver's cost equals the closed form's:
// on random target pairs at distances below and above max_opening (R = max(0, d − L)
// for the two-finger hand), within 1e-6.
TEST_P(IkConformance, AgreesWithTheClosedForm) {
  if (!hand_->has_closed_form()) GTEST_SKIP() << "hand '" << hand_case().name << "' has no closed form";
  const PluginPtr<IkSolver> closed_form = loader_.load<IkSolver>("closed_form");
  ASSERT_FALSE(configure_plugin_options(*closed_form, {}));
  ASSERT_TRUE(closed_form->supports(*hand_).supported);
  ASSERT_EQ(hand_->finger_count(), 2u) << "the closed-form agreement is written for two-finger hands";
  // The hand's largest fingertip distance L, from the closed form on a far pair: R = d − L.
  double reach = 0.0;
  {
    IkRequest far;
    far.reachability = &*reach_;
    far.targets.points.setZero(3, 2);
    far.targets.normals.setZero(3, 2);
    far.targets.points(0, 1) = 1000.0;
    reach = 1000.0 - closed_form->solve(*hand_, far).cost;
  }
  ASSERT_GT(reach, 0.0);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0), angle(-std::numbers::pi, std::numbers::pi),
      fraction(0.0, 2.0);
  int above = 0, below = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    ContactTargets targets;
    targets.points.setZero(3, 2);
    targets.normals.setZero(3, 2);
    targets.normals.row(0).setOnes();
    targets.points.col(0) << coordinate(random), coordinate(random), 0.0;
    // Trials 0 to 2: coincident contacts, exactly L apart, just beyond L.
    const double d = trial == 0 ? 0.0 : trial == 1 ? reach : trial == 2 ? reach + 1e-5 : fraction(random) * reach;
    const double a = angle(random);
    targets.points.col(1) = targets.points.col(0) + d * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
    (d > reach ? above : below) += 1;
    IkRequest request;
    request.targets = targets;
    request.reachability = &*reach_;
    const IkResult expected = closed_form->solve(*hand_, request);
    const IkResult result = solver_->solve(*hand_, request);
    ASSERT_NE(result.status, IkStatus::failed) << result.message;
    EXPECT_TRUE(within_bounds(*hand_, result.variables)) << show(result.variables);
    EXPECT_NEAR(result.cost, expected.cost, 1e-6) << "trial " << trial << ", d = " << d << ": " << result.message;
    EXPECT_NEAR(expected.cost, std::max(0.0, d - reach), 1e-6) << "trial " << trial;
    EXPECT_EQ(result.status, expected.status) << "trial " << trial << ", d = " << d;
    worst = std::max(worst, std::abs(result.cost - expected.cost));
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(below, 100);
  std::cout << "[ ik ] " << solver_name() << " on " << case_name(hand_case())
            << ": largest |R - R_closed_form| = " << worst << std::endl;
}

// A solver that cannot finish a start (the hand throws, or gives NaN, part-way through)
// still returns a status, never an exception, and a configuration within the bounds.
class FaultyHand final : public Hand {
 public:
  enum class Fault { throws, nan };
  FaultyHand(const Hand& inner, Fault fault, int healthy_calls) : inner_(inner), fault_(fault), healthy_(healthy_calls) {}
  std::size_t do_finger_count() const override { return inner_.finger_count(); }
  std::vector<std::string> do_finger_names() const override { return inner_.finger_names(); }
  std::size_t do_variable_count() const override { return inner_.variable_count(); }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    inner_.variable_bounds(lower, upper);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const ContactTargets& targets) const override {
    return inner_.starting_postures(targets);
  }
  bool do_has_fingertip_normals() const override { return inner_.has_fingertip_normals(); }
  void do_forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const override {
    inner_.forward_kinematics(q, out, with_jacobian);
    if (!with_jacobian || calls_++ < healthy_) return;  // the framework's grading call stays healthy
    if (fault_ == Fault::throws) throw std::runtime_error("faulty hand");
    out.positions(0, 0) = std::numeric_limits<double>::quiet_NaN();
  }
  HandConfiguration do_describe(const Eigen::VectorXd& q) const override { return inner_.describe(q); }

 private:
  const Hand& inner_;
  Fault fault_;
  int healthy_;
  mutable int calls_ = 0;  // test-only: used from one thread
};

TEST_P(IkConformance, HandFaultsBecomeStatuses) {
  std::mt19937_64 random(13);
  for (const auto fault : {FaultyHand::Fault::throws, FaultyHand::Fault::nan})
    for (const int healthy : {0, 1, 2, 5}) {
      const FaultyHand faulty(*hand_, fault, healthy);
      const Reachability reach(faulty, nullptr, criterion(hand_case().tolerance));
      IkRequest request;
      request.targets = targets_of(random_configuration(random));
      request.targets.points.array() += 0.25;
      request.reachability = &reach;
      IkResult result;
      ASSERT_NO_THROW(result = solver_->solve(faulty, request));
      ASSERT_NE(result.status, IkStatus::failed) << result.message;
      EXPECT_TRUE(within_bounds(*hand_, result.variables)) << show(result.variables);
      EXPECT_TRUE(std::isfinite(result.cost));
    }
}

INSTANTIATE_TEST_SUITE_P(Ik, IkConformance, ::testing::Combine(::testing::ValuesIn(kSolverCases), ::testing::ValuesIn(kHands)),
                         param_name);

// --- Solver options ---------------------------------------------------------------

class IkOptions : public ::testing::TestWithParam<std::string> {
 protected:
  PluginPtr<IkSolver> load() const { return loader_.load<IkSolver>(GetParam()); }
  const PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
};

TEST_P(IkOptions, DefaultsAreValidAndBadValuesAreRefused) {
  EXPECT_FALSE(configure_plugin_options(*load(), {}));
  for (const auto& [key, value] : std::map<std::string, std::string>{
           {"max_iterations", "0"}, {"starts", "-1"}}) {
    const auto problem = configure_plugin_options(*load(), {{key, value}});
    ASSERT_TRUE(problem) << key << " = " << value << " accepted";
    EXPECT_EQ(problem->key, key);
  }
  EXPECT_FALSE(configure_plugin_options(*load(), {{"starts", "1"}, {"max_iterations", "5"}}));
}

TEST_P(IkOptions, LoadsUnderItsNameAndSaysWhatItHandles) {
  const auto solver = load();
  EXPECT_EQ(solver->name(), GetParam());
  EXPECT_FALSE(solver->capabilities().empty());
}

INSTANTIATE_TEST_SUITE_P(Ik, IkOptions, ::testing::ValuesIn(kSolvers));

// lm's watch_hinges: on targets the SAH cannot reach (the contacts of Example 3's start,
// each moved 20 to 60 mm along the rectangle; the few either reaches are left out), the
// hinges a rejected step made active join the model instead of a larger damping: fewer
// trial steps than without.
TEST(IkLm, WatchedHingesTakeFewerStepsOnTargetsTheHandCannotReach) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const std::string file = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex3_sah_rectangle.ini";
  const Experiment plain = load_experiment(file, {"ik.watch_hinges=false"}, loader);
  const Experiment watching = load_experiment(file, {"ik.watch_hinges=true"}, loader);
  const Reachability reach(*plain.hand, plain.problem->solid(), plain.search.reach);
  const Grasp start{133, 510, 600, 700};
  const auto ring = static_cast<long>(plain.problem->size());
  std::mt19937_64 random(5);
  std::uniform_int_distribution<long> far(40, 120), sign(0, 1);
  long plain_steps = 0, watched_steps = 0;
  int targets = 0;
  while (targets < 20) {
    Grasp grasp;
    for (std::size_t i = 0; i < start.size(); ++i)
      grasp.push_back(static_cast<std::size_t>((static_cast<long>(start[i]) + (sign(random) ? 1 : -1) * far(random) + ring) % ring));
    const IkRequest request{contact_targets(plain.problem->surface(), grasp), nullptr, &reach};
    if (!reach.contacts_compatible(request.targets)) continue;
    const IkResult a = plain.ik->solve(*plain.hand, request), b = watching.ik->solve(*plain.hand, request);
    if (a.status == IkStatus::solved || b.status == IkStatus::solved) continue;
    plain_steps += a.iterations;
    watched_steps += b.iterations;
    ++targets;
  }
  std::cout << "[ lm ] trial steps on 20 unreachable targets: " << plain_steps << ", watching hinges " << watched_steps
            << std::endl;
  EXPECT_LT(watched_steps, 0.8 * plain_steps);
}

// nlopt: the algorithm is named; a bad name is refused with the valid names listed, and
// every offered algorithm solves easy two-finger round trips (R <= 1e-3; the derivative-
// free ones converge slowly: COBYLA needs ~1300 evaluations and solves 45 of 50).
TEST(IkNlopt, AlgorithmNamesAreValidated) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  for (const std::string bad : {"LD_NOPE", "GN_DIRECT", "LN_PRAXIS", "LN_NEWUOA", "AUGLAG", "ld_slsqp", ""}) {
    const auto solver = loader.load<IkSolver>("nlopt");
    const auto problem = configure_plugin_options(*solver, {{"algorithm", bad}});
    ASSERT_TRUE(problem) << "'" << bad << "' accepted";
    EXPECT_EQ(problem->key, "algorithm");
    EXPECT_NE(problem->message.find("LD_SLSQP, "), std::string::npos) << problem->message;
    EXPECT_NE(problem->message.find("LN_BOBYQA"), std::string::npos) << problem->message;
  }
}

TEST(IkNlopt, EveryOfferedAlgorithmSolvesTwoFingerRoundTrips) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const auto hand = loader.load<Hand>("two_finger_opening");
  ASSERT_FALSE(configure_plugin_options(*hand, {}));
  ReachCriterion criterion;
  criterion.reach_tolerance = 1e-3;
  const Reachability reach(*hand, nullptr, criterion);
  for (const std::string algorithm :
       {"LD_SLSQP", "LD_MMA", "LD_CCSAQ", "LD_LBFGS", "LD_TNEWTON_PRECOND_RESTART", "LD_TNEWTON_PRECOND",
        "LD_TNEWTON_RESTART", "LD_TNEWTON", "LD_VAR1", "LD_VAR2", "LN_BOBYQA", "LN_COBYLA", "LN_NELDERMEAD", "LN_SBPLX"}) {
    const auto solver = loader.load<IkSolver>("nlopt");
    const auto problem = configure_plugin_options(*solver, {{"algorithm", algorithm}, {"max_iterations", "5000"}});
    ASSERT_FALSE(problem) << algorithm << ": " << problem->message;
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> coordinate(-10.0, 10.0), distance(0.0, 6.0),
        angle(-std::numbers::pi, std::numbers::pi);
    int solved = 0;
    std::vector<double> iterations;
    for (int trial = 0; trial < 50; ++trial) {
      IkRequest request;
      request.targets.points.setZero(3, 2);
      request.targets.normals.setZero(3, 2);
      request.targets.points.col(0) << coordinate(random), coordinate(random), 0.0;
      const double d = distance(random), a = angle(random);
      request.targets.points.col(1) = request.targets.points.col(0) + d * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
      request.reachability = &reach;
      const IkResult result = solver->solve(*hand, request);
      ASSERT_NE(result.status, IkStatus::failed) << algorithm << ": " << result.message;
      solved += result.status == IkStatus::solved;
      iterations.push_back(result.iterations);
    }
    std::cout << "[ ik ] nlopt " << algorithm << " on two_finger_opening: solved " << solved
              << " / 50, median evaluations " << median(iterations) << std::endl;
    EXPECT_GE(solved, algorithm.starts_with("LD_") ? 49 : 40) << algorithm;
  }
}

}  // namespace
}  // namespace reachgrasp
