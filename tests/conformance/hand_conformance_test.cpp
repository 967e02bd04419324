// Conformance of the hand plugins (issue 12): one suite over every hand. A new hand joins
// by adding a row to kHands (where its library is, the ranges its unbounded variables are
// drawn from). What every hand must do, checked against numbers of the test's own:
// - its Jacobians are those of its forward kinematics (central finite differences), for
//   the fingertip positions and normals and for the collision bodies (the points of a
//   body move with d a + ω × (x − a));
// - its starting postures are within its bounds, its assignments distinct;
// - describe() reports the fingertips forward_kinematics gives;
// - a closed form, where it has one, reaches a configuration's own fingertips.
#include <cmath>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "conformance.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "urdf_hands.hpp"

namespace reachgrasp {
namespace {

struct HandCase {
  std::string name;
  std::filesystem::path directory;  // of its library
  std::vector<double> free_span;    // see conformance::random_configuration
  std::string urdf_hand = {};       // for the urdf plugin: the hand under hands/
  std::map<std::string, std::string> keys = {};  // ... and [hand] keys beyond its hand.ini,
  std::string variant = {};                      // named so
};
std::string case_name(const HandCase& c) {
  return c.name + (c.urdf_hand.empty() ? "" : "_" + c.urdf_hand) + (c.variant.empty() ? "" : "_" + c.variant);
}

void PrintTo(const HandCase& c, std::ostream* os) { *os << case_name(c); }

const HandCase kHands[] = {
    {"two_finger_opening", REACHGRASP_PLUGIN_DIR, {10.0, 10.0, M_PI}},
    {"sah", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}},
    {"free_fingertips", REACHGRASP_PLUGIN_DIR, {10.0}},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "sah"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "allegro"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "barrett"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "barrett", testing::kBh8Coupling, "bh8"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "allegro", testing::kAllegroThreeFingers, "three"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "shadow"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "leap"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "dclaw"},
    {"urdf", REACHGRASP_PLUGIN_DIR, {100.0, 100.0, 100.0, M_PI}, "gripper"},
};

constexpr int kConfigurations = 20;

class HandConformance : public ::testing::TestWithParam<HandCase> {
 protected:
  void SetUp() override {
    if (!conformance::plugin_built("hand", GetParam().name, GetParam().directory))
      GTEST_SKIP() << "hand plugin '" << GetParam().name << "' is not built";
    if (!GetParam().urdf_hand.empty()) {
      hand_ = testing::load_urdf_hand(loader_, GetParam().urdf_hand, GetParam().keys);
    } else {
      hand_ = loader_.load<Hand>(GetParam().name);
      const auto problem = configure_plugin_options(*hand_, {});
      ASSERT_FALSE(problem) << problem->key << ": " << problem->message;
    }
    hand_->variable_bounds(lower_, upper_);
  }

  Eigen::VectorXd random_configuration() { return conformance::random_configuration(*hand_, GetParam().free_span, random_); }

  // The step of a central difference in variable k at q, kept within the bounds.
  double step(const Eigen::VectorXd& q, Eigen::Index k) const {
    const double h = 1e-6 * std::max(1.0, std::abs(q[k]));
    return std::min({h, 0.5 * (upper_[k] - lower_[k])});
  }
  // q moved by ±h in variable k, within the bounds (the difference then spans less).
  std::pair<Eigen::VectorXd, Eigen::VectorXd> around(const Eigen::VectorXd& q, Eigen::Index k, double h) const {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] = std::min(q[k] + h, upper_[k]);
    minus[k] = std::max(q[k] - h, lower_[k]);
    return {plus, minus};
  }

  PluginLoader loader_{{REACHGRASP_PLUGIN_DIR, std::string(REACHGRASP_BINARY_DIR) + "/test_plugins"}};
  PluginPtr<Hand> hand_;
  Eigen::VectorXd lower_, upper_;
  std::mt19937_64 random_{12};
};

// |a - b| within 1e-5 of the column's scale (the differences' truncation and rounding are
// far smaller for h = 1e-6 relative).
void expect_columns_near(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric, const std::string& what) {
  ASSERT_EQ(analytic.rows(), numeric.rows()) << what;
  for (Eigen::Index k = 0; k < analytic.cols(); ++k) {
    const double scale = std::max(1.0, numeric.col(k).lpNorm<Eigen::Infinity>());
    EXPECT_LE((analytic.col(k) - numeric.col(k)).lpNorm<Eigen::Infinity>(), 1e-5 * scale) << what << ", variable " << k;
  }
}

TEST_P(HandConformance, FingertipJacobiansAreThoseOfTheForwardKinematics) {
  const auto n = static_cast<Eigen::Index>(hand_->finger_count());
  const bool normals = hand_->has_fingertip_normals();
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const Eigen::VectorXd q = random_configuration();
    FingertipKinematics at, plus, minus;
    hand_->forward_kinematics(q, at, true);
    Eigen::MatrixXd positions(3 * n, q.size()), normal_rates(3 * n, q.size());
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      const auto [up, down] = around(q, k, step(q, k));
      hand_->forward_kinematics(up, plus, false);
      hand_->forward_kinematics(down, minus, false);
      const double span = up[k] - down[k];
      positions.col(k) = (plus.positions - minus.positions).reshaped() / span;
      if (normals) normal_rates.col(k) = (plus.normals - minus.normals).reshaped() / span;
    }
    expect_columns_near(at.position_jacobian, positions, "position Jacobian");
    if (normals) expect_columns_near(at.normal_jacobian, normal_rates, "normal Jacobian");
    if (normals)
      for (Eigen::Index i = 0; i < n; ++i) EXPECT_NEAR(at.normals.col(i).norm(), 1.0, 1e-12) << "finger " << i;
  }
}

TEST_P(HandConformance, BodyJacobiansMoveEveryPointOfTheBody) {
  const std::vector<CollisionBody> bodies = hand_->collision_bodies();
  if (bodies.empty()) GTEST_SKIP() << "no collision bodies";
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const Eigen::VectorXd q = random_configuration();
    BodyPoses at, plus, minus;
    hand_->body_poses(q, at, true);
    ASSERT_EQ(at.poses.size(), bodies.size());
    const auto m = static_cast<Eigen::Index>(bodies.size());
    // Per body: the rate of a, and of a second point (b for a capsule, a + a box axis).
    Eigen::MatrixXd rate_a(3 * m, q.size()), rate_x(3 * m, q.size()), predicted_x(3 * m, q.size());
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      const auto [up, down] = around(q, k, step(q, k));
      hand_->body_poses(up, plus, false);
      hand_->body_poses(down, minus, false);
      const double span = up[k] - down[k];
      for (Eigen::Index b = 0; b < m; ++b) {
        const auto point = [&](const BodyPose& p) -> Eigen::Vector3d {
          return bodies[static_cast<std::size_t>(b)].shape == BodyShape::box ? Eigen::Vector3d(p.a + p.rotation.col(0)) : p.b;
        };
        const BodyPose &pa = plus.poses[static_cast<std::size_t>(b)], &ma = minus.poses[static_cast<std::size_t>(b)];
        const BodyPose& here = at.poses[static_cast<std::size_t>(b)];
        rate_a.block<3, 1>(3 * b, k) = (pa.a - ma.a) / span;
        rate_x.block<3, 1>(3 * b, k) = (point(pa) - point(ma)) / span;
        const Eigen::Vector3d da = at.jacobian.block<3, 1>(6 * b, k), omega = at.jacobian.block<3, 1>(6 * b + 3, k);
        predicted_x.block<3, 1>(3 * b, k) = da + omega.cross(point(here) - here.a);
      }
    }
    Eigen::MatrixXd analytic_a(3 * m, q.size());
    for (Eigen::Index b = 0; b < m; ++b) analytic_a.middleRows<3>(3 * b) = at.jacobian.middleRows<3>(6 * b);
    expect_columns_near(analytic_a, rate_a, "body reference point");
    expect_columns_near(predicted_x, rate_x, "body second point (d a + ω × (x − a))");
  }
}

TEST_P(HandConformance, StartingPosturesAreWithinTheBoundsAndAssignmentsDistinct) {
  for (int trial = 0; trial < kConfigurations; ++trial) {
    FingertipKinematics at;
    hand_->forward_kinematics(random_configuration(), at, false);
    ContactTargets targets{at.positions, hand_->has_fingertip_normals() ? FingerPoints(-at.normals) : at.positions};
    for (const Eigen::VectorXd& start : hand_->starting_postures(targets))
      EXPECT_TRUE((start.array() >= lower_.array()).all() && (start.array() <= upper_.array()).all());
  }
  const auto assignments = hand_->distinct_assignments();
  EXPECT_EQ(std::set<std::vector<std::size_t>>(assignments.begin(), assignments.end()).size(), assignments.size());
}

TEST_P(HandConformance, DescribeReportsTheFingertipsOfTheForwardKinematics) {
  for (int trial = 0; trial < kConfigurations; ++trial) {
    const Eigen::VectorXd q = random_configuration();
    FingertipKinematics at;
    hand_->forward_kinematics(q, at, false);
    const HandConfiguration described = hand_->describe(q);
    for (Eigen::Index i = 0; i < at.positions.cols(); ++i)
      EXPECT_LE((described.fingertips[static_cast<std::size_t>(i)] - at.positions.col(i)).norm(),
                1e-9 * std::max(1.0, at.positions.col(i).norm()))
          << "finger " << i;
  }
}

TEST_P(HandConformance, AClosedFormReachesAConfigurationsOwnFingertips) {
  if (!hand_->has_closed_form()) GTEST_SKIP() << "no closed form";
  for (int trial = 0; trial < kConfigurations; ++trial) {
    FingertipKinematics at, reached;
    hand_->forward_kinematics(random_configuration(), at, false);
    const ContactTargets targets{at.positions, at.positions};
    hand_->forward_kinematics(hand_->closed_form_ik(targets), reached, false);
    EXPECT_LE((reached.positions - at.positions).lpNorm<Eigen::Infinity>(), 1e-9 * std::max(1.0, at.positions.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Hands, HandConformance, ::testing::ValuesIn(kHands),
                         [](const auto& info) { return case_name(info.param); });

}  // namespace
}  // namespace reachgrasp
