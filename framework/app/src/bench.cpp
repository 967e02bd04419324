// `reachgrasp bench` (bench.hpp): every run of a shard's cells, in threads, into the database.

#include "reachgrasp/bench.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include <unistd.h>

#include "bench_database.hpp"
#include "bench_summary.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hold.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/output_directory.hpp"
#include "reachgrasp/result.hpp"
#include "text.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {
namespace {

using text::trim;

using bench::Database;
using bench::Row;
using bench::Value;

std::string header_value(const char* key) {
  if (std::string(key) == "host") {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    return host;
  }
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0) return trim(line.substr(line.find(':') + 1));
  return "unknown";
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

double timing(const SearchResult& result, const std::string& phase) {
  for (const PhaseTiming& t : result.timing)
    if (t.phase == phase) return t.seconds;
  return 0.0;
}

Value finite_or_null(double value) { return std::isfinite(value) ? Value(value) : Value(nullptr); }

std::string insert_sql(const std::string& table, std::size_t columns) {
  std::string sql = "INSERT INTO " + table + " VALUES (";
  for (std::size_t i = 1; i <= columns; ++i) sql += (i > 1 ? ",?" : "?") + std::to_string(i);
  return sql + ")";
}

// Writes progress: a bar on a terminal, a line per run otherwise.
class Progress {
 public:
  Progress(std::ostream& out, std::size_t total, bool terminal)
      : out_(out), total_(total), terminal_(terminal), begin_(std::chrono::steady_clock::now()) {}

  void finished(const std::string& what, bool failed) {
    ++done_;
    failures_ += failed;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
    const double eta = done_ ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
    std::ostringstream line;
    line << done_ << "/" << total_ << " runs, " << failures_ << " failed, ETA " << std::fixed << std::setprecision(0)
         << eta << " s";
    if (terminal_) {
      const std::size_t width = 30, filled = total_ ? width * done_ / total_ : width;
      out_ << "\r[" << std::string(filled, '#') << std::string(width - filled, '-') << "] " << line.str() << "   "
           << std::flush;
      if (done_ == total_) out_ << "\n";
    } else {
      out_ << line.str() << ": " << what << "\n";
    }
  }

 private:
  std::ostream& out_;
  std::size_t total_, done_ = 0, failures_ = 0;
  bool terminal_;
  std::chrono::steady_clock::time_point begin_;
};

// What loading a cell polls, and its search then watches: the interrupt, no deadline.
StopToken loading_stop(const BenchOptions& options) {
  return StopToken(options.interrupt, StopToken::Clock::time_point::max());
}

// Runs the loaded cells of a shard into `db`, then writes the summary.
std::size_t run_cells(const BenchSpec& spec, const BenchOptions& options, std::size_t cell_count,
                      const std::vector<BenchCell>& cells,
                      const std::vector<std::pair<BenchCell, std::string>>& skipped, const PluginLoader& loader,
                      Database& db, std::atomic<bool>& any_run, std::ostream& progress, std::ostream& summary,
                      OutputDirectory& output) {
  db.execute(bench::kSchema);
  const std::string shard = std::to_string(options.shard) + "/" + std::to_string(options.shards);
  const std::vector<std::pair<std::string, std::string>> header = {
      {"version", REACHGRASP_VERSION},
      {"git_commit", REACHGRASP_GIT_COMMIT},
      {"build_type", REACHGRASP_BUILD_TYPE},
      {"compiler", __VERSION__},
      {"host", header_value("host")},
      {"cpu", header_value("cpu")},
      {"start_time", utc_now()},
      {"bench_file", spec.file.string()},
      {"command_line", options.command_line},
      {"bench_file_hash", spec.hash},
      {"cells", std::to_string(cell_count)},
      {"runs_per_cell", std::to_string(spec.runs_per_cell())},
      {"warmup", std::to_string(spec.warmup)}};
  for (const auto& [key, value] : header) db.query(insert_sql("header", 3), {shard, key, value});
  for (const auto& [name, seconds] : spec.reference_seconds)
    db.query(insert_sql("header", 3), {shard, std::string("reference"), name + ":" + format_number(seconds)});
  for (const auto& [cell, reason] : skipped)
    db.query(insert_sql("skipped", 4), {static_cast<std::int64_t>(cell.index), cell.experiment.stem().string(),
                                        cell.combination, reason});

  // Each cell's warm-up runs (run 0, unrecorded, with its first seed), then its runs
  // seed by seed. With --jobs > 1 a warm-up may overlap the cell's first runs.
  struct Job {
    const BenchCell* cell;
    std::size_t run;    // 0: a warm-up
    std::string seed;   // "": the experiment's own
  };
  const std::vector<std::string> seeds = spec.seeds.empty() ? std::vector<std::string>{""} : spec.seeds;
  std::vector<Job> jobs;
  for (const BenchCell& cell : cells) {
    for (std::size_t w = 0; w < spec.warmup; ++w) jobs.push_back({&cell, 0, seeds.front()});
    std::size_t run = 0;
    for (const std::string& seed : seeds)
      for (std::size_t r = 0; r < spec.runs; ++r) jobs.push_back({&cell, ++run, seed});
  }
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> failures{0};
  std::mutex write;                // guards db, bar and write_error
  std::exception_ptr write_error;  // the first run that could not be recorded: ends the benchmark
  std::atomic<bool> write_failed{false};
  Progress bar(progress, jobs.size(), ::isatty(STDERR_FILENO) && &progress == &std::cerr);
  const auto stopped = [&] { return write_failed.load() || (options.interrupt && options.interrupt->load()); };
  // Writes one row, with `write` held; false (and the error kept) when it cannot. The
  // threads' work must not throw: the first error is rethrown once they are joined.
  const auto record = [&](const char* table, const Row& row) {
    if (write_failed) return false;
    try {
      db.query(insert_sql(table, row.size()), row);
      return true;
    } catch (...) {
      write_error = std::current_exception();
      write_failed = true;
      return false;
    }
  };
  const auto worker = [&] {
    for (std::size_t j; !stopped() && (j = next++) < jobs.size();) {
      const Job& job = jobs[j];
      const BenchCell& cell = *job.cell;
      std::vector<std::string> overrides = cell.overrides;
      if (!job.seed.empty()) overrides.push_back("search.seed=" + job.seed);
      Row row = {static_cast<std::int64_t>(cell.index), static_cast<std::int64_t>(job.run),
                 job.seed.empty() ? Value(nullptr) : Value(static_cast<std::int64_t>(std::stoll(job.seed))),
                 cell.experiment.stem().string(), cell.combination};
      std::string status = "error";
      try {
        const auto begin = std::chrono::steady_clock::now();
        const Experiment experiment = load_experiment(cell.experiment, overrides, loader, loading_stop(options));
        const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const SearchResult result = run_search(experiment);
        if (result.status == SearchStatus::interrupted) return;  // not a finished run
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        status = result.status == SearchStatus::found ? "found" : "not_found";
        row[2] = static_cast<std::int64_t>(experiment.search.seed);
        row.insert(row.end(),
                   {effective_configuration_json(experiment), status,
                    std::string(to_string(result.status)), static_cast<std::int64_t>(result.icrs.size()),
                    static_cast<std::int64_t>(result.evaluations), static_cast<std::int64_t>(result.ik_solves),
                    static_cast<std::int64_t>(result.fc_calls),
                    result.has_grasp ? finite_or_null(result.ik.cost) : Value(nullptr),
                    result.has_grasp ? finite_or_null(result.quality.epsilon) : Value(nullptr), total, setup,
                    timing(result, "search"), timing(result, "start_selection"), timing(result, "icrs"),
                    timing(result, "sampling"), timing(result, "cost")});
        const std::optional<HoldReport> judged = validate_found(experiment, result);
        row.push_back(judged ? Value(std::string(to_string(judged->status))) : Value(nullptr));
      } catch (const Interrupted&) {
        return;  // not a finished run
      } catch (const std::exception& error) {
        status = "error";
        row.resize(5);
        row.insert(row.end(), {std::string("{}"), status, std::string(error.what())});
        row.resize(bench::kRunColumns.size(), nullptr);
      }
      const bool failed = status == "error";
      const std::lock_guard<std::mutex> lock(write);
      if (job.run > 0) {
        failures += failed;
        if (!record("runs", row)) return;
        any_run = true;
      }
      bar.finished(cell.experiment.stem().string() + " " + cell.combination +
                       (job.run > 0 ? " run " + std::to_string(job.run) : std::string(" warm-up")) +
                       (job.seed.empty() ? "" : " seed " + job.seed) + ": " + status,
                   failed && job.run > 0);
    }
  };
  // Threads the system cannot give (a memory limit) leave fewer in parallel: the runs and
  // their results do not depend on it, and the header records how many ran.
  std::vector<std::thread> threads;
  for (std::size_t t = 1; t < std::min(options.jobs, jobs.size()); ++t) {
    try {
      threads.emplace_back(worker);
    } catch (const std::system_error& error) {
      const std::lock_guard<std::mutex> lock(write);
      progress << "warning: --jobs " << options.jobs << ": thread " << t + 1 << " cannot be started (" << error.what()
               << "); running " << t << " in parallel\n";
      break;
    }
  }
  {
    const std::lock_guard<std::mutex> lock(write);
    record("header", {shard, std::string("jobs"), std::to_string(threads.size() + 1)});
  }
  worker();
  for (std::thread& thread : threads) thread.join();
  if (write_error) std::rethrow_exception(write_error);
  bench::write_summary(db, summary, &output);
  return failures;
}

}  // namespace

std::size_t run_bench(const BenchSpec& spec, const BenchOptions& options, std::ostream& progress,
                      std::ostream& summary) {
  if (options.shards < 1 || options.shard < 1 || options.shard > options.shards)
    throw InputError("--shard " + std::to_string(options.shard) + "/" + std::to_string(options.shards) +
                     ": expected K/N with 1 <= K <= N");
  if (options.jobs < 1 || options.jobs > 256) throw InputError("--jobs: expected 1..256");
  // Every cell of this shard is loaded first: bad input fails here, before anything is
  // written; combinations a plugin refuses are skipped with the reason.
  const PluginLoader loader(PluginLoader::default_search_path(options.plugin_path));
  const StopToken stop = loading_stop(options);
  const std::vector<BenchCell> all_cells = expand_cells(spec, stop);
  std::vector<BenchCell> cells;
  std::vector<std::pair<BenchCell, std::string>> skipped;
  for (const BenchCell& cell : all_cells) {
    if (cell.index % options.shards != options.shard - 1) continue;
    if (stop.stop_requested()) throw Interrupted(spec.file.string() + ": interrupted while loading its cells");
    try {
      load_experiment(cell.experiment, cell.overrides, loader, stop);
      cells.push_back(cell);
    } catch (const UnsupportedCombination& refusal) {
      skipped.emplace_back(cell, refusal.what());
    }
  }

  // The directory is claimed before any run (created, locked against another command,
  // summary.txt and bench.svg replaceable); bench.db never replaces an earlier one.
  OutputDirectory output(options.out, {"summary.txt", "bench.svg"});
  const fs::path database_file = output.path() / "bench.db";
  if (fs::exists(database_file))
    throw InputError(database_file.string() + ": exists already; choose another --out or remove it");
  // A database that holds no finished run is removed when the benchmark fails (a write
  // error, a lock held too long): nothing is left that a rerun would refuse as existing.
  std::atomic<bool> any_run{false};
  std::optional<Database> db;
  try {
    db.emplace(database_file, true);
    return run_cells(spec, options, all_cells.size(), cells, skipped, loader, *db, any_run, progress, summary, output);
  } catch (...) {
    db.reset();
    if (!any_run) {
      std::error_code ignored;
      fs::remove(database_file, ignored);
      fs::remove(database_file.string() + "-journal", ignored);
    }
    throw;
  }
}

}  // namespace reachgrasp
