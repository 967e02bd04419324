// Plugin libraries as an attacker or a broken build leaves them (issue 11, plugin
// loading): a truncated library used to kill `plugins` and `run` with SIGBUS (exit 135,
// no message), and `--plugin-path ''` loaded from the current directory. Now every file
// is checked before the dynamic loader maps it, `plugins` lists the good libraries and
// names each bad one, and an empty search directory is refused.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

const std::string kExample = std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex1a_rectangle_open6.1.ini";

// A directory of bad sampler libraries, each made from the real grid sampler or nothing.
fs::path bad_libraries() {
  const fs::path dir = scratch_directory("bad_plugins");
  const std::string grid = read_file(fs::path(REACHGRASP_PLUGIN_DIR) / "libreachgrasp_sampler_grid.so");
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / ("libreachgrasp_sampler_" + name + ".so"), std::ios::binary) << bytes;
  };
  write("cut_code", grid.substr(0, 8000));             // into its segments: SIGBUS before
  write("cut_tail", grid.substr(0, grid.size() - 100));  // its section headers
  write("cut_header", grid.substr(0, 30));
  write("empty", "");
  write("text", "not a library\n");
  fs::copy_file("/bin/true", dir / "libreachgrasp_sampler_program.so");  // an executable
  fs::create_directories(dir / "libreachgrasp_sampler_folder.so");
  return dir;
}

TEST(PluginFiles, PluginsListsTheGoodLibrariesAndNamesEachBadOne) {
  const fs::path dir = bad_libraries();
  const CommandResult r = run_command({"plugins", "--plugin-path", dir.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  for (const char* bad : {"cut_code.so: refused: truncated", "cut_tail.so: refused: truncated",
                          "cut_header.so: refused: not an ELF file", "empty.so: refused: not an ELF file",
                          "text.so: refused: not an ELF file", "program.so: cannot be loaded"})
    EXPECT_NE(r.err.find(bad), std::string::npos) << bad << "\n" << r.err;
  EXPECT_EQ(r.err.find("folder"), std::string::npos) << "a directory is not a library: " << r.err;
  for (const char* good : {"[sampler] plugin = grid", "[hand] plugin = sah", "[ik] plugin = lm"})
    EXPECT_NE(r.out.find(good), std::string::npos) << good;
  fs::remove_all(dir);
}

TEST(PluginFiles, ARunNamingATruncatedLibraryIsBadInputNotACrash) {
  const fs::path dir = bad_libraries();
  const fs::path out = scratch_directory("bad_plugins_out");
  for (const char* name : {"cut_code", "cut_tail", "empty"}) {
    const CommandResult r = run_command({"run", kExample, "--plugin-path", dir.string(), "--set",
                                         std::string("sampler.plugin=") + name, "--out", (out / name).string()});
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("libreachgrasp_sampler_") + name + ".so: refused"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / name)) << "nothing written";
  }
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST(PluginFiles, AnEmptySearchDirectoryIsRefusedNotTheCurrentDirectory) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"plugins", "--plugin-path", ""},
        std::vector<std::string>{"run", kExample, "--plugin-path", "", "--out", scratch_directory("empty_path").string()}}) {
    const CommandResult r = run_command(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("an empty directory name"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace reachgrasp::testing
