// The reachgrasp command: run, check, plugins (DESIGN §3).
//
// Exit status: 0 found (run) or done; 1 searched and not found (run); 2 bad input or
// configuration (nothing written); 3 an internal error (a bug: please report it).
#include <atomic>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <boost/program_options.hpp>

#include "reachgrasp/bench.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/figure.hpp"
#include "reachgrasp/hold.hpp"
#include "reachgrasp/output_directory.hpp"
#include "reachgrasp/plugin_catalog.hpp"
#include "reachgrasp/result.hpp"
#include "reachgrasp/viewer.hpp"
#include "reachgrasp/search.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace reachgrasp;

namespace {

constexpr int kExitFound = 0;
constexpr int kExitNotFound = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

// Set by SIGINT / SIGTERM: searches stop with status `interrupted`, results are still
// written (run) or every finished row kept (bench), and the exit status is 128 + signal.
std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void on_signal(int signal) {
  g_signal = signal;
  g_interrupt.store(true);
}

// Exhausted memory (`ulimit -v`, or the machine's) ends the command at once with a
// message and exit 2, from operator new's handler, without unwinding: unwinding from a
// failed allocation is not safe in every library. Eigen 3.4 allocates with malloc and
// throws bad_alloc itself (caught in main), and its DenseStorage::resize frees the old
// storage before allocating the new, so a resize that throws leaves a pointer that the
// matrix's destructor frees again; kLeastAddressSpace keeps the limit above the window
// where that happens in practice. Output files are only ever renamed into place whole;
// a temporary one left behind is removed by the next command on that directory.
[[noreturn]] void on_out_of_memory() {
  static constexpr char kMessage[] =
      "error: out of memory (the address-space limit, ulimit -v, or the machine's memory)\n";
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  std::_Exit(kExitBadInput);
}

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A file-size limit (`ulimit -f`) is then a write error (EFBIG) with its message, not
  // a death by SIGXFSZ.
  action.sa_handler = SIG_IGN;
  sigaction(SIGXFSZ, &action, nullptr);
  std::set_new_handler(on_out_of_memory);
}

// Below this address-space limit (`ulimit -v`) the libraries barely load, and allocations
// fail inside Eigen, which throws past its handler (see on_out_of_memory): refused at once.
constexpr rlim_t kLeastAddressSpace = rlim_t{32} << 20;

void check_address_space() {
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return;
  if (limit.rlim_cur < kLeastAddressSpace)
    throw InputError("the address-space limit (ulimit -v) is " + std::to_string(limit.rlim_cur >> 10) +
                     " KiB; reachgrasp needs at least " + std::to_string(kLeastAddressSpace >> 10) + " KiB");
  // Each thread's own malloc arena reserves 64 MiB of address space; when the limit
  // refuses one, glibc 2.36 crashes in free() (`bench --jobs 16` under 100 MB). One arena
  // for all threads instead.
  ::mallopt(M_ARENA_MAX, 1);
}

int interrupted_exit_code() { return 128 + static_cast<int>(g_signal); }

// What loading polls, and what the search and check then watch: the signals, no deadline
// (max_seconds is the search's own budget).
StopToken interrupt_token() { return StopToken(&g_interrupt, StopToken::Clock::time_point::max()); }

const char* kUsage =
    "usage: reachgrasp run EXPERIMENT [--set section.key=value]... [--out DIR] [--plugin-path DIR]...\n"
    "       reachgrasp check EXPERIMENT --contacts i,j,... [--set section.key=value]... [--plugin-path DIR]...\n"
    "       reachgrasp validate RESULT.json [--set section.key=value]... [--plugin-path DIR]...\n"
    "       reachgrasp hand HAND.ini|EXPERIMENT [--set hand.key=value]... [--out DIR] [--plugin-path DIR]...\n"
    "       reachgrasp plugins [--plugin-path DIR]...\n"
    "       reachgrasp bench BENCH.ini [--out DIR] [--shard K/N] [--jobs J] [--plugin-path DIR]...\n"
    "       reachgrasp bench merge [--allow-missing] OUT.db IN.db...\n"
    "       reachgrasp bench summary BENCH.db\n"
    "       reachgrasp bench report BENCH.db [--out FILE.html]\n"
    "       reachgrasp --help | --version\n";

struct CommandLine {
  std::string experiment;  // or the benchmark file
  std::string shard;       // bench: K/N
  std::size_t jobs = 1;    // bench
  std::vector<std::string> overrides;
  std::string out;
  std::string contacts;
  std::vector<std::string> plugin_paths;
};

// Parses the arguments after the command word against that command's options.
CommandLine parse(const std::string& command, const std::vector<std::string>& args, bool& help) {
  CommandLine line;
  po::options_description options("options of 'reachgrasp " + command + "'");
  options.add_options()("help,h", "this help")(
      "plugin-path", po::value(&line.plugin_paths)->composing(),
      "directory searched for plugins before REACHGRASP_PLUGIN_PATH and the installed ones (repeatable)");
  if (command != "plugins")
    options.add_options()("experiment", po::value(&line.experiment),
                          command == "bench"      ? "the benchmark file"
                          : command == "hand"     ? "a hand file (hands/*/hand.ini) or an experiment file"
                          : command == "validate" ? "the result.json of a run that found a grasp"
                                              : "the experiment file (INI)");
  if (command == "run" || command == "check" || command == "hand" || command == "validate")
    options.add_options()("set", po::value(&line.overrides)->composing(),
                          "override a key: --set section.key=value (repeatable)");
  if (command == "run") options.add_options()("out", po::value(&line.out), "output directory (default out/<experiment name>)");
  if (command == "bench")
    options.add_options()("out", po::value(&line.out), "output directory (default bench/<benchmark name>)")(
        "shard", po::value(&line.shard), "run every N-th cell, the K-th of them: K/N")(
        "jobs", po::value(&line.jobs), "cells run in parallel threads");
  if (command == "hand")
    options.add_options()("out", po::value(&line.out),
                          "write hand.json and hand.html (the hand at rest and its postures) here");
  if (command == "check") options.add_options()("contacts", po::value(&line.contacts), "contact indices i,j,... in finger order");
  po::positional_options_description positional;
  if (command != "plugins") positional.add("experiment", 1);
  po::variables_map values;
  try {
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), values);
    po::notify(values);
  } catch (const po::error& error) {
    throw InputError(std::string("reachgrasp ") + command + ": " + error.what() + "\n" + kUsage);
  }
  help = values.count("help") > 0;
  if (help) std::cout << kUsage << "\n" << options << "\n";
  else if (command != "plugins" && line.experiment.empty())
    throw InputError("reachgrasp " + command + ": missing " +
                     (command == "bench"      ? "BENCH"
                      : command == "hand"     ? "HAND.ini or EXPERIMENT"
                      : command == "validate" ? "RESULT.json"
                                              : "EXPERIMENT") +
                     " file\n" + kUsage);
  else if (command == "check" && line.contacts.empty())
    throw InputError("reachgrasp check: missing --contacts i,j,...\n" + std::string(kUsage));
  return line;
}

std::vector<fs::path> plugin_path(const CommandLine& line) {
  return PluginLoader::default_search_path({line.plugin_paths.begin(), line.plugin_paths.end()});
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

// On a terminal, a search that takes longer than a second shows what it has done so far
// on one line of stderr, rewritten every half second and cleared when the search ends.
class ProgressLine {
 public:
  explicit ProgressLine(const SearchProgress& progress) : progress_(progress) {
    if (::isatty(STDERR_FILENO)) thread_ = std::thread([this] { show(); });
  }
  ~ProgressLine() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  void show() {
    using namespace std::chrono_literals;
    const auto begin = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    const auto finished = [this] { return done_; };
    if (wake_.wait_for(lock, 1s, finished)) return;
    do {
      std::fprintf(stderr, "\rsearching: %.1f s, %zu start(s), %zu ICRS, %zu cost evaluations\033[K",
                   seconds_since(begin), progress_.starts.load(), progress_.icrs.load(), progress_.evaluations.load());
      std::fflush(stderr);
    } while (!wake_.wait_for(lock, 500ms, finished));
    std::fputs("\r\033[K", stderr);
  }

  const SearchProgress& progress_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false;
  std::thread thread_;
};

// A mesh used as repaired, not as read, and what may be wrong: on standard error, one line
// each.
void print_warnings(const Experiment& experiment) {
  for (const std::string& repair : experiment.object_repairs)
    std::cerr << "warning: " << experiment.object_spec.file.string() << ": " << repair << "\n";
  for (const std::string& warning : experiment.warnings) std::cerr << "warning: " << warning << "\n";
}

// "Validated (mujoco): held in 6 of 6 directions." or why it could not judge.
std::string hold_summary(const std::string& validator, const HoldReport& report) {
  if (report.status == HoldReport::Status::failed) return "Validation (" + validator + ") failed: " + report.message + ".";
  std::size_t held = 0;
  for (const HoldDirection& d : report.directions) held += d.held;
  return "Validated (" + validator + "): " + to_string(report.status) + ", in " + std::to_string(held) + " of " +
         std::to_string(report.directions.size()) + " directions.";
}

int run(const CommandLine& line) {
  const auto begin = std::chrono::steady_clock::now();
  const PluginLoader loader(plugin_path(line));
  const Experiment experiment = load_experiment(line.experiment, line.overrides, loader, interrupt_token());
  print_warnings(experiment);
  OutputDirectory output(line.out.empty() ? default_output_directory("out", line.experiment) : fs::path(line.out),
                         {"result.json", "figure.svg", "view.html"});
  const fs::path& out = output.path();
  const double setup_seconds = seconds_since(begin);

  SearchProgress progress;
  const SearchResult result = [&] {
    const ProgressLine shown(progress);
    return run_search(experiment, &progress);
  }();
  const std::optional<HoldReport> validation = validate_found(experiment, result);
  std::vector<std::pair<std::string, std::string>> files;
  FigureOptions figure;
  figure.friction = experiment.problem->friction().mu;
  figure.finger_names = experiment.hand->finger_names();
  figure.title = fs::path(line.experiment).filename().string() + ": " + to_string(result.status);
  if (experiment.output.figure) files.emplace_back("figure.svg", render_figure_svg(*experiment.problem, result, figure));
  const double total_seconds = seconds_since(begin);
  files.insert(files.begin(), {"result.json", result_json(experiment, result,
                                                         {{"setup", setup_seconds}, {"total", total_seconds}},
                                                         validation ? &*validation : nullptr)});
  // A 3-D object's page (three.js inlined), when three.js is at hand.
  std::string view_note;
  if (experiment.output.view && !experiment.problem->planar()) {
    if (const std::optional<ThreeJs> three = find_three_js(&view_note))
      files.emplace_back("view.html", render_viewer_html(files.front().second, *three, figure.title));
    else
      view_note = " (no view.html: " + view_note + ")";
  }
  output.commit(files);

  const bool found = result.status == SearchStatus::found;
  std::ostringstream summary;
  // One statement of the outcome: found, the grasp; else why not, and the cheapest grasp.
  if (found) summary << "found: grasp ";
  else summary << "not found (" << to_string(result.status) << "): " << result.message << "." << (result.has_grasp ? " Cheapest grasp evaluated " : "");
  if (result.has_grasp)
    summary << result.grasp.to_string() << ", R = " << result.ik.cost << ", epsilon = " << result.quality.epsilon << ".";
  summary << " " << result.icrs.size() << " ICRS from " << result.starts.size() << " start(s), "
          << result.evaluations << " cost evaluations, " << result.fc_calls << " FC tests; search "
          << result.timing.back().seconds << " s, total " << total_seconds << " s. Wrote " << (out / "result.json").string()
          << (experiment.output.figure ? " and figure.svg" : "")
          << (files.back().first == "view.html" ? " and view.html" : "") << "." << view_note;
  if (validation) summary << " " << hold_summary(experiment.validator->name(), *validation);
  std::cout << summary.str() << "\n";
  if (result.status == SearchStatus::interrupted) return interrupted_exit_code();
  return found ? kExitFound : kExitNotFound;
}

// Judges the grasp of a result.json by the experiment's [validate] plugin (mujoco where it
// names none), loaded as the run was, and writes the judgement into the file.
int validate(const CommandLine& line) {
  const fs::path file = line.experiment;
  std::ifstream in(file, std::ios::binary);
  std::error_code error;
  if (!fs::is_regular_file(file, error) || !in) throw InputError(file.string() + ": no such file, or not a regular file");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const RecordedGrasp recorded = read_recorded_grasp(text, file.string());
  std::vector<std::string> overrides = recorded.overrides;
  overrides.insert(overrides.end(), line.overrides.begin(), line.overrides.end());
  const PluginLoader loader(plugin_path(line));
  Experiment experiment = load_experiment(recorded.experiment, overrides, loader, interrupt_token());
  if (!experiment.validator) {
    overrides.push_back("validate.plugin=mujoco");
    experiment = load_experiment(recorded.experiment, overrides, loader, interrupt_token());
  }
  if (recorded.variables.size() != static_cast<Eigen::Index>(experiment.hand->variable_count()))
    throw InputError(file.string() + ": grasp.variables has " + std::to_string(recorded.variables.size()) +
                     " values, the hand of " + recorded.experiment + " " +
                     std::to_string(experiment.hand->variable_count()));
  check_contacts(recorded.grasp, experiment.hand->finger_count(), experiment.problem->size(), file.string());
  const std::optional<HoldPlan> plan = plan_hold(experiment, recorded.grasp, recorded.variables);
  if (!plan)
    throw InputError(file.string() + ": " + recorded.experiment + ": a planar object, or a hand ('" +
                     experiment.hand->name() + "') without the articulation a simulation needs");
  const HoldReport report = validate_hold(experiment, *experiment.validator, *plan);
  OutputDirectory output(file.parent_path().empty() ? fs::path(".") : file.parent_path(), {file.filename().string()});
  output.commit({{file.filename().string(), with_validation(text, experiment.validator->name(), report)}});
  std::cout << hold_summary(experiment.validator->name(), report) << " Wrote " << file.string() << ".\n";
  return report.status == HoldReport::Status::held ? kExitFound : kExitNotFound;
}

int check(const CommandLine& line) {
  const PluginLoader loader(plugin_path(line));
  const Experiment experiment = load_experiment(line.experiment, line.overrides, loader, interrupt_token());
  print_warnings(experiment);
  std::cout << check_contacts_json(experiment, line.contacts) << std::flush;
  if (!std::cout) throw InputError("standard output: cannot write the result (" + std::string(std::strerror(errno)) + ")");
  return g_interrupt.load() ? interrupted_exit_code() : 0;
}

int hand(const CommandLine& line) {
  const PluginLoader loader(plugin_path(line));
  const LoadedHand loaded = load_hand(line.experiment, line.overrides, loader);
  for (const std::string& warning : loaded.hand->warnings())
    std::cerr << "warning: " << line.experiment << ": [hand]: " << warning << "\n";
  const HandReport report = hand_report(loaded);
  std::string written;
  if (!line.out.empty()) {
    OutputDirectory output(line.out, {"hand.json", "hand.html"});
    std::vector<std::pair<std::string, std::string>> files = {{"hand.json", report.json}};
    std::string why;
    if (const std::optional<ThreeJs> three = find_three_js(&why))
      files.emplace_back("hand.html", render_viewer_html(report.json, *three, fs::path(line.experiment).string()));
    output.commit(files);
    written = "Wrote " + (output.path() / "hand.json").string() +
              (files.size() == 2 ? " and hand.html" : " (no hand.html: " + why + ")") + ".\n";
  }
  std::cout << report.text << written << std::flush;
  if (!std::cout)
    throw InputError("standard output: cannot write the report (" + std::string(std::strerror(errno)) + ")");
  return 0;
}

int bench(const CommandLine& line, const std::string& command_line) {
  BenchOptions options;
  options.out = line.out.empty() ? default_output_directory("bench", line.experiment) : fs::path(line.out);
  options.jobs = line.jobs;
  options.plugin_path = {line.plugin_paths.begin(), line.plugin_paths.end()};
  options.command_line = command_line;
  options.interrupt = &g_interrupt;
  if (!line.shard.empty()) {
    const auto slash = line.shard.find('/');
    const auto number = [&](std::string_view digits, std::size_t& value) {
      const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      return !digits.empty() && error == std::errc() && end == digits.data() + digits.size();
    };
    std::size_t k = 0, n = 0;
    const std::string_view text(line.shard);
    if (slash == std::string::npos || !number(text.substr(0, slash), k) || !number(text.substr(slash + 1), n) || k < 1 ||
        k > n)
      throw InputError("--shard " + line.shard + ": expected K/N with 1 <= K <= N, e.g. --shard 2/4");
    options.shard = k;
    options.shards = n;
  }
  const BenchSpec spec = read_bench_file(line.experiment);
  const std::size_t failures = run_bench(spec, options, std::cerr, std::cout);
  std::cout << "Wrote " << (options.out / "bench.db").string() << ", summary.txt and bench.svg.\n";
  if (g_interrupt.load()) return interrupted_exit_code();
  return failures == 0 ? 0 : kExitNotFound;
}

int plugins(const CommandLine& line) {
  const PluginLoader loader(plugin_path(line));
  std::cout << "plugin search path:\n";
  for (const fs::path& dir : loader.search_path()) std::cout << "  " << dir.string() << "\n";
  std::vector<std::string> refused;
  for (const PluginDescription& plugin : describe_plugins(loader, &refused)) {
    const PluginInfo& info = plugin.info;
    std::cout << "\n[" << plugin_section(info.kind) << "] plugin = " << info.name << "\n  " << info.summary << "\n  library: "
              << info.file.string() << "\n";
    if (!plugin.capabilities.empty()) std::cout << "  capabilities: " << plugin.capabilities << "\n";
    if (plugin.options.empty()) std::cout << "  options: none\n";
    else std::cout << plugin.options_help;
  }
  for (const std::string& why : refused) std::cerr << "error: " << why << "\n";
  return refused.empty() ? 0 : kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  install_signal_handlers();
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    check_address_space();
    if (args.empty()) throw InputError(std::string("reachgrasp: missing command\n") + kUsage);
    const std::string command = args.front();
    if (command == "--help" || command == "-h" || command == "help") {
      std::cout << kUsage;
      return 0;
    }
    if (command == "--version") {
      // Where this command lives and finds its plugins and experiments: <prefix>/bin.
      const std::filesystem::path prefix = PluginLoader::installation_prefix();
      const std::filesystem::path experiments = prefix / "share/reachgrasp/experiments";
      std::cout << "reachgrasp " << REACHGRASP_VERSION_STRING << "\nprefix: " << prefix.string() << "\n";
      if (std::filesystem::is_directory(experiments)) std::cout << "experiments: " << experiments.string() << "\n";
      std::cout << "plugin path:";
      for (const std::filesystem::path& dir : PluginLoader::default_search_path({})) std::cout << " " << dir.string();
      std::cout << "\n";
      return 0;
    }
    if (command == "bench" && args.size() > 1 && (args[1] == "merge" || args[1] == "summary" || args[1] == "report")) {
      std::vector<std::string> files;
      bool allow_missing = false;
      std::string report;
      for (auto arg = args.begin() + 2; arg != args.end(); ++arg) {
        if (*arg == "--help" || *arg == "-h") {
          std::cout << kUsage;
          return 0;
        }
        if (*arg == "--allow-missing" && args[1] == "merge") allow_missing = true;
        else if (*arg == "--out" && args[1] == "report" && report.empty()) {
          if (++arg == args.end() || arg->empty())
            throw InputError(std::string("reachgrasp bench report: --out needs a file name\n") + kUsage);
          report = *arg;
        } else if (arg->rfind('-', 0) == 0)  // an option, not a database: never a file named so
          throw InputError("reachgrasp bench " + args[1] + ": unknown option '" + *arg + "'\n" + kUsage);
        else files.push_back(*arg);
      }
      if (args[1] != "merge" && files.size() != 1)
        throw InputError("reachgrasp bench " + args[1] + ": expected one BENCH.db\n" + kUsage);
      if (args[1] == "summary") {
        summarise_bench_database(files[0], std::cout);
        return 0;
      }
      if (args[1] == "report") {
        std::cout << "Wrote " << write_bench_report(files[0], report).string() << ".\n";
        return 0;
      }
      if (files.size() < 2) throw InputError(std::string("reachgrasp bench merge: expected OUT.db IN.db...\n") + kUsage);
      const std::vector<std::size_t> missing =
          merge_bench_databases(files[0], {files.begin() + 1, files.end()}, allow_missing);
      std::cout << "Merged " << files.size() - 1 << " database(s) into " << files[0] << ".";
      if (!missing.empty()) std::cout << " " << missing.size() << " cell(s) lack runs (--allow-missing).";
      std::cout << "\n";
      return 0;
    }
    if (command != "run" && command != "check" && command != "hand" && command != "plugins" && command != "bench" &&
        command != "validate")
      throw InputError("reachgrasp: unknown command '" + command + "'\n" + kUsage);
    args.erase(args.begin());
    bool help = false;
    const CommandLine line = parse(command, args, help);
    if (help) return 0;
    if (command == "run") return run(line);
    if (command == "check") return check(line);
    if (command == "validate") return validate(line);
    if (command == "hand") return hand(line);
    if (command == "bench") {
      std::string command_line = "reachgrasp";
      for (int i = 1; i < argc; ++i) command_line += std::string(" ") + argv[i];
      return bench(line, command_line);
    }
    return plugins(line);
  } catch (const InputError& error) {  // PluginError too: a plugin's code while loading or reporting
    std::cerr << "error: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const Interrupted& stopped) {
    std::cerr << "interrupted: " << stopped.what() << "\n";
    return interrupted_exit_code();
  } catch (const std::bad_alloc&) {  // thrown by Eigen, which does not call the new-handler
    on_out_of_memory();
  } catch (const std::exception& error) {
    std::cerr << "internal error: " << error.what() << "\n";
    return kExitInternal;
  }
}
