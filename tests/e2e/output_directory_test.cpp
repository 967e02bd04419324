// `run --out DIR` as an attacker or an unlucky user meets it (issue 11, output writing):
// the directory is claimed before any work, temporary files are never opened through a
// planted name, a killed run's leftovers are cleaned, concurrent runs are refused, and an
// output the run does not produce is not left beside the new one. Each of these failed
// before the OutputDirectory step (exit 3 after the whole search, writes through the
// predictable temporary name, stale files, mismatched sets).
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

const std::string kExample = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex1a_rectangle_open6.1.ini";

// Names in `dir` other than the lock file.
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != ".reachgrasp.lock") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(OutputDirectory, AnOutThatCannotBeADirectoryIsBadInputBeforeTheSearch) {
  const fs::path scratch = scratch_directory("out_file");
  std::ofstream(scratch / "a_file") << "x";
  for (const std::string& out : {std::string("/dev/null"), (scratch / "a_file").string(), (scratch / "a_file" / "below").string(),
                                 (scratch / std::string(300, 'n')).string()}) {
    // A search that would take minutes: the refusal must come before it.
    const CommandResult r = run_command({"run", kExample, "--out", out, "--set", "hand.max_opening=2", "--set",
                                         "search.start=", "--set", "search.max_starts=100000000", "--set",
                                         "search.max_iterations=100000000", "--set", "search.max_seconds=600"});
    EXPECT_EQ(r.exit_code, 2) << out << ": " << r.err;
    EXPECT_NE(r.err.find("output directory"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  fs::remove_all(scratch);
}

TEST(OutputDirectory, AnOutputNameThatIsADirectoryIsRefusedAndNothingIsLeft) {
  const fs::path out = scratch_directory("out_dir_named_result");
  fs::create_directories(out / "result.json");
  const CommandResult r = run_command({"run", kExample, "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("result.json there is a directory"), std::string::npos) << r.err;
  EXPECT_EQ(listing(out), std::vector<std::string>{"result.json"});
  fs::remove_all(out);
}

TEST(OutputDirectory, APlantedTemporaryNameIsNeverFollowedAndLeftoversAreCleaned) {
  const fs::path out = scratch_directory("out_planted");
  const fs::path victim = out.parent_path() / (out.filename().string() + "_victim");
  std::ofstream(victim) << "precious";
  // The old predictable names and this version's pattern, as a symlink and as a file.
  fs::create_symlink(victim, out / ".result.json.tmp12345");
  fs::create_symlink(victim, out / ".figure.svg.reachgrasp-AbCdEf");
  std::ofstream(out / ".result.json.reachgrasp-XyZ123") << "half a result from a killed run";
  std::ofstream(out / "notes.txt") << "the user's";
  const CommandResult r = run_command({"run", kExample, "--out", out.string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(read_file(victim), "precious");
  EXPECT_EQ(listing(out), (std::vector<std::string>{"figure.svg", "notes.txt", "result.json"}));
  EXPECT_TRUE(nlohmann::json::accept(read_file(out / "result.json")));
  EXPECT_FALSE(fs::is_symlink(out / "result.json"));
  fs::remove_all(out);
  fs::remove(victim);
}

TEST(OutputDirectory, ARunWithoutAFigureRemovesTheOldOne) {
  const fs::path out = scratch_directory("out_no_figure");
  ASSERT_EQ(run_command({"run", kExample, "--out", out.string()}).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "figure.svg"));
  const CommandResult r = run_command({"run", kExample, "--out", out.string(), "--set", "output.figure=false"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(listing(out), std::vector<std::string>{"result.json"});
  fs::remove_all(out);
}

TEST(OutputDirectory, ASecondRunOnTheSameOutIsRefusedWhileTheFirstWrites) {
  const fs::path out = scratch_directory("out_concurrent");
  const fs::path capture = scratch_directory("out_concurrent_capture");
  // The first run searches for 3 s (an unreachable hand, a fine contour, many starts).
  const std::string first = quote(REACHGRASP_COMMAND) + " run " + quote(kExample) + " --out " + quote(out.string()) +
                            " --set object.points=4000 --set hand.max_opening=2 --set search.start= --set search.max_starts=100000000"
                            " --set search.max_iterations=100000000 --set search.max_seconds=3 >" +
                            quote((capture / "first").string()) + " 2>&1 &";
  ASSERT_EQ(std::system(first.c_str()), 0);
  // Wait until it holds the lock (its lock file exists), then try.
  for (int k = 0; k < 200 && !fs::exists(out / ".reachgrasp.lock"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const CommandResult second = run_command({"run", kExample, "--out", out.string()});
  EXPECT_EQ(second.exit_code, 2) << second.err;
  EXPECT_NE(second.err.find("another reachgrasp command is writing there"), std::string::npos) << second.err;
  for (int k = 0; k < 1000 && !fs::exists(out / "result.json"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const nlohmann::json result = nlohmann::json::parse(read_file(out / "result.json"));
  EXPECT_EQ(result["config"]["hand"]["max_opening"], 2.0) << "the first run's result, alone";
  fs::remove_all(out);
  fs::remove_all(capture);
}

TEST(OutputDirectory, AnExperimentWhoseNameGivesNoDirectoryNeedsOut) {
  const fs::path scratch = scratch_directory("out_dots");
  fs::copy_file(kExample, scratch / "...ini");
  const std::string line = "cd " + quote(scratch.string()) + " && " + quote(REACHGRASP_COMMAND) + " run ...ini 2>err";
  EXPECT_EQ(WEXITSTATUS(std::system(line.c_str())), 2);
  EXPECT_NE(read_file(scratch / "err").find("gives no output directory of its own"), std::string::npos);
  EXPECT_EQ(listing(scratch), (std::vector<std::string>{"...ini", "err"})) << "nothing written in the current directory";
  fs::remove_all(scratch);
}

TEST(OutputDirectory, AFileNameThatIsNotUtf8IsWrittenNotAFailureAfterTheSearch) {
  const fs::path scratch = scratch_directory("out_latin1");
  const fs::path experiment = scratch / "caf\xe9.ini";  // Latin-1, not UTF-8
  fs::copy_file(kExample, experiment);
  const CommandResult r = run_command({"run", experiment.string(), "--out", (scratch / "out").string()});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(nlohmann::json::accept(read_file(scratch / "out" / "result.json")));
  fs::remove_all(scratch);
}

TEST(OutputDirectory, CheckToAFullDeviceIsAnError) {
  const std::string line = quote(REACHGRASP_COMMAND) + " check " + quote(kExample) + " --contacts 33,125 >/dev/full 2>/dev/null";
  EXPECT_EQ(WEXITSTATUS(std::system(line.c_str())), 2);
}

}  // namespace
}  // namespace reachgrasp::testing
