// The mujoco validator (plugins/validators/mujoco) on grasps the search finds, and its
// controls: what does not hold must not be judged held.
// - The gripper's and the Barrett's found grasps on the box hold in all six directions,
//   no hand body more than 1 mm into the object.
// - Controls: the hand held open at the pregrasp, the same grasp at friction 0, and the
//   gripper whose jaws are at their joint limit in the pushing direction (a URDF of the
//   test's with that limit) drop the object; the plan says so for the last before any
//   simulation (pressing about 0).
// - `reachgrasp validate RESULT.json` writes the same judgement into the file as a run
//   with [validate] does, and refuses a file that is not a result with a grasp.
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hold.hpp"
#include "reachgrasp/plugin_loader.hpp"

namespace reachgrasp::testing {
namespace {

using nlohmann::json;

std::string experiment_file(const std::string& name) {
  return std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/" + name + ".ini";
}

void expect_held(const json& validation, const std::string& what) {
  ASSERT_EQ(validation.at("status"), "held") << what << ": " << validation.dump();
  ASSERT_EQ(validation.at("directions").size(), 6u) << what;
  for (const json& d : validation.at("directions")) {
    EXPECT_TRUE(d.at("held").get<bool>()) << what << " " << d.dump();
    EXPECT_LT(d.at("shift").get<double>(), 20.0) << what << " " << d.dump();
    EXPECT_LT(d.at("turn").get<double>(), 15.0) << what << " " << d.dump();
    EXPECT_LT(d.at("penetration").get<double>(), 1.0) << what << " " << d.dump();
  }
}

class FoundGrasp : public ::testing::TestWithParam<std::string> {};

TEST_P(FoundGrasp, HoldsTheBoxInEveryDirection) {
  const RunOutcome run = run_experiment(experiment_file(GetParam()), {"--set", "validate.plugin=mujoco",
                                                                       "--set", "output.figure=false",
                                                                       "--set", "output.view=false"},
                                        "hold_" + GetParam());
  ASSERT_EQ(run.command.exit_code, 0) << run.command.err;
  expect_held(run.result.at("validation"), GetParam());
  EXPECT_NE(run.command.out.find("Validated (mujoco): held, in 6 of 6 directions."), std::string::npos)
      << run.command.out;
  const json& motion = run.result.at("grasp").at("motion");
  for (const json& share : motion.at("pressing")) EXPECT_NEAR(share.get<double>(), 1.0, 0.05) << motion.dump();
}

INSTANTIATE_TEST_SUITE_P(Box, FoundGrasp, ::testing::Values("box_gripper", "box_barrett"));

// A run's result.json, and `reachgrasp validate` on it with `extra` overrides.
struct Validated {
  CommandResult command;
  json result;
};
Validated validate_found(const std::string& name, const std::vector<std::string>& extra) {
  const std::filesystem::path out = scratch_directory("validate_" + name);
  const CommandResult run = run_command({"run", experiment_file(name), "--out", out.string(), "--set",
                                         "output.figure=false", "--set", "output.view=false"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  std::vector<std::string> args = {"validate", (out / "result.json").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Validated v{run_command(args), {}};
  v.result = json::parse(read_file(out / "result.json"));
  std::filesystem::remove_all(out);
  return v;
}

TEST(Validate, WritesTheJudgementOfARunIntoItsResult) {
  const Validated v = validate_found("box_gripper", {});
  ASSERT_EQ(v.command.exit_code, 0) << v.command.err;
  expect_held(v.result.at("validation"), "validate");
  EXPECT_EQ(v.result.at("validation").at("plugin"), "mujoco");
  EXPECT_EQ(v.result.at("status"), "found");  // the rest of the file as it was
}

TEST(Validate, AnOpenHandDropsTheObject) {
  const Validated v = validate_found("box_gripper", {"--set", "validate.targets=open"});
  EXPECT_EQ(v.command.exit_code, 1) << v.command.out << v.command.err;
  const json& validation = v.result.at("validation");
  EXPECT_EQ(validation.at("status"), "dropped") << validation.dump();
  for (const json& d : validation.at("directions")) EXPECT_FALSE(d.at("held").get<bool>()) << d.dump();
}

TEST(Validate, WithoutFrictionTheGraspDropsTheObject) {
  const Validated v = validate_found("box_barrett", {"--set", "contact.friction=0"});
  EXPECT_EQ(v.command.exit_code, 1) << v.command.out << v.command.err;
  EXPECT_EQ(v.result.at("validation").at("status"), "dropped") << v.result.at("validation").dump();
}

// bench records each found grasp's judgement (runs.hold) and the summary its hold rate:
// all of the squeezed grasps, none of the open hands'.
TEST(Validate, BenchGivesTheHoldRateOfEachCombination) {
  const std::filesystem::path dir = scratch_directory("validate_bench");
  std::ofstream(dir / "bench.ini") << "experiment = " << experiment_file("box_barrett")
                                   << "\nseeds = 1\nwarmup = 0\nvalidate.plugin = mujoco\nvalidate.targets = squeeze open\n";
  const CommandResult r = run_command({"bench", (dir / "bench.ini").string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto line_of = [&](const std::string& start) {
    const auto at = r.out.find("\nbox_barrett  " + start);
    return at == std::string::npos ? std::string() : r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(r.out.find("found  held"), std::string::npos) << r.out;
  EXPECT_NE(line_of("validate.plugin=mujoco validate.targets=squeeze").find("  100%  100%"), std::string::npos)
      << r.out;
  EXPECT_NE(line_of("validate.plugin=mujoco validate.targets=open").find("  100%    0%"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(Validate, RefusesAFileThatIsNoResultWithAGrasp) {
  const std::filesystem::path dir = scratch_directory("validate_refused");
  std::ofstream(dir / "result.json") << R"({"schema_version": 7, "status": "not_found"})";
  const CommandResult refused = run_command({"validate", (dir / "result.json").string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("status is not found"), std::string::npos) << refused.err;
  std::ofstream(dir / "result.json") << "not json";
  EXPECT_EQ(run_command({"validate", (dir / "result.json").string()}).exit_code, 2);
  EXPECT_EQ(run_command({"validate", (dir / "none.json").string()}).exit_code, 2);
  std::filesystem::remove_all(dir);
}

// The gripper's URDF with both jaws' lower limit at `lower` (m): closing further is past it.
std::filesystem::path gripper_limited_at(double lower, const std::filesystem::path& dir) {
  std::string urdf = read_file(std::string(REACHGRASP_SOURCE_DIR) + "/hands/gripper/parallel_gripper.urdf");
  urdf = std::regex_replace(urdf, std::regex("lower=\"0\""), "lower=\"" + std::to_string(lower) + "\"");
  const std::filesystem::path file = dir / "gripper.urdf";
  std::ofstream(file) << urdf;
  return file;
}

TEST(HoldPlan, JawsOnTheirLimitCannotPressAndTheGraspDrops) {
  const PluginLoader loader{{REACHGRASP_PLUGIN_DIR}};
  const Experiment free = load_experiment(experiment_file("box_gripper"), {"validate.plugin=mujoco"}, loader);
  const SearchResult found = run_search(free);
  ASSERT_EQ(found.status, SearchStatus::found);
  const std::optional<HoldPlan> plan = plan_hold(free, found.grasp, found.ik.variables);
  ASSERT_TRUE(plan);
  for (const double share : plan->motion.pressing) EXPECT_NEAR(share, 1.0, 0.01);
  // The jaw at the grasp, and the same hand with its jaws' lower limit there.
  const double jaw = free.hand->describe(found.ik.variables).joints.at(0);
  const std::filesystem::path dir = scratch_directory("jaw_limit");
  const Experiment limited = load_experiment(
      experiment_file("box_gripper"), {"validate.plugin=mujoco", "hand.urdf=" + gripper_limited_at(jaw, dir).string()},
      loader);
  const std::optional<HoldPlan> stuck = plan_hold(limited, found.grasp, found.ik.variables);
  ASSERT_TRUE(stuck);
  for (const double share : stuck->motion.pressing) EXPECT_LT(std::abs(share), 0.01);
  EXPECT_EQ(validate_hold(free, *free.validator, *plan).status, HoldReport::Status::held);
  const HoldReport dropped = validate_hold(limited, *limited.validator, *stuck);
  EXPECT_EQ(dropped.status, HoldReport::Status::dropped) << dropped.message;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
