// The urdf hand plugin against hands/sah (issue 13): the SAH written as a URDF
// (hands/sah/sah.urdf, with hands/sah/hand.ini) has hands/sah's variables, and at random
// configurations the same fingertips, normals, Jacobians and collision bodies, to 1e-9 mm
// — hands/sah with rigid_thumb = true, the exact 35° thumb frame a URDF gives; against
// sah.md's printed 5-digit sin/cos (the default) the thumb differs by < 6e-4 mm.
#include <cmath>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "conformance.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "urdf_hands.hpp"

namespace reachgrasp {
namespace {

class UrdfSah : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!conformance::plugin_built("hand", "urdf")) GTEST_SKIP() << "hand plugin 'urdf' is not built";
    urdf_ = testing::load_urdf_hand(loader_, "sah");
    sah_ = loader_.load<Hand>("sah");
    const auto problem = configure_plugin_options(*sah_, {{"rigid_thumb", "true"}});
    ASSERT_FALSE(problem) << problem->key << ": " << problem->message;
    printed_ = loader_.load<Hand>("sah");
    ASSERT_FALSE(configure_plugin_options(*printed_, {}));
  }

  PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
  PluginPtr<Hand> urdf_, sah_, printed_;
};

TEST_F(UrdfSah, HasTheVariablesAndBoundsOfHandsSah) {
  ASSERT_EQ(urdf_->variable_count(), sah_->variable_count());
  ASSERT_EQ(urdf_->finger_names(), sah_->finger_names());
  Eigen::VectorXd lu, uu, ls, us;
  urdf_->variable_bounds(lu, uu);
  sah_->variable_bounds(ls, us);
  for (Eigen::Index k = 0; k < lu.size(); ++k) {
    EXPECT_EQ(lu[k], ls[k]) << "variable " << k;
    EXPECT_EQ(uu[k], us[k]) << "variable " << k;
  }
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(27);
  EXPECT_EQ(urdf_->describe(q).joint_names, sah_->describe(q).joint_names);
}

TEST_F(UrdfSah, FingertipsNormalsAndJacobiansMatchHandsSahOn1000Configurations) {
  std::mt19937_64 random(2026);
  double worst_position = 0.0, worst_normal = 0.0, worst_printed = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q = conformance::random_configuration(*sah_, {200.0, 200.0, 200.0, M_PI}, random);
    FingertipKinematics u, s, p;
    urdf_->forward_kinematics(q, u, true);
    sah_->forward_kinematics(q, s, true);
    printed_->forward_kinematics(q, p, false);
    worst_position = std::max(worst_position, (u.positions - s.positions).cwiseAbs().maxCoeff());
    worst_normal = std::max(worst_normal, (u.normals - s.normals).cwiseAbs().maxCoeff());
    worst_printed = std::max(worst_printed, (u.positions - p.positions).colwise().norm().maxCoeff());
    ASSERT_LE((u.position_jacobian - s.position_jacobian).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
    { Eigen::MatrixXd d = (u.normal_jacobian - s.normal_jacobian).cwiseAbs(); Eigen::Index r, c; double m = d.maxCoeff(&r, &c);
    ASSERT_LE(m, 1e-12) << "trial " << trial << " row " << r << " col " << c << " " << u.normal_jacobian(r, c) << " vs " << s.normal_jacobian(r, c); }
  }
  EXPECT_LE(worst_position, 1e-9);  // mm
  EXPECT_LE(worst_normal, 1e-12);
  EXPECT_LE(worst_printed, 6e-4);   // the printed thumb frame (mm)
  std::cout << "[ urdf ] SAH: largest fingertip difference " << worst_position << " mm, normal " << worst_normal
            << "; against the printed thumb frame " << worst_printed << " mm\n";
}

TEST_F(UrdfSah, CollisionBodiesMatchHandsSah) {
  const std::vector<CollisionBody> ub = urdf_->collision_bodies(), sb = sah_->collision_bodies();
  ASSERT_EQ(ub.size(), sb.size());
  for (std::size_t k = 0; k < ub.size(); ++k) {
    EXPECT_EQ(ub[k].shape, sb[k].shape) << sb[k].name;
    EXPECT_EQ(ub[k].finger, sb[k].finger) << sb[k].name;
    EXPECT_EQ(ub[k].fingertip, sb[k].fingertip) << sb[k].name;
    EXPECT_NEAR(ub[k].radius, sb[k].radius, 1e-12) << sb[k].name;
    EXPECT_LE((ub[k].half_extents - sb[k].half_extents).norm(), 1e-12) << sb[k].name;
  }
  std::mt19937_64 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = conformance::random_configuration(*sah_, {200.0, 200.0, 200.0, M_PI}, random);
    BodyPoses u, s;
    urdf_->body_poses(q, u, true);
    sah_->body_poses(q, s, true);
    for (std::size_t k = 0; k < ub.size(); ++k) {
      EXPECT_LE((u.poses[k].a - s.poses[k].a).norm(), 1e-9) << sb[k].name;
      EXPECT_LE((u.poses[k].b - s.poses[k].b).norm(), 1e-9) << sb[k].name;
      if (sb[k].shape == BodyShape::box) EXPECT_LE((u.poses[k].rotation - s.poses[k].rotation).norm(), 1e-12);
    }
    ASSERT_LE((u.jacobian - s.jacobian).cwiseAbs().maxCoeff(), 1e-9) << "trial " << trial;
  }
}

// A fixed wrist (key `wrist`) is the free wrist at that pose: the same fingertips, and the
// Jacobian's columns of the joints and tip angles.
TEST_F(UrdfSah, AFixedWristIsTheFreeWristAtThatPose) {
  const PluginPtr<Hand> fixed = testing::load_urdf_hand(loader_, "sah", {{"wrist", "10 -20 30 40 -25 15"}});
  ASSERT_EQ(fixed->variable_count(), urdf_->variable_count() - 6);
  std::mt19937_64 random(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd joints = conformance::random_configuration(*fixed, {M_PI}, random);
    Eigen::VectorXd q(27);
    q << 10.0, -20.0, 30.0, 40.0 * M_PI / 180.0, -25.0 * M_PI / 180.0, 15.0 * M_PI / 180.0, joints;
    FingertipKinematics f, u;
    fixed->forward_kinematics(joints, f, true);
    urdf_->forward_kinematics(q, u, true);
    ASSERT_LE((f.positions - u.positions).cwiseAbs().maxCoeff(), 1e-9);
    ASSERT_LE((f.normals - u.normals).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LE((f.position_jacobian - u.position_jacobian.rightCols(21)).cwiseAbs().maxCoeff(), 1e-9);
  }
}

}  // namespace
}  // namespace reachgrasp
