// Input files an attacker or a slip of the hand gives (issue 11, readers): `run /dev/zero`
// used to grow to 16.7 GB ignoring SIGTERM, a FIFO blocked for ever. Every reader now
// takes only a regular file under a size cap, and says which.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

TEST(InputFiles, DevicesPipesDirectoriesAndHugeFilesAreRefusedAtOnce) {
  const fs::path dir = scratch_directory("input_files");
  ASSERT_EQ(::mkfifo((dir / "fifo.ini").c_str(), 0644), 0);
  std::ofstream(dir / "huge.ini") << std::string(2 << 20, '#');
  fs::create_directories(dir / "folder.ini");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/dev/zero", "is not a regular file"},
      {(dir / "fifo.ini").string(), "is not a regular file"},
      {(dir / "folder.ini").string(), "is not a regular file"},
      {(dir / "huge.ini").string(), "more than the 1048576 allowed for the experiment file"},
      {(dir / "missing.ini").string(), "no such file; expected the experiment file"}};
  for (const auto& [file, message] : cases)
    for (const char* command : {"run", "check", "bench"}) {
      std::vector<std::string> args = {command, file, "--out", (dir / "out").string()};
      if (std::string(command) == "check") args = {command, file, "--contacts", "1,2"};
      const CommandResult r = run_command(args);
      EXPECT_EQ(r.exit_code, 2) << command << " " << file << ": " << r.err;
      // The benchmark reader names its own kind of file.
      std::string expected = message;
      if (const auto at = expected.find("experiment file"); at != std::string::npos && std::string(command) == "bench")
        expected.replace(at, 10, "benchmark");
      EXPECT_NE(r.err.find(expected), std::string::npos) << command << " " << file << ": " << r.err;
      EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written";
    }
  fs::remove_all(dir);
}

TEST(InputFiles, AnObjectDataFileThatIsADeviceIsRefused) {
  const fs::path dir = scratch_directory("input_object");
  std::ofstream(dir / "device.ini") << "[object]\nshape = polygon\nfile = /dev/zero\n[hand]\nplugin = two_finger_opening\n";
  const CommandResult r = run_command({"run", (dir / "device.ini").string(), "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/dev/zero: is not a regular file"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

// A plugin section's include file: its keys join the section's; the section's own and a
// --set win; a header in it, an include outside a plugin section or a missing file is
// bad input naming it.
TEST(InputFiles, IncludeFilesGiveASectionTheKeysItDoesNotGiveItself) {
  const fs::path dir = scratch_directory("input_include");
  std::ofstream(dir / "hand.ini") << "# the hand's keys\nmax_opening = 2\n";
  const std::string base = "[object]\nshape = rectangle\nwidth = 12\nheight = 6\npoints = 40\n[hand]\n"
                           "plugin = two_finger_opening\ninclude = hand.ini\n";
  std::ofstream(dir / "a.ini") << base;
  std::ofstream(dir / "b.ini") << base << "max_opening = 3\n";
  const auto opening = [&](const std::string& file, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", (dir / file).string(), "--out", (dir / ("out_" + file)).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult r = run_command(args);
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
    const auto result = nlohmann::json::parse(read_file(dir / ("out_" + file) / "result.json"));
    return result["config"]["hand"]["max_opening"].get<double>();
  };
  EXPECT_EQ(opening("a.ini", {}), 2.0);
  EXPECT_EQ(opening("b.ini", {}), 3.0);
  EXPECT_EQ(opening("a.ini", {"--set", "hand.max_opening=4"}), 4.0);

  std::ofstream(dir / "headed.ini") << "[hand]\nmax_opening = 2\n";
  std::ofstream(dir / "c.ini") << "[object]\nshape = rectangle\ninclude = hand.ini\n[hand]\nplugin = two_finger_opening\n";
  const std::vector<std::pair<std::vector<std::string>, std::string>> bad = {
      {{"--set", "hand.include=missing.ini"}, "include = missing.ini: "},
      {{"--set", "hand.include=headed.ini"}, "an include file holds the keys of one section, without headers"},
  };
  for (const auto& [extra, message] : bad) {
    std::vector<std::string> args = {"run", (dir / "a.ini").string(), "--out", (dir / "bad").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const CommandResult r = run_command(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  const CommandResult r = run_command({"run", (dir / "c.ini").string(), "--out", (dir / "bad").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("c.ini:3: [object] include: only plugin sections"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad")) << "nothing written";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
