// SIGINT / SIGTERM during `run` or `bench` stop cleanly: a result with status
// `interrupted` (run) or every finished row kept (bench), exit 130 / 143, and no
// half-written file. The signal is sent by the test to a real process.
#include <chrono>
#include <csignal>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include "command.hpp"

extern char** environ;

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

// A search that would run for hours: the SAH on the ellipse (ex4) with tolerances no
// configuration meets, so that it walks and restarts without end through a grasp space
// of 1000^4 grasps, every cost an IK of milliseconds. (A two-finger search is no longer
// endless: it explores the whole FC region of a 200-point object in a fraction of a
// second.)
const std::vector<std::string> kEndless = {
    "--set", "search.reach_tolerance=1e-9",      "--set", "search.finger_tolerance=1e-9",
    "--set", "search.max_starts=100000000",      "--set", "search.max_iterations=100000000",
    "--set", "search.max_evaluations=100000000", "--set", "search.max_seconds=3600"};

pid_t spawn(const std::vector<std::string>& args, const fs::path& output) {
  std::vector<std::string> argv_strings = {REACHGRASP_COMMAND};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& arg : argv_strings) argv.push_back(arg.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, (output.string() + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

int interrupt_and_wait(pid_t pid, int signal, std::chrono::milliseconds after) {
  std::this_thread::sleep_for(after);
  kill(pid, signal);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

class InterruptRun : public ::testing::TestWithParam<int> {};

TEST_P(InterruptRun, WritesAnInterruptedResultAndExitsWith128PlusTheSignal) {
  const int signal = GetParam();
  const fs::path dir = scratch_directory("interrupt_run_" + std::to_string(signal));
  std::vector<std::string> args = {"run", paper_experiment("ex4_sah_ellipse"), "--out", (dir / "out").string()};
  args.insert(args.end(), kEndless.begin(), kEndless.end());
  const pid_t pid = spawn(args, dir / "stdout");
  EXPECT_EQ(interrupt_and_wait(pid, signal, std::chrono::milliseconds(700)), 128 + signal);
  ASSERT_TRUE(fs::exists(dir / "out/result.json")) << read_file(dir / "stdout.err");
  const nlohmann::json result = nlohmann::json::parse(read_file(dir / "out/result.json"));
  EXPECT_EQ(result["status"], "interrupted");
  EXPECT_EQ(result["search"]["termination"], "interrupted");
  EXPECT_GT(result["search"]["fc_calls"].get<int>(), 0);  // the search had begun (how far depends on speed)
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << "left " << entry.path();
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, InterruptRun, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& info) { return info.param == SIGINT ? "SIGINT" : "SIGTERM"; });

// One IK call that would run for minutes (NLopt's COBYLA with no tolerance and no
// evaluation limit on the SAH): before the stop token, max_seconds and signals were
// checked only between IK calls, so max_seconds = 1 ran 9 s to minutes and SIGTERM was
// ignored. Now the solver polls the search's stop token.
std::vector<std::string> endless_ik_run(const fs::path& dir, const std::string& max_seconds) {
  return {"run",   paper_experiment("ex3_sah_rectangle"), "--out", (dir / "out").string(),
          "--set", "search.max_seconds=" + max_seconds,   "--set", "ik.plugin=nlopt",
          "--set", "ik.algorithm=LN_COBYLA",               "--set", "ik.max_iterations=100000000",
          "--set", "ik.xtol_rel=0",                        "--set", "ik.ftol_rel=0"};
}

TEST(InterruptIk, TheTimeLimitEndsAnIkCallInProgress) {
  const fs::path dir = scratch_directory("interrupt_ik_time");
  const pid_t pid = spawn(endless_ik_run(dir, "1"), dir / "stdout");
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 1) << read_file(dir / "stdout.err");
  const nlohmann::json result = nlohmann::json::parse(read_file(dir / "out/result.json"));
  EXPECT_EQ(result["search"]["termination"], "time_limit");
  // Within the time limit and its last poll, not after a minute-long solve: a bound loose
  // enough for any machine.
  EXPECT_LT(result["timing"]["search"].get<double>(), 20.0);
  EXPECT_NE(result["grasp"]["ik"]["message"].get<std::string>().find("FORCED_STOP: stopped"), std::string::npos)
      << result["grasp"]["ik"]["message"];
  fs::remove_all(dir);
}

TEST(InterruptIk, SigtermEndsAnIkCallInProgress) {
  const fs::path dir = scratch_directory("interrupt_ik_signal");
  const pid_t pid = spawn(endless_ik_run(dir, "3600"), dir / "stdout");
  EXPECT_EQ(interrupt_and_wait(pid, SIGTERM, std::chrono::milliseconds(700)), 128 + SIGTERM);
  const nlohmann::json result = nlohmann::json::parse(read_file(dir / "out/result.json"));
  EXPECT_EQ(result["status"], "interrupted");
  fs::remove_all(dir);
}

TEST(InterruptBench, KeepsEveryFinishedRowAndExits143) {
  const fs::path dir = scratch_directory("interrupt_bench");
  // Three quick ex1a cells, then three endless ones.
  std::ofstream(dir / "endless.ini") << "[object]\nshape = ellipse\na = 45\nb = 30\npoints = 1000\n[contact]\n"
                                        "friction = 0.08\n[hand]\nplugin = sah\n[ik]\nplugin = lm\nstarts = 2\n"
                                        "[search]\nreach_tolerance = 1e-9\nfinger_tolerance = 1e-9\n"
                                        "max_starts = 100000000\nmax_iterations = 100000000\n"
                                        "max_evaluations = 100000000\nmax_seconds = 3600\n";
  std::ofstream(dir / "bench.ini") << "experiment = " << paper_experiment("ex1a_rectangle_open6.1") << "\n"
                                   << "experiment = endless.ini\nsearch.seed = 1..3\n";
  const pid_t pid = spawn({"bench", (dir / "bench.ini").string(), "--out", (dir / "out").string()}, dir / "stdout");
  EXPECT_EQ(interrupt_and_wait(pid, SIGTERM, std::chrono::milliseconds(1500)), 143) << read_file(dir / "stdout.err");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open_v2((dir / "out/bench.db").c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  int rows = -1;
  char* error = nullptr;
  sqlite3_exec(db, "PRAGMA integrity_check", nullptr, nullptr, &error);
  EXPECT_EQ(error, nullptr);
  sqlite3_exec(
      db, "SELECT COUNT(*) FROM runs WHERE status = 'found'",
      [](void* out, int, char** values, char**) {
        *static_cast<int*>(out) = std::atoi(values[0]);
        return 0;
      },
      &rows, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(rows, 3) << "the three quick ex1a runs finished and were kept";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
