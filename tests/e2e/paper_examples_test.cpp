// The paper's two-finger examples (§4.1, Examples 1 and 2), run as a user runs them.
#include <cmath>
#include <set>

#include <Eigen/Dense>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

using nlohmann::json;

struct ExampleRun {
  CommandResult command;
  json result;
};

ExampleRun run_paper_example(const std::string& name) {
  const auto out = scratch_directory(name);
  ExampleRun run;
  run.command = run_command({"run", paper_experiment(name), "--out", out.string()});
  run.result = json::parse(read_file(out / "result.json"));
  EXPECT_TRUE(std::filesystem::exists(out / "figure.svg"));
  std::filesystem::remove_all(out);
  return run;
}

Eigen::Vector2d point(const json& result, std::size_t k) {
  return {result["object"]["points"][k][0].get<double>(), result["object"]["points"][k][1].get<double>()};
}
Eigen::Vector2d normal(const json& result, std::size_t k) {
  return {result["object"]["normals"][k][0].get<double>(), result["object"]["normals"][k][1].get<double>()};
}

// Angles between the grasp line and the two inward normals (Nguyen's test, §1.3).
std::pair<double, double> cone_angles(const json& result, std::size_t i, std::size_t j) {
  const Eigen::Vector2d d = (point(result, j) - point(result, i)).normalized();
  const auto angle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
  };
  return {angle(d, normal(result, i)), angle(-d, normal(result, j))};
}

void expect_reachable_fc_grasp(const json& result, double max_opening) {
  const json& grasp = result["grasp"];
  const std::size_t a = grasp["contacts"][0], b = grasp["contacts"][1];
  EXPECT_LE((point(result, a) - point(result, b)).norm(), max_opening + 1e-9);
  EXPECT_LE(grasp["cost"].get<double>(), 1e-9);
  EXPECT_TRUE(grasp["force_closure"].get<bool>());
  const auto [alpha, beta] = cone_angles(result, a, b);
  EXPECT_LT(alpha, std::atan(result["contact"]["friction"].get<double>()));
  EXPECT_LT(beta, std::atan(result["contact"]["friction"].get<double>()));
  // The fingertips of the reported configuration are the contacts.
  for (int i = 0; i < 2; ++i) {
    const std::size_t k = grasp["contacts"][i];
    EXPECT_NEAR(grasp["hand"]["fingertips"][i][0].get<double>(), point(result, k).x(), 1e-9);
    EXPECT_NEAR(grasp["hand"]["fingertips"][i][1].get<double>(), point(result, k).y(), 1e-9);
  }
}

TEST(PaperExample1a, RectangleWithOpening6p1IsGraspedInsideTheFirstIcrs) {
  const ExampleRun run = run_paper_example("ex1a_rectangle_open6.1");
  EXPECT_EQ(run.command.exit_code, 0) << run.command.err;
  EXPECT_EQ(run.result["status"], "found");
  EXPECT_EQ(run.result["search"]["icrs"].size(), 1u);
  expect_reachable_fc_grasp(run.result, 6.1);
  // The start itself was not reachable: the first box did the work.
  const json& start = run.result["search"]["starts"][0];
  EXPECT_GT((point(run.result, start[0]) - point(run.result, start[1])).norm(), 6.1);
}

TEST(PaperExample1b, RectangleWithOpening2ExhaustsTheGraspableRegionItStartedIn) {
  const ExampleRun run = run_paper_example("ex1b_rectangle_open2");
  const json& r = run.result;
  EXPECT_EQ(run.command.exit_code, 1) << run.command.err;
  EXPECT_EQ(r["status"], "not_found");
  EXPECT_EQ(r["search"]["termination"], "exhausted");
  ASSERT_GT(r["search"]["icrs"].size(), 1u);

  // The graspable region the start lies in: FC grasps (Nguyen's closed form, independent
  // of the framework) connected to the start by steps of one index of one finger.
  const std::size_t n = r["object"]["points"].size();
  const double half_angle = std::atan(r["contact"]["friction"].get<double>());
  const auto fc = [&](std::size_t i, std::size_t j, double fraction) {
    if (i == j) return false;
    const auto [a, b] = cone_angles(r, i, j);
    return a < fraction * half_angle && b < fraction * half_angle;
  };
  const auto in_some_box = [&](std::size_t i, std::size_t j) {
    for (const json& icrs : r["search"]["icrs"]) {
      const std::size_t lo0 = icrs["regions"][0][0], hi0 = icrs["regions"][0][1];
      const std::size_t lo1 = icrs["regions"][1][0], hi1 = icrs["regions"][1][1];
      if ((i + n - lo0) % n <= (hi0 + n - lo0) % n && (j + n - lo1) % n <= (hi1 + n - lo1) % n) return true;
    }
    return false;
  };
  std::set<std::pair<std::size_t, std::size_t>> region{{r["search"]["starts"][0][0], r["search"]["starts"][0][1]}};
  std::vector<std::pair<std::size_t, std::size_t>> frontier(region.begin(), region.end());
  while (!frontier.empty()) {
    const auto [i, j] = frontier.back();
    frontier.pop_back();
    for (const auto& next : {std::pair{(i + 1) % n, j}, std::pair{(i + n - 1) % n, j}, std::pair{i, (j + 1) % n},
                             std::pair{i, (j + n - 1) % n}})
      if (fc(next.first, next.second, 1.0) && region.insert(next).second) frontier.push_back(next);
  }
  ASSERT_GT(region.size(), 1000u);
  // Boxes carry a quality guarantee ρ > 0, so the thin rim of the region where the grasp
  // line grazes a cone edge cannot be covered; everything well inside must be.
  std::size_t core = 0, core_covered = 0, inner = 0, inner_covered = 0;
  for (const auto& [i, j] : region) {
    if (fc(i, j, 0.5)) {
      ++core;
      core_covered += in_some_box(i, j);
    }
    if (fc(i, j, 0.75)) {
      ++inner;
      inner_covered += in_some_box(i, j);
    }
  }
  EXPECT_EQ(core_covered, core) << "grasps with both contact angles under half the cone angle left uncovered";
  EXPECT_GE(static_cast<double>(inner_covered), 0.95 * static_cast<double>(inner));
  // And the walk never left that region: every box seed is in it.
  for (const json& icrs : r["search"]["icrs"])
    EXPECT_TRUE(region.count({icrs["seed"][0], icrs["seed"][1]})) << icrs["seed"].dump();
}

TEST(PaperExample2, TrapeziumIsGraspedAcrossItsLegsNearTheNarrowEnd) {
  const ExampleRun run = run_paper_example("ex2_trapezium_open6.1");
  const json& r = run.result;
  EXPECT_EQ(run.command.exit_code, 0) << run.command.err;
  EXPECT_EQ(r["status"], "found");
  EXPECT_GT(r["search"]["icrs"].size(), 1u);
  expect_reachable_fc_grasp(r, 6.1);
  // Both contacts on the legs (normals neither vertical), in the upper (narrow) half.
  double top = -1e9, bottom = 1e9;
  for (const json& p : r["object"]["points"]) {
    top = std::max(top, p[1].get<double>());
    bottom = std::min(bottom, p[1].get<double>());
  }
  for (int i = 0; i < 2; ++i) {
    const std::size_t k = r["grasp"]["contacts"][i];
    EXPECT_GT(std::abs(normal(r, k).x()), 0.5) << "contact " << k << " is not on a leg";
    EXPECT_GT(point(r, k).y(), 0.5 * (top + bottom)) << "contact " << k << " is not near the narrow end";
  }
}

TEST(ResultFile, HoldsEveryFieldTheDesignLists) {
  const json r = run_paper_example("ex1a_rectangle_open6.1").result;
  for (const char* key : {"status", "object", "contact", "grasp", "search", "timing", "config", "overrides"})
    EXPECT_TRUE(r.contains(key)) << key;
  EXPECT_EQ(r["grasp"]["variables"].size(), 4u) << "the hand's q";
  EXPECT_EQ(r["schema_version"], 7);
  EXPECT_EQ(r["object"]["dimension"], 2);  // a contour: [x, y] points and normals
  EXPECT_EQ(r["object"]["points"].size(), 200u);
  EXPECT_EQ(r["object"]["normals"].size(), 200u);
  EXPECT_EQ(r["object"]["points"][0].size(), 2u);
  EXPECT_DOUBLE_EQ(r["contact"]["friction"].get<double>(), 0.5);
  for (const char* key : {"contacts", "fingers", "cost", "epsilon", "hand"}) EXPECT_TRUE(r["grasp"].contains(key)) << key;
  EXPECT_EQ(r["grasp"]["fingers"], json({"thumb", "index"}));
  for (const char* key : {"joints", "fingertips"}) EXPECT_TRUE(r["grasp"]["hand"].contains(key)) << key;
  for (const char* key : {"icrs", "iterations", "evaluations"}) EXPECT_TRUE(r["search"].contains(key)) << key;
  const json& icrs = r["search"]["icrs"][0];
  EXPECT_EQ(icrs["seed"], r["search"]["starts"][0]);
  EXPECT_EQ(icrs["regions"].size(), 2u);
  // The effective configuration, defaults included.
  EXPECT_EQ(r["config"]["hand"]["max_opening"], 6.1);  // typed (schema 3)
  EXPECT_EQ(r["config"]["search"]["max_starts"], 10);
  EXPECT_TRUE(r["config"]["search"]["max_starts"].is_number_integer());
  EXPECT_EQ(r["config"]["search"]["check_normal"], true);
  EXPECT_EQ(r["config"]["search"]["finger_tolerance"], "inf") << "JSON has no infinity";
  EXPECT_EQ(r["config"]["fc_test"]["plugin"], "qhull");
  EXPECT_TRUE(r["timing"].contains("search"));
}

TEST(ResultFile, SameSeedGivesTheSameResultApartFromTiming) {
  json a = run_paper_example("ex2_trapezium_open6.1").result;
  json b = run_paper_example("ex2_trapezium_open6.1").result;
  a.erase("timing");
  b.erase("timing");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(CheckCommand, ReportsForceClosureEpsilonCostAndIkStatus) {
  // Straight across the 6-apart faces (reachable); bottom and right faces (not FC); two
  // neighbours on one face (a flat wrench set: degenerate, ε undefined).
  const CommandResult across = run_command({"check", paper_experiment("ex1a_rectangle_open6.1"), "--contacts", "33,133"});
  ASSERT_EQ(across.exit_code, 0) << across.err;
  const json a = json::parse(across.out);
  EXPECT_TRUE(a["force_closure"].get<bool>());
  EXPECT_GT(a["epsilon"].get<double>(), 0.0);
  EXPECT_LE(a["cost"].get<double>(), 1e-9);
  EXPECT_EQ(a["ik_status"], "solved");

  const CommandResult corner = run_command({"check", paper_experiment("ex1a_rectangle_open6.1"), "--contacts", "10,80"});
  ASSERT_EQ(corner.exit_code, 0) << corner.err;
  const json c = json::parse(corner.out);
  EXPECT_FALSE(c["force_closure"].get<bool>());
  EXPECT_EQ(c["fc_status"], "not_force_closure");
  EXPECT_LE(c["epsilon"].get<double>(), 0.0);

  const CommandResult pinch = run_command({"check", paper_experiment("ex1a_rectangle_open6.1"), "--contacts", "10,11"});
  ASSERT_EQ(pinch.exit_code, 0) << pinch.err;
  const json p = json::parse(pinch.out);
  EXPECT_FALSE(p["force_closure"].get<bool>());
  EXPECT_EQ(p["fc_status"], "degenerate");
  EXPECT_TRUE(p["epsilon"].is_null());

  const CommandResult far = run_command({"check", paper_experiment("ex1b_rectangle_open2"), "--contacts", "33,133"});
  const json f = json::parse(far.out);
  EXPECT_EQ(f["ik_status"], "approximate");
  EXPECT_NEAR(f["cost"].get<double>(), 4.0, 0.01);  // 6 apart, 2 reachable
}

}  // namespace
}  // namespace reachgrasp::testing
