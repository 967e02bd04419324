#pragma once
// Comparative benchmarks: a benchmark file expands into cells (experiment × one value
// per varied key), each run `runs` times; every run becomes a row of an SQLite
// database (schema in README.md, "Benchmarks").

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

// A benchmark file: INI-like `key = value` lines, `#` and `;` comments, no sections.
//   experiment = PATH          repeatable, relative to the benchmark file
//   seeds = A..B               each cell runs once per seed (search.seed), e.g. 1..10
//   runs = R                   runs per cell and seed (>= 1, default 1): timing repeats of one search
//   warmup = N                 unrecorded runs of each cell before its recorded ones (default 0)
//   section.key = A B C        alternatives of an experiment key; `1..20` is an integer
//                              range, `5.5..6.5:0.25` one with a step
//   reference = NAME:SECONDS   a reported time for experiment NAME (file stem), repeatable
struct BenchSpec {
  std::filesystem::path file;
  std::string hash;  // of the file's content (16 hex digits), recorded so that merge can check shards
  std::vector<std::filesystem::path> experiments;
  std::vector<std::string> seeds;  // empty: each experiment's own search.seed
  std::size_t runs = 1;
  std::size_t warmup = 0;
  // The recorded runs of one cell: runs per seed times the seeds (one without the key).
  std::size_t runs_per_cell() const { return runs * std::max<std::size_t>(seeds.size(), 1); }
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;  // in file order
  std::map<std::string, double> reference_seconds;                     // by experiment stem
};

// Reads and checks a benchmark file; InputError naming file, line and key.
BenchSpec read_bench_file(const std::filesystem::path& file);

// One combination: an experiment and one value for each axis (as --set overrides).
struct BenchCell {
  std::size_t index = 0;  // position in the Cartesian product, 0-based
  std::filesystem::path experiment;
  std::vector<std::string> overrides;  // "section.key=value"
  std::string combination;             // "section.key=value section.key=value" (empty: none)
};

// The Cartesian product, experiments outermost, then the axes in file order (the last
// axis varies fastest). Throws Interrupted when `stop` asks.
std::vector<BenchCell> expand_cells(const BenchSpec& spec, const StopToken& stop = {});

struct BenchOptions {
  std::filesystem::path out = "bench";     // directory of bench.db, summary.txt, plots
  std::size_t shard = 1;                   // run the cells with index % shards == shard - 1
  std::size_t shards = 1;
  std::size_t jobs = 1;                    // cells run in parallel threads
  std::vector<std::filesystem::path> plugin_path;  // as for `run`
  std::string command_line;                // recorded in the header table
  const std::atomic<bool>* interrupt = nullptr;  // set (e.g. on SIGINT): finish no further run
};

// Runs the shard's cells, writing one row per run (each in its own transaction, so an
// interrupted benchmark keeps every finished row), then the summary and plots.
// Progress goes to `progress` (a bar on a terminal), the summary to `summary`.
// Returns the number of failed runs (errors, not "not found"). When `interrupt` is set,
// runs in flight stop, are not recorded, and no further run starts.
std::size_t run_bench(const BenchSpec& spec, const BenchOptions& options, std::ostream& progress,
                      std::ostream& summary);

// Merges shard databases into a new database `out`. Refuses (InputError, nothing written)
// shards of different benchmarks (file content, shard count N, cells, runs per cell), a
// shard given twice or overlapping rows, and, unless `allow_missing`, a merge in which a
// cell lacks runs (a shard absent or interrupted). Returns the cells lacking runs.
std::vector<std::size_t> merge_bench_databases(const std::filesystem::path& out,
                                               const std::vector<std::filesystem::path>& inputs, bool allow_missing);

// Prints the summary of a database (writes nothing).
void summarise_bench_database(const std::filesystem::path& database, std::ostream& summary);

// Writes one HTML page (`report`, default report.html beside the database) with the
// header, the plot and the tables of the summary; returns its path. Nothing is written
// when the database cannot be read.
std::filesystem::path write_bench_report(const std::filesystem::path& database, const std::filesystem::path& report);

}  // namespace reachgrasp
