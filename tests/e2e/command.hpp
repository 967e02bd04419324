#pragma once
// Runs the reachgrasp command as a user would, capturing exit status and output.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

namespace reachgrasp::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// A fresh, empty directory for one test, removed by the caller when it wishes.
inline std::filesystem::path scratch_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("reachgrasp_e2e_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline CommandResult run_command(const std::vector<std::string>& args) {
  static int counter = 0;
  const auto capture = scratch_directory("capture" + std::to_string(counter++));
  std::string line = quote(REACHGRASP_COMMAND);
  for (const std::string& arg : args) line += " " + quote(arg);
  line += " >" + quote((capture / "out").string()) + " 2>" + quote((capture / "err").string());
  const int status = std::system(line.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_file(capture / "out");
  result.err = read_file(capture / "err");
  std::filesystem::remove_all(capture);
  return result;
}

// What a `reachgrasp run` gave: its exit status and output, and the files it wrote (a
// null result and an empty figure when it wrote none).
struct RunOutcome {
  CommandResult command;
  nlohmann::json result;
  std::string figure;
};

// Runs `reachgrasp run EXPERIMENT --out DIR EXTRA...` in a scratch directory named after
// `tag`, reads what it wrote, and removes the directory.
inline RunOutcome run_experiment(const std::string& experiment, const std::vector<std::string>& extra,
                                 const std::string& tag) {
  const std::filesystem::path out = scratch_directory(tag);
  std::vector<std::string> args = {"run", experiment, "--out", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  RunOutcome outcome;
  outcome.command = run_command(args);
  if (std::filesystem::exists(out / "result.json")) outcome.result = nlohmann::json::parse(read_file(out / "result.json"));
  if (std::filesystem::exists(out / "figure.svg")) outcome.figure = read_file(out / "figure.svg");
  std::filesystem::remove_all(out);
  return outcome;
}

inline std::string paper_experiment(const std::string& name) {
  return std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/" + name + ".ini";
}

}  // namespace reachgrasp::testing
