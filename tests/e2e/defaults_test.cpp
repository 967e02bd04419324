// Defaults are part of the product (issue 30): an experiment with only [object] and [hand]
// runs the full criterion with plugins that suit the problem, and result.json records
// every effective value.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json run_only(const std::string& name, const std::string& object, const std::string& hand) {
  const fs::path dir = scratch_directory("defaults_" + name);
  std::ofstream(dir / "only.ini") << "[object]\n" << object << "[hand]\n" << hand;
  const CommandResult r = run_command({"run", (dir / "only.ini").string(), "--out", (dir / "out").string(), "--set",
                                       "search.max_evaluations=3"});
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  const json result = json::parse(read_file(dir / "out" / "result.json"));
  fs::remove_all(dir);
  return result;
}

TEST(Defaults, AHandWithFingertipBodiesIsJudgedByTheFullCriterionWithTheAuthorsTargets) {
  const json r = run_only("sah", "shape = sphere\nradius = 40\n", "plugin = sah\n");
  const json& config = r["config"];
  EXPECT_EQ(config["ik"]["plugin"], "lm") << "the SAH has no closed form";
  EXPECT_EQ(config["fc_test"]["plugin"], "simplex") << "the exact LP, fast in R^6";
  EXPECT_EQ(config["search"]["finger_tolerance"], 1.5);
  EXPECT_EQ(config["search"]["reach_tolerance"], 6.0) << "1.5 mm for each of 4 fingers";
  EXPECT_EQ(config["search"]["normal_tolerance"], 8.6);
  EXPECT_EQ(config["search"]["penetration_tolerance"], 1.0);
  for (const char* check : {"distance", "normal", "penetration", "fingertip_collision", "hand_object", "hand_self"})
    EXPECT_NE(r["grasp"]["reach"]["checks"][check], "not_applicable") << check;
}

TEST(Defaults, ThePapersTwoFingerHandKeepsItsClosedFormAndExactReach) {
  const json r = run_only("two_finger", "shape = rectangle\n", "plugin = two_finger_opening\n");
  const json& config = r["config"];
  EXPECT_EQ(config["ik"]["plugin"], "closed_form");
  EXPECT_EQ(config["fc_test"]["plugin"], "facet_enumeration") << "the planar hull's facets: exact, a microsecond";
  EXPECT_EQ(config["search"]["reach_tolerance"], 1e-6);
  EXPECT_EQ(config["search"]["finger_tolerance"], "inf");
}

}  // namespace
}  // namespace reachgrasp::testing
