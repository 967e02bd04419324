// The 3-D examples (experiments/3d/*_free_fingertips.ini: three primitives, two non-convex meshes), run as a user runs them, and
// their results checked with geometry of this test's own: the walk ran past its first
// box from a start the hand does not reach; every fingertip the result reports is on its
// contact and inside its finger's cube, both read from the experiment's own keys; the
// contacts are FC with the reported ε by a brute-force 6-D oracle fed with wrenches this
// test builds from the reported points, normals and cone frames; the figure draws the
// mesh and the contacts.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "spatial_result.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Eigen::Vector3d;

std::vector<Vector3d> anchors_of(const json& r) {
  std::vector<Vector3d> anchors;
  std::istringstream fingers(r["config"]["hand"]["anchors"].get<std::string>());
  for (std::string one; std::getline(fingers, one, ',');) {
    std::istringstream numbers(one);
    Vector3d a;
    numbers >> a.x() >> a.y() >> a.z();
    anchors.push_back(a);
  }
  return anchors;
}
double reach_of(const json& r) { return r["config"]["hand"]["reach"].get<double>(); }

bool in_cube(const Vector3d& p, const Vector3d& centre, double half_edge) {
  return ((p - centre).cwiseAbs().array() <= half_edge + 1e-9).all();
}

class SpatialExample : public ::testing::TestWithParam<std::string> {};

TEST_P(SpatialExample, WalksToAGraspInsideTheCubesThatIsForceClosure) {
  const RunOutcome run =
      run_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/" + GetParam() + ".ini", {}, GetParam());
  ASSERT_EQ(run.command.exit_code, 0) << run.command.out << run.command.err;
  const json& r = run.result;
  ASSERT_EQ(r["status"], "found") << r["message"];
  EXPECT_EQ(r["schema_version"], 7);
  ASSERT_EQ(r["object"]["dimension"], 3);
  const json& points = r["object"]["points"];
  EXPECT_EQ(r["object"]["normals"].size(), points.size());
  EXPECT_EQ(r["object"]["tangents"].size(), points.size());
  EXPECT_GE(r["object"]["faces"].size(), points.size());  // a closed mesh: F = 2V - 4
  EXPECT_FALSE(r["object"].contains("thickness"));
  // The meshes read from files are not convex; these files take their hull as the solid
  // (solid = hull), and the object's description says so.
  const bool from_file = r["config"]["object"]["shape"] == "mesh";
  EXPECT_EQ(r["object"]["description"].get<std::string>().find("not convex") != std::string::npos, from_file);

  const std::vector<Vector3d> anchors = anchors_of(r);
  const double reach = reach_of(r);
  const json& contacts = r["grasp"]["contacts"];
  ASSERT_EQ(contacts.size(), anchors.size());
  // The start is out of reach: some contact outside its finger's cube, whichever finger
  // takes it (free fingertips have no other constraint).
  const json& start = r["search"]["starts"][0];
  bool reachable_start = false;
  std::vector<std::size_t> order(anchors.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  do {
    bool all = true;
    for (std::size_t i = 0; i < order.size(); ++i)
      all = all && in_cube(vector_at(points, start[order[i]]), anchors[i], reach);
    reachable_start = reachable_start || all;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_FALSE(reachable_start) << "the start " << start.dump() << " is reachable: the walk was not needed";
  EXPECT_GE(r["search"]["icrs"].size(), 2u) << "the walk did not go past its first box";

  // Each reported fingertip is on its contact and inside its cube.
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const Vector3d tip = vector_at(r["grasp"]["hand"]["fingertips"], i), p = vector_at(points, contacts[i]);
    EXPECT_LT((tip - p).norm(), 1e-6) << "finger " << i;
    EXPECT_TRUE(in_cube(tip, anchors[i], reach)) << "finger " << i << " at " << tip.transpose();
  }
  // FC, with the reported ε, by the oracle on wrenches of this test's own.
  const double epsilon = brute_force_epsilon_6d(wrenches_of(r, contacts));
  EXPECT_GT(epsilon, 1e-6);
  EXPECT_NEAR(epsilon, r["grasp"]["epsilon"].get<double>(), 1e-6);
  // The regions are the mesh's vertices, each with representatives among its members.
  for (const json& icrs : r["search"]["icrs"])
    for (const json& region : icrs["regions"]) {
      ASSERT_TRUE(region.contains("members"));
      for (const json& k : region["representatives"])
        EXPECT_NE(std::find(region["members"].begin(), region["members"].end(), k), region["members"].end());
    }
  EXPECT_NE(run.figure.find("class=\"face\""), std::string::npos);
  EXPECT_NE(run.figure.find("class=\"contact\""), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Spatial, SpatialExample,
                         ::testing::Values("sphere_free_fingertips", "box_free_fingertips", "cylinder_free_fingertips",
                                           "torus_free_fingertips", "l_block_free_fingertips"));

// A five-fingered hand has 120 finger assignments; with max_assignments = m it tries the m
// whose starting posture fits the start best. Five free fingertips, each within 6 mm of
// its own anchor on a ball: one assignment of a start at the anchors reaches it (finger i
// on the contact at anchor i), and the start given lists the contacts rotated by one
// finger. Trying the one best-fitting assignment finds it at the start; the first one in
// the hand's order (the start as given) does not reach it.
TEST(Assignments, AFiveFingeredHandTriesThoseThatFitTheStartBest) {
  const fs::path dir = scratch_directory("assignments");
  const std::vector<Eigen::Vector3d> anchors = {{30, 0, 0}, {-30, 0, 0}, {0, 30, 0}, {0, -30, 0}, {0, 0, 30}};
  std::ostringstream experiment;
  experiment << "[object]\nshape = sphere\nradius = 30\npoints = 400\n[hand]\nplugin = free_fingertips\nfingers = 5\n"
             << "reach = 6\nanchors = ";
  for (std::size_t i = 0; i < anchors.size(); ++i)
    experiment << (i ? ", " : "") << anchors[i].x() << " " << anchors[i].y() << " " << anchors[i].z();
  experiment << "\n[search]\nmax_iterations = 1\n";
  std::ofstream(dir / "five.ini") << experiment.str();
  // The ball's points, from a first run, give the contacts nearest the anchors.
  const CommandResult first = run_command({"run", (dir / "five.ini").string(), "--out", (dir / "first").string()});
  ASSERT_NE(first.exit_code, 2) << first.err;
  const json points = json::parse(read_file(dir / "first" / "result.json"))["object"]["points"];
  std::vector<std::size_t> at_anchor;
  for (const Eigen::Vector3d& anchor : anchors) {
    std::size_t best = 0;
    for (std::size_t k = 0; k < points.size(); ++k)
      if ((vector_at(points, k) - anchor).norm() < (vector_at(points, best) - anchor).norm()) best = k;
    ASSERT_LT((vector_at(points, best) - anchor).norm(), 6.0);
    at_anchor.push_back(best);
  }
  std::string rotated;
  for (std::size_t i = 0; i < 5; ++i) rotated += (i ? "," : "") + std::to_string(at_anchor[(i + 1) % 5]);
  for (const int tried : {1, 24}) {
    const fs::path out = dir / ("tried" + std::to_string(tried));
    const CommandResult r = run_command({"run", (dir / "five.ini").string(), "--out", out.string(), "--set",
                                         "search.start=" + rotated, "--set", "search.max_assignments=" + std::to_string(tried)});
    ASSERT_NE(r.exit_code, 2) << r.err;
    const json result = json::parse(read_file(out / "result.json"));
    EXPECT_EQ(result["search"]["assignments"]["distinct"], 120);
    EXPECT_EQ(result["search"]["assignments"]["tried"], tried);
    ASSERT_EQ(result["status"], "found") << r.out;
    EXPECT_EQ(result["search"]["icrs"].size(), 0u) << "found at the start";
    EXPECT_EQ(result["grasp"]["contacts"], json(at_anchor)) << "finger i on the contact at anchor i";
  }
  // Without the fit, the single assignment tried is the start as given: not reachable there.
  const CommandResult plain = run_command({"run", (dir / "five.ini").string(), "--out", (dir / "plain").string(), "--set",
                                           "search.start=" + rotated, "--set", "search.max_assignments=120",
                                           "--set", "search.max_evaluations=1"});
  ASSERT_NE(plain.exit_code, 2) << plain.err;
  EXPECT_NE(json::parse(read_file(dir / "plain" / "result.json"))["status"], "found");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
