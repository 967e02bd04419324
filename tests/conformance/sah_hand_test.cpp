// The `sah` hand plugin (Schunk Anthropomorphic Hand, plugins/hands/sah/sah.md): forward
// kinematics against the reference vectors, analytic Jacobians against finite
// differences, limits, describe() and the starting postures.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_loader.hpp"

namespace reachgrasp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr Eigen::Index kVariables = 27;

struct FkRow {
  int id = 0;
  Eigen::VectorXd q;  // 27 variables, identity wrist
  Eigen::Matrix<double, 3, 4> centres, contacts;  // palm frame
};

std::vector<FkRow> read_fk_vectors() {
  std::ifstream file(std::string(REACHGRASP_SOURCE_DIR) + "/tests/data/sah_fk_vectors.csv");
  std::vector<FkRow> rows;
  std::string line;
  if (!std::getline(file, line)) return rows;  // header
  while (std::getline(file, line)) {
    if (line.empty()) continue;
    std::vector<double> values;
    std::stringstream stream(line);
    for (std::string cell; std::getline(stream, cell, ',');) values.push_back(std::stod(cell));
    if (values.size() != 1 + 13 + 8 + 24) {
      ADD_FAILURE() << "bad row: " << line;
      continue;
    }
    FkRow row;
    row.id = static_cast<int>(values[0]);
    row.q = Eigen::VectorXd::Zero(kVariables);
    for (int j = 0; j < 21; ++j) row.q[6 + j] = values[1 + j];
    for (int f = 0; f < 4; ++f)
      for (int k = 0; k < 3; ++k) {
        row.centres(k, f) = values[22 + 6 * f + k];
        row.contacts(k, f) = values[22 + 6 * f + 3 + k];
      }
    rows.push_back(std::move(row));
  }
  return rows;
}

const std::vector<double>& extra(const HandConfiguration& hand, const std::string& name) {
  for (const auto& [key, values] : hand.extras)
    if (key == name) return values;
  static const std::vector<double> none;
  ADD_FAILURE() << "no extra " << name;
  return none;
}

class SahHandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    hand_ = loader_.load<Hand>("sah");
    hand_->variable_bounds(lower_, upper_);
  }

  // Joints and tips uniform within their limits; wrist translation within ±400 mm, Euler
  // angles within ±pi.
  Eigen::VectorXd random_configuration(std::mt19937& rng) const {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd q(kVariables);
    for (Eigen::Index i = 0; i < 3; ++i) q[i] = -400.0 + 800.0 * unit(rng);
    for (Eigen::Index i = 3; i < 6; ++i) q[i] = std::numbers::pi * (2.0 * unit(rng) - 1.0);
    for (Eigen::Index i = 6; i < kVariables; ++i) q[i] = lower_[i] + (upper_[i] - lower_[i]) * unit(rng);
    return q;
  }

  FingerPoints tips(const Eigen::VectorXd& q) const {
    FingertipKinematics k;
    hand_->forward_kinematics(q, k, false);
    return k.positions;
  }
  // The targets a configuration reaches exactly: its fingertips and their normals.
  ContactTargets targets_of(const Eigen::VectorXd& q) const {
    FingertipKinematics k;
    hand_->forward_kinematics(q, k, false);
    return {k.positions, k.normals};
  }

  PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
  PluginPtr<Hand> hand_;
  Eigen::VectorXd lower_, upper_;
};

TEST_F(SahHandTest, Shape) {
  EXPECT_EQ(hand_->finger_count(), 4u);
  EXPECT_EQ(hand_->finger_names(), (std::vector<std::string>{"thumb", "index", "middle", "ring"}));
  EXPECT_EQ(hand_->variable_count(), 27u);
  EXPECT_TRUE(hand_->has_fingertip_normals());
  EXPECT_FALSE(hand_->has_closed_form());
  EXPECT_EQ(hand_->distinct_assignments().size(), 24u);
  EXPECT_FALSE(hand_->validate());
}

TEST_F(SahHandTest, ReproducesFkVectors) {
  const std::vector<FkRow> rows = read_fk_vectors();
  ASSERT_EQ(rows.size(), 12u) << "tests/data/sah_fk_vectors.csv";
  for (const FkRow& row : rows) {
    SCOPED_TRACE("case " + std::to_string(row.id));
    FingertipKinematics k;
    hand_->forward_kinematics(row.q, k, false);
    ASSERT_EQ(k.positions.cols(), 4);
    ASSERT_EQ(k.normals.cols(), 4);
    const HandConfiguration hand = hand_->describe(row.q);
    const std::vector<double>& centres = extra(hand, "sphere_centres");
    ASSERT_EQ(centres.size(), 12u);
    for (int f = 0; f < 4; ++f) {
      SCOPED_TRACE("finger " + std::to_string(f));
      const Eigen::Vector3d centre(centres[3 * f], centres[3 * f + 1], centres[3 * f + 2]);
      EXPECT_LE((k.positions.col(f) - row.contacts.col(f)).norm(), 1e-5) << k.positions.col(f).transpose();
      EXPECT_LE((centre - row.centres.col(f)).norm(), 1e-5) << centre.transpose();
      const Eigen::Vector3d normal = (row.contacts.col(f) - row.centres.col(f)) / 10.0;
      EXPECT_LE((k.normals.col(f) - normal).norm(), 2e-6) << k.normals.col(f).transpose();
      EXPECT_NEAR(k.normals.col(f).norm(), 1.0, 1e-12);
    }
  }
}

TEST_F(SahHandTest, AnalyticJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(20240611);
  const double h = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Eigen::VectorXd q = random_configuration(rng);
    FingertipKinematics k;
    hand_->forward_kinematics(q, k, true);
    ASSERT_EQ(k.position_jacobian.rows(), 12);
    ASSERT_EQ(k.position_jacobian.cols(), kVariables);
    ASSERT_EQ(k.normal_jacobian.rows(), 12);
    ASSERT_EQ(k.normal_jacobian.cols(), kVariables);
    Eigen::MatrixXd dp(12, kVariables), dn(12, kVariables);
    for (Eigen::Index v = 0; v < kVariables; ++v) {
      Eigen::VectorXd plus = q, minus = q;
      plus[v] += h;
      minus[v] -= h;
      FingertipKinematics kp, km;
      hand_->forward_kinematics(plus, kp, false);
      hand_->forward_kinematics(minus, km, false);
      dp.col(v) = (kp.positions - km.positions).reshaped() / (2.0 * h);
      dn.col(v) = (kp.normals - km.normals).reshaped() / (2.0 * h);
    }
    for (Eigen::Index v = 0; v < kVariables; ++v)
      for (Eigen::Index r = 0; r < 12; ++r) {
        EXPECT_NEAR(k.position_jacobian(r, v), dp(r, v), 1e-5 * std::max(1.0, std::abs(dp(r, v))))
            << "d position row " << r << " / d q" << v;
        EXPECT_NEAR(k.normal_jacobian(r, v), dn(r, v), 1e-5 * std::max(1.0, std::abs(dn(r, v))))
            << "d normal row " << r << " / d q" << v;
      }
    // The fingers move independently: finger f's rows depend only on its own variables.
    for (Eigen::Index f = 0; f < 4; ++f)
      for (Eigen::Index v = 6; v < kVariables; ++v) {
        const bool own = v >= 19 ? (v - 19) / 2 == f : (v <= 9 ? f == 0 : (v - 10) / 3 + 1 == f);
        if (!own) EXPECT_EQ(k.position_jacobian.middleRows<3>(3 * f).col(v).norm(), 0.0) << f << " " << v;
      }
  }
}

// The collision bodies: the fingertip sphere of each finger sits behind its contact
// (centre = contact − 10 · normal, sah.md), the phalanx capsules run joint to joint, and
// the pose Jacobians (the reference point a and the angular velocity, from which every
// other point's velocity follows) match finite differences of both capsule ends.
TEST_F(SahHandTest, CollisionBodiesFollowTheChainAndTheirJacobiansMatchFiniteDifferences) {
  const std::vector<CollisionBody> bodies = hand_->collision_bodies();
  ASSERT_EQ(bodies.size(), 18u);
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Eigen::VectorXd q = random_configuration(rng);
    BodyPoses poses;
    hand_->body_poses(q, poses, true);
    ASSERT_EQ(poses.poses.size(), bodies.size());
    ASSERT_EQ(poses.jacobian.rows(), 6 * 18);
    ASSERT_EQ(poses.jacobian.cols(), kVariables);
    FingertipKinematics k;
    hand_->forward_kinematics(q, k, false);
    int tips = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (!bodies[b].fingertip) continue;
      ++tips;
      const auto f = static_cast<Eigen::Index>(bodies[b].finger);
      EXPECT_EQ(bodies[b].shape, BodyShape::sphere);
      EXPECT_DOUBLE_EQ(bodies[b].radius, 10.0);
      EXPECT_LT((poses.poses[b].a - (k.positions.col(f) - 10.0 * k.normals.col(f))).norm(), 2e-5) << bodies[b].name;
    }
    EXPECT_EQ(tips, 4);
    for (Eigen::Index v = 0; v < kVariables; ++v) {
      Eigen::VectorXd plus = q, minus = q;
      plus[v] += h;
      minus[v] -= h;
      BodyPoses p, m;
      hand_->body_poses(plus, p, false);
      hand_->body_poses(minus, m, false);
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        const Eigen::Vector3d da = (p.poses[b].a - m.poses[b].a) / (2.0 * h);
        const Eigen::Vector3d db = (p.poses[b].b - m.poses[b].b) / (2.0 * h);
        const Eigen::Vector3d ja = poses.jacobian.block<3, 1>(6 * static_cast<Eigen::Index>(b), v);
        const Eigen::Vector3d w = poses.jacobian.block<3, 1>(6 * static_cast<Eigen::Index>(b) + 3, v);
        const Eigen::Vector3d jb = ja + w.cross(poses.poses[b].b - poses.poses[b].a);
        EXPECT_LT((da - ja).norm(), 1e-4 * std::max(1.0, da.norm())) << bodies[b].name << " a / d q" << v;
        EXPECT_LT((db - jb).norm(), 1e-4 * std::max(1.0, db.norm())) << bodies[b].name << " b / d q" << v;
      }
    }
  }
}

TEST_F(SahHandTest, BoundsAreTheReferenceLimits) {
  ASSERT_EQ(lower_.size(), kVariables);
  ASSERT_EQ(upper_.size(), kVariables);
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isinf(lower_[i]) && lower_[i] < 0) << i;
    EXPECT_TRUE(std::isinf(upper_[i]) && upper_[i] > 0) << i;
  }
  const auto expect = [&](Eigen::Index i, double lo_deg, double hi_deg) {
    EXPECT_NEAR(lower_[i], lo_deg * kDeg, 1e-12) << "q" << i;
    EXPECT_NEAR(upper_[i], hi_deg * kDeg, 1e-12) << "q" << i;
  };
  expect(6, 0, 90);     // thumb_rot
  expect(7, -15, 15);   // thumb_abd
  expect(8, -4, 75);    // thumb_f1
  expect(9, 4, 75);     // thumb_f2
  expect(10, -15, 15);  // index_abd
  expect(14, -4, 75);   // middle_f1
  expect(18, 4, 75);    // ring_f2
  expect(19, -35, 35);  // thumb tip1
  expect(20, -15, 80);  // thumb tip2
  expect(25, -35, 35);  // ring tip1
  expect(26, -15, 80);  // ring tip2
}

TEST_F(SahHandTest, DescribeMatchesForwardKinematics) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    Eigen::VectorXd q = random_configuration(rng);
    const HandConfiguration hand = hand_->describe(q);
    EXPECT_EQ(hand.joint_names,
              (std::vector<std::string>{"thumb_rot", "thumb_abd", "thumb_f1", "thumb_f2", "index_abd", "index_f1",
                                        "index_f2", "middle_abd", "middle_f1", "middle_f2", "ring_abd", "ring_f1",
                                        "ring_f2"}));
    ASSERT_EQ(hand.joints.size(), 13u);
    for (int j = 0; j < 13; ++j) EXPECT_EQ(hand.joints[j], q[6 + j]) << j;
    const std::vector<double>& tip_angles = extra(hand, "tip_angles");
    ASSERT_EQ(tip_angles.size(), 8u);
    for (int j = 0; j < 8; ++j) EXPECT_EQ(tip_angles[j], q[19 + j]) << j;

    ASSERT_TRUE(hand.wrist.has_value());
    const Eigen::Matrix4d& w = *hand.wrist;
    const Eigen::Matrix3d r = w.topLeftCorner<3, 3>();
    EXPECT_LE((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_EQ(w.row(3), Eigen::RowVector4d(0, 0, 0, 1));
    EXPECT_LE((w.topRightCorner<3, 1>() - q.head<3>()).norm(), 1e-12);
    const Eigen::Matrix3d expected_r = (Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
    EXPECT_LE((r - expected_r).norm(), 1e-12);

    FingertipKinematics object_frame, palm_frame;
    hand_->forward_kinematics(q, object_frame, false);
    Eigen::VectorXd palm_q = q;
    palm_q.head<6>().setZero();
    hand_->forward_kinematics(palm_q, palm_frame, false);
    ASSERT_EQ(hand.fingertips.size(), 4u);
    const std::vector<double>& centres = extra(hand, "sphere_centres");
    ASSERT_EQ(centres.size(), 12u);
    ASSERT_EQ(hand.links.size(), 5u);
    for (int f = 0; f < 4; ++f) {
      const Eigen::Vector3d mapped = r * palm_frame.positions.col(f) + w.topRightCorner<3, 1>();
      EXPECT_LE((mapped - object_frame.positions.col(f)).norm(), 1e-9) << f;
      EXPECT_LE((r * palm_frame.normals.col(f) - object_frame.normals.col(f)).norm(), 1e-12) << f;
      EXPECT_LE((hand.fingertips[f] - object_frame.positions.col(f)).norm(), 1e-12) << f;
      const Eigen::Vector3d centre(centres[3 * f], centres[3 * f + 1], centres[3 * f + 2]);
      // The contact is on the sphere (radius 10), along the outward normal.
      EXPECT_LE((centre + 10.0 * object_frame.normals.col(f) - object_frame.positions.col(f)).norm(), 2e-5) << f;
      // A finger's polyline: wrist origin ... sphere centre.
      const auto& link = hand.links[f];
      ASSERT_GE(link.size(), 5u);
      EXPECT_LE((link.front() - q.head<3>()).norm(), 1e-12);
      EXPECT_LE((link.back() - centre).norm(), 1e-12);
      // Link lengths 67.8, 30, 29.5 between the joints and the centre (rigid transform).
      const std::size_t n = link.size();
      // (The thumb's base frame, printed in sah.md to 5 digits, is orthonormal to ~4e-7.)
      const double tolerance = f == 0 ? 1e-4 : 1e-9;
      EXPECT_NEAR((link[n - 4] - link[n - 3]).norm(), 67.8, tolerance) << f;
      EXPECT_NEAR((link[n - 3] - link[n - 2]).norm(), 30.0, tolerance) << f;
      EXPECT_NEAR((link[n - 2] - link[n - 1]).norm(), 29.5, tolerance) << f;
    }
  }
}

// The worst fingertip distance of the best starting posture for `targets`, checking
// every posture against the bounds on the way.
double best_start_error(const Hand& hand, const ContactTargets& targets, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper) {
  const std::vector<Eigen::VectorXd> postures = hand.starting_postures(targets);
  EXPECT_GE(postures.size(), 8u);
  EXPECT_LE(postures.size(), 13u);
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::VectorXd& p : postures) {
    EXPECT_EQ(p.size(), kVariables);
    if (p.size() != kVariables) continue;
    EXPECT_TRUE(p.allFinite());
    EXPECT_TRUE((p.array() >= lower.array()).all() && (p.array() <= upper.array()).all());
    EXPECT_TRUE(p.tail<8>().isZero());  // tip angles 0
    FingertipKinematics k;
    hand.forward_kinematics(p, k, false);
    best = std::min(best, (k.positions - targets.points).colwise().norm().maxCoeff());
  }
  return best;
}

TEST_F(SahHandTest, StartingPosturesAreWithinBoundsAndFitTheTargets) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-5.0 * kDeg, 5.0 * kDeg);
  ContactTargets first_targets;
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    // Targets: fingertips of a configuration near one of the starting postures (joints
    // and tip angles moved by up to 5°), under a random wrist.
    ContactTargets seed_targets;
    seed_targets.points = tips(random_configuration(rng));
    seed_targets.normals = seed_targets.points;
    const std::vector<Eigen::VectorXd> seeds = hand_->starting_postures(seed_targets);
    ASSERT_FALSE(seeds.empty());
    Eigen::VectorXd q = seeds[std::uniform_int_distribution<std::size_t>(0, seeds.size() - 1)(rng)];
    q.head<6>() = random_configuration(rng).head<6>();
    for (Eigen::Index i = 6; i < kVariables; ++i) q[i] = std::clamp(q[i] + jitter(rng), lower_[i], upper_[i]);
    FingertipKinematics k;
    hand_->forward_kinematics(q, k, false);
    const ContactTargets targets{k.positions, k.normals};
    if (trial == 0) first_targets = targets;
    const double best = best_start_error(*hand_, targets, lower_, upper_);
    EXPECT_LT(best, 30.0) << "best starting posture: worst fingertip " << best << " mm from its target";
  }

  // Targets of configurations anywhere within the limits (often far from any natural
  // posture): still a few tens of mm for the median case.
  std::vector<double> errors;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(rng);
    errors.push_back(best_start_error(*hand_, targets_of(q), lower_, upper_));
  }
  std::nth_element(errors.begin(), errors.begin() + 25, errors.end());
  EXPECT_LT(errors[25], 50.0) << "median over random configurations";

  // A target set made by a starting posture itself (any wrist, the Euler singularity
  // q4 = ±90° included) is fitted exactly: its contacts and sphere centres.
  {
    ContactTargets seed;
    seed.points = tips(random_configuration(rng));
    seed.normals = seed.points;
    int index = 0;
    for (const Eigen::VectorXd& posture : hand_->starting_postures(seed)) {
      Eigen::VectorXd q = posture;
      q.head<6>() = random_configuration(rng).head<6>();
      if (index % 3 == 1) q[4] = std::numbers::pi / 2;
      if (index % 3 == 2) q[4] = -std::numbers::pi / 2;
      ++index;
      SCOPED_TRACE("posture " + std::to_string(index - 1));
      const ContactTargets targets = targets_of(q);
      const std::vector<Eigen::VectorXd> again = hand_->starting_postures(targets);
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::VectorXd& p : again) best = std::min(best, (tips(p) - targets.points).colwise().norm().maxCoeff());
      EXPECT_LT(best, 1e-4);  // not 0: the printed thumb constants make its normal differ from (contact − centre) / 10 by ~4e-7
    }
  }

  // Deterministic: the same targets give the same list, in the same order.
  const std::vector<Eigen::VectorXd> a = hand_->starting_postures(first_targets);
  const std::vector<Eigen::VectorXd> b = hand_->starting_postures(first_targets);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
  // ... and the joint parts are a fixed set, whatever the targets.
  ContactTargets other = first_targets;
  other.points.row(0).array() += 50.0;
  const std::vector<Eigen::VectorXd> c = hand_->starting_postures(other);
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(c[i].tail<21>(), a[i].tail<21>()) << i;
}

}  // namespace
}  // namespace reachgrasp
