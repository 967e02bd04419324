// The paper's SAH examples (§4.2, Examples 3-5), run as a user runs them, and their
// results checked independently: joints within the limits of the SAH reference, the
// hand's FK of the reported joints and wrist gives the reported fingertips, every
// fingertip within finger_tolerance of its contact (R within reach_tolerance), and the
// contacts FC by an oracle that
// shares no code with the framework's hull.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp::testing {
namespace {

using nlohmann::json;

constexpr double kDegree = M_PI / 180.0;

class SahExample : public ::testing::TestWithParam<std::string> {};

TEST_P(SahExample, FindsAReachableForceClosureGraspWithAConsistentHand) {
  const auto out = scratch_directory(GetParam());
  const CommandResult run = run_command({"run", paper_experiment(GetParam()), "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const json r = json::parse(read_file(out / "result.json"));
  std::filesystem::remove_all(out);
  ASSERT_EQ(r["status"], "found");
  const json& grasp = r["grasp"];
  const json& hand = grasp["hand"];

  // Joints within the limits of the reference (sah.md), in its order.
  const std::vector<double> joints = hand["joints"];
  ASSERT_EQ(joints.size(), 13u);
  const double lower[13] = {0, -15, -4, 4, -15, -4, 4, -15, -4, 4, -15, -4, 4};
  const double upper[13] = {90, 15, 75, 75, 15, 75, 75, 15, 75, 75, 15, 75, 75};
  for (int j = 0; j < 13; ++j) {
    EXPECT_GE(joints[j], lower[j] * kDegree - 1e-9) << hand["joint_names"][j];
    EXPECT_LE(joints[j], upper[j] * kDegree + 1e-9) << hand["joint_names"][j];
  }

  // FK of the reported wrist, joints and tip angles gives the reported fingertips.
  Eigen::Matrix4d wrist;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) wrist(i, j) = hand["wrist"][i][j];
  const Eigen::Matrix3d rotation = wrist.topLeftCorner<3, 3>();
  EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-9);
  const std::vector<double> tips = hand["tip_angles"];
  ASSERT_EQ(tips.size(), 8u);
  Eigen::VectorXd q(27);
  q.head<3>() = wrist.topRightCorner<3, 1>();
  q.segment<3>(3) = rotation.eulerAngles(2, 1, 0);  // R = Rz Ry Rx
  for (int j = 0; j < 13; ++j) q[6 + j] = joints[j];
  for (int t = 0; t < 8; ++t) q[19 + t] = tips[t];
  const PluginPtr<Hand> sah = PluginLoader({REACHGRASP_PLUGIN_DIR}).load<Hand>("sah");
  FingertipKinematics fk;
  sah->forward_kinematics(q, fk, false);

  const double tolerance = std::stod(r["config"]["search"]["finger_tolerance"].get<std::string>());
  const double mu = r["contact"]["friction"];
  const double rho = r["object"]["torque_scale"];
  Eigen::Matrix3Xd wrenches(3, 8);
  double cost = 0.0;
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = grasp["contacts"][i];
    const Eigen::Vector3d reported(hand["fingertips"][i][0], hand["fingertips"][i][1], hand["fingertips"][i][2]);
    EXPECT_LT((fk.positions.col(i) - reported).norm(), 1e-6) << "finger " << i;
    const Eigen::Vector2d p(r["object"]["points"][k][0], r["object"]["points"][k][1]);
    const Eigen::Vector2d n(r["object"]["normals"][k][0], r["object"]["normals"][k][1]);
    const double distance = (reported - Eigen::Vector3d(p.x(), p.y(), 0.0)).norm();
    EXPECT_LE(distance, tolerance) << "finger " << i << " is " << distance << " mm from contact " << k;
    cost += distance;
    const Eigen::Vector2d t(n.y(), -n.x());
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d f = (n + (e == 0 ? mu : -mu) * t).normalized();
      wrenches.col(2 * i + e) << f, (p.x() * f.y() - p.y() * f.x()) / rho;
    }
  }
  EXPECT_NEAR(cost, grasp["cost"].get<double>(), 1e-6);
  EXPECT_LE(cost, std::stod(r["config"]["search"]["reach_tolerance"].get<std::string>()));
  EXPECT_TRUE(grasp["force_closure"].get<bool>());
  EXPECT_GT(brute_force_epsilon(wrenches), 0.0) << "the contacts are not force closure";
}

INSTANTIATE_TEST_SUITE_P(Paper, SahExample,
                         ::testing::Values("ex3_sah_rectangle", "ex4_sah_ellipse", "ex5_sah_star"));

}  // namespace
}  // namespace reachgrasp::testing
