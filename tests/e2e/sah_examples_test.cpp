// The paper's SAH examples (§4.2, Examples 3-5), run as a user runs them, and their
// results checked with geometry of this test's own (tests/framework/sah_reference.hpp,
// written from sah.md): the fingertips recomputed from the reported wrist, joints and
// tip angles equal the reported ones; every check of the reachability criterion holds
// for that recomputed hand against the object read as a prism of the reported
// thickness (no plugin or framework check is asked); the walk ran past its first box
// (more than one ICRS, as in the paper, which walked 32 to 65); and the contacts are FC by an oracle that shares no code with the
// framework's hull.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "sah_reference.hpp"
#include "spatial_result.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp::testing {
namespace {

using nlohmann::json;
using Eigen::Vector2d;
using Eigen::Vector3d;
namespace ref = sah;

constexpr double kDegree = M_PI / 180.0;

double config_number(const json& r, const char* key) { return r["config"]["search"][key].get<double>(); }

// The configuration a result reports, and what it does against the test's own solid of
// the object (solid_of: a prism, a primitive or the reported mesh).
ref::Measures recompute(const json& r, ref::Configuration& c) {
  const json& hand = r["grasp"]["hand"];
  // The exact thumb frame: the SAH's URDF (hands/sah) or hands/sah with rigid_thumb.
  const json& keys = r["config"]["hand"];
  c.rigid_thumb = keys.value("plugin", "") == "urdf" || keys.value("rigid_thumb", false);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) c.wrist(i, j) = hand["wrist"][i][j];
  for (int j = 0; j < 13; ++j) c.joints[static_cast<std::size_t>(j)] = hand["joints"][j];
  for (int t = 0; t < 8; ++t) c.tips[static_cast<std::size_t>(t)] = hand["tip_angles"][t];
  const ref::Solid solid = solid_of(r);
  std::array<Vector3d, 4> points, normals;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t k = r["grasp"]["contacts"][i];
    points[i] = vector_at(r["object"]["points"], k);
    normals[i] = vector_at(r["object"]["normals"], k);
  }
  return ref::measure(c, points, normals, &solid);
}

// Every check of the criterion on a reported SAH grasp, with this test's own geometry,
// and the contacts force closure by the independent oracle.
void expect_executable(const json& r) {
  const json& grasp = r["grasp"];
  const json& hand = grasp["hand"];

  // Joints and tip angles within the limits of the reference (sah.md), in its order.
  const std::vector<double> joints = hand["joints"];
  ASSERT_EQ(joints.size(), 13u);
  const double lower[13] = {0, -15, -4, 4, -15, -4, 4, -15, -4, 4, -15, -4, 4};
  const double upper[13] = {90, 15, 75, 75, 15, 75, 75, 15, 75, 75, 15, 75, 75};
  for (int j = 0; j < 13; ++j) {
    EXPECT_GE(joints[j], lower[j] * kDegree - 1e-9) << hand["joint_names"][j];
    EXPECT_LE(joints[j], upper[j] * kDegree + 1e-9) << hand["joint_names"][j];
  }
  const std::vector<double> tips = hand["tip_angles"];
  ASSERT_EQ(tips.size(), 8u);
  for (std::size_t t = 0; t < 8; ++t) {
    EXPECT_GE(tips[t], (t % 2 ? -15.0 : -35.0) * kDegree - 1e-9) << "tip angle " << t;
    EXPECT_LE(tips[t], (t % 2 ? 80.0 : 35.0) * kDegree + 1e-9) << "tip angle " << t;
  }

  ref::Configuration c;
  const ref::Measures got = recompute(r, c);
  const auto fingers = ref::fingers(c);
  const Eigen::Matrix3d rotation = c.wrist.topLeftCorner<3, 3>();
  EXPECT_LT((rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(rotation.determinant(), 1.0, 1e-9);
  for (int i = 0; i < 4; ++i) {
    const Vector3d reported(hand["fingertips"][i][0], hand["fingertips"][i][1], hand["fingertips"][i][2]);
    EXPECT_LT((fingers[static_cast<std::size_t>(i)].contact - reported).norm(), 1e-6) << "finger " << i;
  }

  const double finger_tolerance = config_number(r, "finger_tolerance");
  EXPECT_LE(got.worst_distance, finger_tolerance) << "a fingertip is off its contact";
  EXPECT_LE(got.worst_centre, finger_tolerance) << "a sphere centre is off the second target p - r n";
  EXPECT_LE(got.cost, config_number(r, "reach_tolerance"));
  EXPECT_NEAR(got.cost, grasp["cost"].get<double>(), 1e-6);
  EXPECT_LE(got.worst_angle_deg, config_number(r, "normal_tolerance")) << "a fingertip presses sideways";
  EXPECT_LE(got.deepest_tip, config_number(r, "penetration_tolerance") + 1e-9) << "a fingertip is inside the object";
  EXPECT_GE(got.link_clearance, 0.0) << "a link is inside the object";
  EXPECT_GE(got.palm_clearance, 0.0) << "the palm is inside the object";
  EXPECT_GE(got.tip_gap, 0.0) << "two fingertip spheres intersect";
  EXPECT_GE(got.finger_clearance, 0.0) << "two fingers intersect";
  // ... and the report agrees.
  EXPECT_TRUE(grasp["reachable"].get<bool>());
  EXPECT_EQ(grasp["reach"]["failed"], "");
  EXPECT_TRUE(grasp["reach"]["hand"]["collision_free"].get<bool>());

  EXPECT_TRUE(grasp["force_closure"].get<bool>());
  if (r["object"]["dimension"] == 3) {
    EXPECT_GT(brute_force_epsilon_6d(wrenches_of(r, grasp["contacts"])), 0.0) << "the contacts are not force closure";
    return;
  }
  const double mu = r["contact"]["friction"];
  const double rho = r["object"]["torque_scale"];
  Eigen::Matrix3Xd wrenches(3, 8);
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = grasp["contacts"][i];
    const Vector2d p(r["object"]["points"][k][0], r["object"]["points"][k][1]);
    const Vector2d n(r["object"]["normals"][k][0], r["object"]["normals"][k][1]);
    const Vector2d t(n.y(), -n.x());
    for (int e = 0; e < 2; ++e) {
      const Vector2d f = (n + (e == 0 ? mu : -mu) * t).normalized();
      wrenches.col(2 * i + e) << f, (p.x() * f.y() - p.y() * f.x()) / rho;
    }
  }
  EXPECT_GT(brute_force_epsilon(wrenches), 0.0) << "the contacts are not force closure";
}

class SahExample : public ::testing::TestWithParam<std::string> {};

TEST_P(SahExample, WalksToAGraspTheRealHandCanExecute) {
  const RunOutcome run = run_experiment(paper_experiment(GetParam()), {}, GetParam());
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  EXPECT_GT(r["search"]["icrs"].size(), 1u) << "found at the start or inside the first box: the walk was not exercised";
  expect_executable(r);
  EXPECT_EQ(run.figure.find("class=\"body violation\""), std::string::npos) << "the figure marks a violation";
  EXPECT_NE(run.figure.find("class=\"body\""), std::string::npos) << "the figure draws no collision body";
  std::cout << "[ sah ] " << GetParam() << ": " << r["search"]["icrs"].size() << " ICRS, "
            << r["search"]["evaluations"] << " IK calls, " << r["search"]["ik_solves"] << " local solves, "
            << r["timing"]["total"].get<double>() << " s" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Paper, SahExample,
                         ::testing::Values("ex3_sah_rectangle", "ex4_sah_ellipse", "ex5_sah_star"));

// The SAH in 3-D (experiments/3d/*_sah.ini): a sphere, a box and a cylinder, with the same
// checks against the primitive of the experiment's own keys, and two meshes that are not
// convex (a torus, an L-block) against the reported mesh itself.
class SahSpatialExample : public ::testing::TestWithParam<std::string> {};

TEST_P(SahSpatialExample, WalksToAGraspTheRealHandCanExecute) {
  const RunOutcome run =
      run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/" + GetParam() + ".ini", {}, GetParam());
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  EXPECT_GT(r["search"]["icrs"].size(), 1u) << "found at the start or inside the first box: the walk was not exercised";
  expect_executable(r);
  std::cout << "[ sah ] " << GetParam() << ": " << r["search"]["icrs"].size() << " ICRS, " << r["search"]["evaluations"]
            << " IK calls, " << r["timing"]["total"].get<double>() << " s" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Spatial, SahSpatialExample,
                         ::testing::Values("sphere_sah", "box_sah", "cylinder_sah", "torus_sah", "l_block_sah"));

// The scanned YCB objects with the SAH and only [object] and [hand] (experiments/ycb): a
// grasp found within a minute (experiments/bench/ycb_defaults.ini measures the rate and
// speed at 10 s) that this test's own geometry finds executable against the reported mesh
// itself, not its hull.
class SahYcb : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(SahYcb, FindsAGraspTheRealHandCanExecuteOnTheScanItself) {
  const auto& [object, seed] = GetParam();
  const std::string name = object + "_sah";
  const RunOutcome run = run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/ycb/" + name + ".ini",
                                        {"--set", "search.seed=" + std::to_string(seed), "--set", "search.max_seconds=60"},
                                        name + std::to_string(seed));
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  EXPECT_NE(r["object"]["description"].get<std::string>().find("its solid is the mesh itself"), std::string::npos);
  expect_executable(r);
}

INSTANTIATE_TEST_SUITE_P(Scans, SahYcb,
                         ::testing::Combine(::testing::Values("mustard", "drill", "banana"), ::testing::Values(1)),
                         [](const auto& info) { return std::get<0>(info.param) + "_" + std::to_string(std::get<1>(info.param)); });

// A grasp that needs a concavity: on a mug of this project's making (experiments/3d/
// mug_sah.ini), the SAH finds a grasp with a fingertip inside the cup, which this test's
// geometry finds executable against the mesh itself. The mug's convex hull holds the
// cylinder of the cup's outer wall, so that fingertip would be inside the hull by more than
// its radius: refused there. With solid = hull, the search's grasp has no contact inside.
TEST(SahMug, AFingerInsideTheCupIsExecutableOnTheMeshAndOutOfBoundsOfItsHull) {
  const std::string file = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/mug_sah.ini";
  const RunOutcome run = run_experiment(file, {}, "mug_sah");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  expect_executable(r);
  // The cup's axis: the centre of its rim, the highest vertices (the handle is lower).
  const json& points = r["object"]["points"];
  double top = -INFINITY, bottom = INFINITY;
  for (std::size_t k = 0; k < points.size(); ++k)
    top = std::max(top, vector_at(points, k).z()), bottom = std::min(bottom, vector_at(points, k).z());
  Vector3d axis = Vector3d::Zero();
  int rim = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (vector_at(points, k).z() > top - 1e-6) axis += vector_at(points, k), ++rim;
  axis /= rim;
  const auto in_cup = [&](const Vector3d& x, double margin) {
    const Vector3d radial(x.x() - axis.x(), x.y() - axis.y(), 0.0);
    return radial.norm() < 55.0 - margin && x.z() < top - margin && x.z() > bottom + 5.0 + margin;  // the cavity
  };
  int tips_inside = 0;
  const json& centres = r["grasp"]["hand"]["sphere_centres"];
  for (std::size_t i = 0; i < 4; ++i) {
    const Vector3d centre(centres[3 * i], centres[3 * i + 1], centres[3 * i + 2]);
    tips_inside += in_cup(centre, 0.0);  // in the cavity, so inside the hull by more than 10 mm
  }
  EXPECT_GE(tips_inside, 1) << "no fingertip in the cup";
  const RunOutcome hull = run_experiment(file, {"--set", "object.solid=hull"}, "mug_sah_hull");
  ASSERT_EQ(hull.command.exit_code, 0) << hull.command.err;
  for (const json& k : hull.result["grasp"]["contacts"])
    EXPECT_FALSE(in_cup(vector_at(points, k), -0.5)) << "contact " << k << " is inside the cup";
}

// An object on a table (experiments/ycb/mustard_table_sah.ini): the SAH grasps the mustard
// bottle standing on the plane z under its lowest point. By this test's own geometry: the
// plane is under the lowest vertex; the contacts the result excludes are exactly those
// where the fingertip sphere tangent at the contact (centre p − r n) would come within the
// clearance of the plane, the underside among them, and no contact of the grasp is one;
// every body of the hand recomputed from the reported joints is above the plane, and the
// grasp is executable on the scan itself. `check` refuses a grasp with a contact on the
// base, naming the plane, and the figure draws it.
TEST(SahTable, NoContactOnTheUndersideAndEveryBodyAboveThePlane) {
  const std::string file = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/ycb/mustard_table_sah.ini";
  const RunOutcome run = run_experiment(file, {}, "mustard_table_sah");
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err << run.command.out;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found");
  const json& points = r["object"]["points"];
  const json& normals = r["object"]["normals"];
  double lowest = INFINITY;
  std::size_t base = 0;
  for (std::size_t k = 0; k < points.size(); ++k) lowest = std::min(lowest, vector_at(points, k).z());
  const json& plane = r["environment"]["plane"];
  EXPECT_EQ(plane["normal"], json::array({0.0, 0.0, 1.0}));
  EXPECT_NEAR(plane["offset"].get<double>(), -lowest, 1e-9);
  const double clearance = plane["clearance"];
  const auto tip_lowest = [&](std::size_t k) {  // the tangent fingertip sphere's lowest point, above the plane
    return (vector_at(points, k) - ref::kTipRadius * vector_at(normals, k)).z() - ref::kTipRadius - lowest;
  };
  std::size_t excluded = 0, underside = 0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    excluded += tip_lowest(k) < clearance;
    if (vector_at(points, k).z() - lowest < 5.0 && vector_at(normals, k).z() > 0.5) {  // faces the table
      ++underside;
      EXPECT_LT(tip_lowest(k), clearance) << "vertex " << k << " of the underside is not excluded";
    }
    base += vector_at(points, k).z() == lowest;
  }
  EXPECT_GT(underside, 100u);
  EXPECT_EQ(plane["excluded_contacts"], json::array({excluded, excluded, excluded, excluded}));
  for (const json& k : r["grasp"]["contacts"]) EXPECT_GE(tip_lowest(k), clearance) << "contact " << k;

  ref::Configuration c;
  recompute(r, c);
  const std::vector<double> heights = ref::body_heights(c, Vector3d::UnitZ(), -lowest);
  const double least = *std::min_element(heights.begin(), heights.end());
  EXPECT_GE(least, 0.0) << "a body of the hand is below the table";
  EXPECT_EQ(r["grasp"]["reach"]["checks"]["environment"], "pass");
  EXPECT_NEAR(r["grasp"]["reach"]["hand"]["environment_clearance"].get<double>(), least, 1e-6);
  expect_executable(r);
  EXPECT_NE(run.figure.find("class=\"support-plane\""), std::string::npos);

  std::size_t bottom = 0;
  for (std::size_t k = 0; k < points.size(); ++k)
    if (vector_at(points, k).z() == lowest) bottom = k;
  const std::vector<std::size_t> contacts = r["grasp"]["contacts"];
  const std::string on_base = std::to_string(bottom) + "," + std::to_string(contacts[1]) + "," +
                              std::to_string(contacts[2]) + "," + std::to_string(contacts[3]);
  const CommandResult check = run_command({"check", file, "--contacts", on_base});
  const json verdict = json::parse(check.out);
  EXPECT_FALSE(verdict["contacts_compatible"].get<bool>()) << check.out;
  EXPECT_NE(verdict["contacts_message"].get<std::string>().find("support plane"), std::string::npos) << check.out;
  EXPECT_GE(base, 1u);
}

// The SAH written as a URDF (hands/sah), run by the urdf plugin, walks to the grasp
// hands/sah walks to: the same status and contacts as hands/sah with the same exact
// thumb frame (rigid_thumb; with sah.md's printed one, ex5 ends 1-4 points away), and a
// grasp this test's own geometry finds executable.
class UrdfSahExample : public ::testing::TestWithParam<std::string> {};

TEST_P(UrdfSahExample, GivesTheStatusAndContactsOfHandsSah) {
  const RunOutcome urdf = run_experiment(
      paper_experiment(GetParam()), {"--set", "hand.plugin=urdf", "--set", "hand.include=../../hands/sah/hand.ini"},
      GetParam() + "_urdf");
  ASSERT_EQ(urdf.command.exit_code, 0) << urdf.command.err << urdf.command.out;
  const RunOutcome sah = run_experiment(paper_experiment(GetParam()), {"--set", "hand.rigid_thumb=true"}, GetParam());
  ASSERT_EQ(sah.command.exit_code, 0) << sah.command.err << sah.command.out;
  EXPECT_EQ(urdf.result["status"], sah.result["status"]);
  EXPECT_EQ(urdf.result["grasp"]["contacts"], sah.result["grasp"]["contacts"]);
  EXPECT_EQ(urdf.result["search"]["icrs"].size(), sah.result["search"]["icrs"].size());
  expect_executable(urdf.result);
  std::cout << "[ urdf ] " << GetParam() << ": " << urdf.result["search"]["icrs"].size() << " ICRS, search "
            << urdf.result["timing"]["search"].get<double>() << " s (hands/sah "
            << sah.result["timing"]["search"].get<double>() << " s)" << std::endl;
}

INSTANTIATE_TEST_SUITE_P(Paper, UrdfSahExample,
                         ::testing::Values("ex3_sah_rectangle", "ex4_sah_ellipse", "ex5_sah_star"));

// An object the hand cannot hold: not found, exit 1, within the limits of its file.
// A 3-D object too large for the hand, with every default (hand-closed starts, restarts):
// not found, and the grasp it reports is force closure, as every grasp the search reports.
TEST(SahObjects, TheHandCannotHoldA400mmCube) {
  const RunOutcome run = run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/sah/box_400.ini", {}, "box400");
  ASSERT_EQ(run.command.exit_code, 1) << run.command.err << run.command.out;
  EXPECT_EQ(run.result["status"], "not_found");
  EXPECT_FALSE(run.result["grasp"]["reachable"].get<bool>());
  EXPECT_TRUE(run.result["grasp"]["force_closure"].get<bool>());
  EXPECT_GT(run.result["grasp"]["epsilon"].get<double>(), 0.0);
}

TEST(SahObjects, TheHandCannotHoldA400By200Rectangle) {
  const RunOutcome run =
      run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/sah/rectangle_400x200.ini", {}, "r400");
  ASSERT_EQ(run.command.exit_code, 1) << run.command.err << run.command.out;
  EXPECT_EQ(run.result["status"], "not_found");
  EXPECT_FALSE(run.result["grasp"]["reachable"].get<bool>());
  EXPECT_NE(run.result["search"]["termination"], "found");
}

// At the edge of the hand's span (faces 120 mm apart, the hand spans about 140): either
// not found, or found with a grasp that passes every independent check.
TEST(SahObjects, A250By120RectangleIsNotFoundOrExecutable) {
  const RunOutcome run = run_experiment(paper_experiment("ex3_sah_rectangle"),
                                        {"--set", "object.width=250", "--set", "object.height=120", "--set",
                                         "search.start=", "--set", "search.max_evaluations=150"},
                                        "r250");
  ASSERT_TRUE(run.command.exit_code == 0 || run.command.exit_code == 1) << run.command.err << run.command.out;
  if (run.command.exit_code == 1) {
    EXPECT_EQ(run.result["status"], "not_found");
    return;
  }
  EXPECT_EQ(run.result["status"], "found");
  expect_executable(run.result);
}

// The independent model itself: it reproduces sah.md's forward-kinematics vectors.
TEST(SahReference, ReproducesTheFkVectors) {
  std::ifstream in(std::string(REACHGRASP_SOURCE_DIR) + "/tests/data/sah_fk_vectors.csv");
  std::string line;
  std::getline(in, line);  // header
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 1u + 13 + 8 + 24);
    ref::Configuration c;
    for (int j = 0; j < 13; ++j) c.joints[static_cast<std::size_t>(j)] = v[static_cast<std::size_t>(1 + j)];
    for (int t = 0; t < 8; ++t) c.tips[static_cast<std::size_t>(t)] = v[static_cast<std::size_t>(14 + t)];
    const auto fingers = ref::fingers(c);
    for (std::size_t i = 0; i < 4; ++i) {
      const Vector3d centre(v[22 + 6 * i], v[23 + 6 * i], v[24 + 6 * i]);
      const Vector3d contact(v[25 + 6 * i], v[26 + 6 * i], v[27 + 6 * i]);
      EXPECT_LT((fingers[i].centre - centre).norm(), 1e-5) << "case " << v[0] << ", finger " << i;
      EXPECT_LT((fingers[i].contact - contact).norm(), 1e-5) << "case " << v[0] << ", finger " << i;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 12);
}

}  // namespace
}  // namespace reachgrasp::testing
