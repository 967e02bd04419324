// Determinism and pathological inputs: every run ends with a status, never a hang or a
// crash, and the same experiment and seed give the same result.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Determinism : public ::testing::TestWithParam<std::string> {};

// The SAH examples walk for 10-90 s; their runs here stop after 60 IK calls (start
// selection, every finger assignment, the first ICRS), a prefix of the same walk.
TEST_P(Determinism, SameExperimentAndSeedGiveTheSameResultApartFromTiming) {
  const std::vector<std::string> limit =
      GetParam().find("sah") != std::string::npos ? std::vector<std::string>{"--set", "search.max_evaluations=60"}
                                                  : std::vector<std::string>{};
  RunOutcome a = run_experiment(paper_experiment(GetParam()), limit, GetParam() + "_a");
  RunOutcome b = run_experiment(paper_experiment(GetParam()), limit, GetParam() + "_b");
  ASSERT_FALSE(a.result.is_null()) << a.command.err;
  EXPECT_FALSE(a.result["timing"].empty());
  a.result.erase("timing");
  b.result.erase("timing");
  EXPECT_EQ(a.result.dump(1), b.result.dump(1));
  EXPECT_EQ(a.figure, b.figure);
}

INSTANTIATE_TEST_SUITE_P(PaperExamples, Determinism,
                         ::testing::Values("ex1a_rectangle_open6.1", "ex1b_rectangle_open2", "ex2_trapezium_open6.1",
                                           "ex3_sah_rectangle", "ex4_sah_ellipse", "ex5_sah_star"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '.') c = 'p';
                           return name;
                         });

// 4000 points: exploring the whole FC region of the L = 2 rectangle takes seconds.
TEST(Pathological, AHugeGraspableRegionWithAnUnreachableHandEndsAtTheTimeLimit) {
  const RunOutcome o = run_experiment(paper_experiment("ex1b_rectangle_open2"),
                                   {"--set", "search.start=", "--set", "search.max_starts=100000000", "--set",
                                    "search.max_iterations=100000000", "--set", "search.max_evaluations=100000000",
                                    "--set", "object.points=4000", "--set", "search.quality_ratio=1", "--set",
                                    "search.max_seconds=0.5"},
                                   "huge_region");
  EXPECT_EQ(o.command.exit_code, 1) << o.command.err;
  EXPECT_EQ(o.result["status"], "not_found");
  EXPECT_EQ(o.result["search"]["termination"], "time_limit");
}

TEST(Pathological, FrictionSoSmallThatNoGraspIsFcSaysSo) {
  // An ellipse with an odd number of points has no exactly antipodal pair; with μ = 1e-9
  // no two-finger grasp is FC.
  const fs::path dir = scratch_directory("tiny_friction_experiment");
  std::ofstream(dir / "experiment.ini") << "[object]\nshape = ellipse\npoints = 201\n[contact]\nfriction = 1e-9\n"
                                           "[hand]\nplugin = two_finger_opening\n";
  const RunOutcome o = run_experiment((dir / "experiment.ini").string(), {}, "tiny_friction");
  fs::remove_all(dir);
  EXPECT_EQ(o.command.exit_code, 1) << o.command.err;
  EXPECT_EQ(o.result["search"]["termination"], "no_start");
  EXPECT_NE(o.result["message"].get<std::string>().find("no force-closure grasp"), std::string::npos);
}

TEST(Pathological, AHundredThousandBoundaryPoints) {
  const RunOutcome o = run_experiment(paper_experiment("ex1a_rectangle_open6.1"),
                                   {"--set", "object.points=100000", "--set", "search.start=16500,62500"},
                                   "many_points");
  EXPECT_EQ(o.command.exit_code, 0) << o.command.err;
  EXPECT_EQ(o.result["object"]["points"].size(), 100000u);
  EXPECT_EQ(o.result["status"], "found");
}

TEST(Pathological, NearDuplicateVerticesAreBadInputAndCollinearOnesAreFine) {
  const fs::path dir = scratch_directory("polygons");
  const std::string experiment = "[object]\nshape = polygon\nfile = shape.txt\n[hand]\nplugin = two_finger_opening\n"
                                 "max_opening = 13\n";
  std::ofstream(dir / "experiment.ini") << experiment;
  std::ofstream(dir / "shape.txt") << "0 0\n12 0\n12 6\n12 6.000000000001\n0 6\n";
  CommandResult near = run_command({"run", (dir / "experiment.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(near.exit_code, 2);
  EXPECT_NE(near.err.find("shape.txt:4"), std::string::npos) << near.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  // A rectangle with extra vertices along its edges is the same rectangle.
  std::ofstream(dir / "shape.txt") << "0 0\n6 0\n12 0\n12 3\n12 6\n6 6\n0 6\n0 3\n";
  CommandResult collinear = run_command({"run", (dir / "experiment.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(collinear.exit_code, 0) << collinear.err;
  fs::remove_all(dir);
}

class NeverConvergingIk : public ::testing::TestWithParam<std::string> {};

TEST_P(NeverConvergingIk, EndsWithAStatus) {
  const RunOutcome o = run_experiment(paper_experiment("ex1a_rectangle_open6.1"),
                                   {"--plugin-path", REACHGRASP_TEST_PLUGIN_DIR, "--set", "ik.plugin=stalling", "--set",
                                    "ik.mode=" + GetParam(), "--set", "search.max_starts=2"},
                                   "stalling_" + GetParam());
  EXPECT_EQ(o.command.exit_code, 1) << o.command.err;
  EXPECT_EQ(o.result["status"], "not_found");
  EXPECT_EQ(o.result["search"]["termination"], "exhausted");
  if (GetParam() != "stay") EXPECT_TRUE(o.result["grasp"]["cost"].is_null());  // no finite cost exists
}

INSTANTIATE_TEST_SUITE_P(Modes, NeverConvergingIk, ::testing::Values("nan", "throw", "stay"));

}  // namespace
}  // namespace reachgrasp::testing
