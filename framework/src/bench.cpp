#include "reachgrasp/bench.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include <unistd.h>

#include "bench_database.hpp"
#include "reachgrasp/error.hpp"
#include "text.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/output_directory.hpp"
#include "reachgrasp/result.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {
namespace {

using text::trim;

using bench::Database;
using bench::Row;
using bench::Value;

// "1..20" → 1 2 ... 20; anything else is itself.
void expand_value(const std::string& word, const std::string& where, std::vector<std::string>& out) {
  const auto dots = word.find("..");
  if (dots == std::string::npos) {
    out.push_back(word);
    return;
  }
  long first = 0, last = 0;
  std::size_t used_first = 0, used_last = 0;
  try {
    first = std::stol(word.substr(0, dots), &used_first);
    last = std::stol(word.substr(dots + 2), &used_last);
  } catch (const std::exception&) {
    used_first = 0;
  }
  if (used_first != dots || used_last != word.size() - dots - 2 || first > last || last - first > 100000)
    throw InputError(where + ": expected a range FIRST..LAST of integers with FIRST <= LAST, got '" + word + "'");
  for (long v = first; v <= last; ++v) out.push_back(std::to_string(v));
}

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

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

double as_double(const Value& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::nan("");
}

std::string as_text(const Value& value) {
  if (const auto* t = std::get_if<std::string>(&value)) return *t;
  return {};
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

struct CombinationSummary {
  std::string experiment, combination;
  std::size_t runs = 0, found = 0;
  double time_median = 0, time_q1 = 0, time_q3 = 0, evaluations_median = 0, evaluations_q1 = 0, evaluations_q3 = 0;
};

// Two horizontal bar charts, one row per combination: median time and success rate.
std::string render_bench_svg(const std::vector<CombinationSummary>& rows) {
  const auto label = [](const CombinationSummary& r) {
    return r.experiment + (r.combination.empty() ? "" : "  " + r.combination);
  };
  std::size_t longest_label = 10;
  double longest = 1e-9;
  for (const auto& r : rows) {
    longest = std::max(longest, r.time_q3);
    longest_label = std::max(longest_label, label(r).size());
  }
  const int row_height = 18, bar_width = 260, top = 40;
  const int label_width = 12 + static_cast<int>(6.3 * static_cast<double>(longest_label));
  const int height = top + row_height * static_cast<int>(rows.size()) + 20;
  const auto three_digits = [](double value) {
    std::ostringstream text;
    text << std::setprecision(3) << value;
    return text.str();
  };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << label_width + 2 * bar_width + 80 << "\" height=\""
      << height << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<text x=\"" << label_width << "\" y=\"20\" font-weight=\"bold\">median total time (s), IQR whisker</text>\n"
      << "<text x=\"" << label_width + bar_width + 40 << "\" y=\"20\" font-weight=\"bold\">success rate</text>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const CombinationSummary& r = rows[i];
    const int y = top + row_height * static_cast<int>(i);
    const auto scale = [&](double t) { return label_width + static_cast<int>(bar_width * t / longest); };
    const double rate = r.runs ? static_cast<double>(r.found) / static_cast<double>(r.runs) : 0.0;
    svg << "<text x=\"" << label_width - 6 << "\" y=\"" << y + 12 << "\" text-anchor=\"end\">"
        << escape(label(r)) << "</text>\n"
        << "<rect class=\"time\" x=\"" << label_width << "\" y=\"" << y + 3 << "\" width=\""
        << scale(r.time_median) - label_width << "\" height=\"12\" fill=\"#1f77b4\"/>\n"
        << "<line x1=\"" << scale(r.time_q1) << "\" x2=\"" << scale(r.time_q3) << "\" y1=\"" << y + 9 << "\" y2=\""
        << y + 9 << "\" stroke=\"black\"/>\n"
        << "<text x=\"" << scale(r.time_q3) + 4 << "\" y=\"" << y + 12 << "\">" << three_digits(r.time_median)
        << "</text>\n"
        << "<rect class=\"success\" x=\"" << label_width + bar_width + 40 << "\" y=\"" << y + 3 << "\" width=\""
        << static_cast<int>(100 * rate) << "\" height=\"12\" fill=\"#2ca02c\"/>\n"
        << "<text x=\"" << label_width + bar_width + 146 << "\" y=\"" << y + 12 << "\">" << static_cast<int>(100 * rate)
        << "%</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

std::vector<CombinationSummary> summarise(Database& db) {
  std::vector<CombinationSummary> out;
  const auto groups = db.query("SELECT experiment, combination, MIN(cell) FROM runs GROUP BY experiment, combination "
                               "ORDER BY MIN(cell)");
  for (const Row& group : groups) {
    CombinationSummary s;
    s.experiment = as_text(group[0]);
    s.combination = as_text(group[1]);
    std::vector<double> times, evaluations;
    for (const Row& run : db.query("SELECT status, seconds_total, evaluations FROM runs WHERE experiment = ?1 AND "
                                   "combination = ?2",
                                   {s.experiment, s.combination})) {
      ++s.runs;
      s.found += as_text(run[0]) == "found";
      times.push_back(as_double(run[1]));
      evaluations.push_back(as_double(run[2]));
    }
    s.time_median = quantile(times, 0.5);
    s.time_q1 = quantile(times, 0.25);
    s.time_q3 = quantile(times, 0.75);
    s.evaluations_median = quantile(evaluations, 0.5);
    s.evaluations_q1 = quantile(evaluations, 0.25);
    s.evaluations_q3 = quantile(evaluations, 0.75);
    out.push_back(s);
  }
  return out;
}

// The summary table on `out` and, given `output`, summary.txt and bench.svg there.
void write_summary(Database& db, std::ostream& out, OutputDirectory* output) {
  std::map<std::string, double> references;
  for (const Row& row : db.query("SELECT value FROM header WHERE key = 'reference'")) {
    const std::string text = as_text(row[0]);
    references[text.substr(0, text.find(':'))] = std::stod(text.substr(text.find(':') + 1));
  }
  const std::vector<CombinationSummary> rows = summarise(db);
  std::ostringstream table;
  table << std::left << std::setw(24) << "experiment" << std::setw(60) << "combination" << std::right << std::setw(6)
        << "runs" << std::setw(8) << "found" << std::setw(28) << "time s, median [IQR]" << std::setw(24)
        << "evaluations [IQR]" << std::setw(10) << "paper s" << std::setw(10) << "ratio" << "\n";
  for (const CombinationSummary& s : rows) {
    std::ostringstream time, evaluations;
    time << std::setprecision(3) << s.time_median << " [" << s.time_q1 << ", " << s.time_q3 << "]";
    evaluations << s.evaluations_median << " [" << s.evaluations_q1 << ", " << s.evaluations_q3 << "]";
    table << std::left << std::setw(24) << s.experiment << std::setw(60) << (s.combination.empty() ? "-" : s.combination)
          << std::right << std::setw(6) << s.runs << std::setw(7)
          << static_cast<int>(std::lround(100.0 * static_cast<double>(s.found) / static_cast<double>(s.runs))) << "%"
          << std::setw(28) << time.str() << std::setw(24) << evaluations.str();
    if (references.count(s.experiment))
      table << std::setw(10) << references[s.experiment] << std::setw(10) << std::setprecision(3)
            << s.time_median / references[s.experiment];
    table << "\n";
  }
  const auto skipped = db.query("SELECT experiment, combination, reason FROM skipped ORDER BY cell");
  if (!skipped.empty()) {
    table << "\nskipped (a plugin cannot handle the combination):\n";
    for (const Row& row : skipped)
      table << "  " << as_text(row[0]) << " " << as_text(row[1]) << ": " << as_text(row[2]) << "\n";
  }
  out << table.str();
  if (output) output->commit({{"summary.txt", table.str()}, {"bench.svg", render_bench_svg(rows)}});
}

}  // namespace

BenchSpec read_bench_file(const fs::path& file) {
  const std::string content = text::read_text_file(file, "benchmark file", 1 << 20);
  BenchSpec spec;
  spec.file = file;
  // FNV-1a, 64 bits: identifies the file's content (not a cryptographic digest).
  std::uint64_t hash = 14695981039346656037ull;
  for (const char c : content) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << hash;
  spec.hash = hex.str();
  std::set<std::string> axis_keys;
  bool runs_given = false;
  for (const text::KeyValue& line : text::read_key_values(content, file.string())) {
    const std::string& key = line.key;
    const std::string& value = line.value;
    const std::string at = line.origin + ": " + key + " = " + value;
    if (value.empty()) throw InputError(at + ": expected a value");
    if (key == "experiment") {
      const fs::path path = fs::path(value).is_absolute() ? fs::path(value) : file.parent_path() / value;
      if (!fs::is_regular_file(path)) throw InputError(at + ": no such experiment file " + path.string());
      // Runs and summary rows name an experiment by its file stem: two with one stem would
      // be counted as one.
      for (const fs::path& earlier : spec.experiments)
        if (earlier.stem() == path.stem())
          throw InputError(at + ": another experiment file is also named '" + path.stem().string() + "' (" +
                           earlier.string() + "); runs are recorded by that name, so rename one");
      spec.experiments.push_back(path);
    } else if (key == "runs") {
      std::size_t used = 0;
      long runs = 0;
      try {
        runs = std::stol(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != value.size() || runs < 1 || runs > 100000 || runs_given)
        throw InputError(at + (runs_given ? ": runs is set twice" : ": expected an integer >= 1"));
      spec.runs = static_cast<std::size_t>(runs);
      runs_given = true;
    } else if (key == "reference") {
      const auto colon = value.find(':');
      double seconds = 0;
      try {
        seconds = colon == std::string::npos ? 0 : std::stod(value.substr(colon + 1));
      } catch (const std::exception&) {
      }
      if (!(seconds > 0)) throw InputError(at + ": expected NAME:SECONDS, e.g. ex1a_rectangle_open6.1:2.1");
      spec.reference_seconds[value.substr(0, colon)] = seconds;
    } else if (key.find('.') != std::string::npos) {
      if (!axis_keys.insert(key).second) throw InputError(at + ": " + key + " is set twice");
      std::vector<std::string> values;
      std::istringstream words(value);
      for (std::string word; words >> word;) expand_value(word, at, values);
      spec.axes.emplace_back(key, std::move(values));
    } else {
      throw InputError(at + ": unknown key '" + key +
                       "' (expected experiment, runs, reference or an experiment key section.key)");
    }
  }
  if (spec.experiments.empty()) throw InputError(file.string() + ": no 'experiment = PATH' line");
  // Every cell is loaded before anything runs: a product beyond this is a typing slip.
  constexpr std::size_t kMaxCells = 1000000;
  std::size_t cells = spec.experiments.size();
  for (const auto& [key, values] : spec.axes)
    if (cells > kMaxCells / values.size() + 1 || (cells *= values.size()) > kMaxCells)
      throw InputError(file.string() + ": the experiments and the alternatives of its keys make more than " +
                       std::to_string(kMaxCells) + " cells (at " + key + ")");
  return spec;
}

std::vector<BenchCell> expand_cells(const BenchSpec& spec, const StopToken& stop) {
  std::vector<BenchCell> cells;
  for (const fs::path& experiment : spec.experiments) {
    std::vector<std::size_t> choice(spec.axes.size(), 0);
    for (;;) {
      if (cells.size() % 4096 == 0 && stop.stop_requested())
        throw Interrupted(spec.file.string() + ": interrupted while expanding its cells");
      BenchCell cell;
      cell.index = cells.size();
      cell.experiment = experiment;
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const std::string setting = spec.axes[a].first + "=" + spec.axes[a].second[choice[a]];
        cell.overrides.push_back(setting);
        cell.combination += (cell.combination.empty() ? "" : " ") + setting;
      }
      cells.push_back(std::move(cell));
      std::size_t a = spec.axes.size();
      while (a > 0 && ++choice[a - 1] == spec.axes[a - 1].second.size()) choice[--a] = 0;
      if (a == 0) break;
    }
  }
  return cells;
}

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
      {"runs_per_cell", std::to_string(spec.runs)}};
  for (const auto& [key, value] : header) db.query(insert_sql("header", 3), {shard, key, value});
  for (const auto& [name, seconds] : spec.reference_seconds)
    db.query(insert_sql("header", 3), {shard, std::string("reference"), name + ":" + format_number(seconds)});
  for (const auto& [cell, reason] : skipped)
    db.query(insert_sql("skipped", 4), {static_cast<std::int64_t>(cell.index), cell.experiment.stem().string(),
                                        cell.combination, reason});

  struct Job {
    const BenchCell* cell;
    std::size_t run;
  };
  std::vector<Job> jobs;
  for (const BenchCell& cell : cells)
    for (std::size_t run = 1; run <= spec.runs; ++run) jobs.push_back({&cell, run});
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
      const BenchCell& cell = *jobs[j].cell;
      Row row = {static_cast<std::int64_t>(cell.index), static_cast<std::int64_t>(jobs[j].run),
                 cell.experiment.stem().string(), cell.combination};
      bool failed = false;
      try {
        const auto begin = std::chrono::steady_clock::now();
        const Experiment experiment = load_experiment(cell.experiment, cell.overrides, loader, loading_stop(options));
        const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const SearchResult result = run_search(experiment);
        if (result.status == SearchStatus::interrupted) return;  // not a finished run
        const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        row.insert(row.end(),
                   {effective_configuration_json(experiment), std::string(result.status == SearchStatus::found ? "found" : "not_found"),
                    std::string(to_string(result.status)), static_cast<std::int64_t>(result.icrs.size()),
                    static_cast<std::int64_t>(result.evaluations), static_cast<std::int64_t>(result.ik_solves),
                    static_cast<std::int64_t>(result.fc_calls),
                    result.has_grasp ? finite_or_null(result.ik.cost) : Value(nullptr),
                    result.has_grasp ? finite_or_null(result.quality.epsilon) : Value(nullptr), total, setup,
                    timing(result, "search"), timing(result, "start_selection"), timing(result, "icrs"),
                    timing(result, "sampling"), timing(result, "cost")});
      } catch (const Interrupted&) {
        return;  // not a finished run
      } catch (const std::exception& error) {
        failed = true;
        row.resize(4);
        row.insert(row.end(), {std::string("{}"), std::string("error"), std::string(error.what())});
        row.resize(bench::kRunColumns.size(), nullptr);
      }
      failures += failed;
      const std::lock_guard<std::mutex> lock(write);
      if (!record("runs", row)) return;
      any_run = true;
      bar.finished(cell.experiment.stem().string() + " " + cell.combination + " run " + std::to_string(jobs[j].run) +
                       ": " + as_text(row[5]),
                   failed);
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
  write_summary(db, summary, &output);
  return failures;
}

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

std::vector<std::size_t> merge_bench_databases(const fs::path& out, const std::vector<fs::path>& inputs,
                                               bool allow_missing) {
  if (inputs.empty()) throw InputError("reachgrasp bench merge: no input databases");
  if (fs::exists(out)) throw InputError(out.string() + ": exists already; merge writes a new database");
  for (const fs::path& input : inputs)
    if (!fs::is_regular_file(input)) throw InputError(input.string() + ": no such database");

  // The shards must be of one benchmark: the same file content (its hash), the same
  // count N in every K/N, each K once.
  struct Origin {
    std::string hash;
    std::size_t cells = 0, runs = 0, shards = 0;
    fs::path input;
  };
  std::optional<Origin> first;
  std::map<std::size_t, fs::path> shard_of;
  for (const fs::path& input : inputs) {
    Database db(input, false);
    std::map<std::string, std::map<std::string, std::string>> header;  // shard -> key -> value
    for (const Row& row : db.query("SELECT shard, key, value FROM header"))
      header[as_text(row[0])][as_text(row[1])] = as_text(row[2]);
    if (header.empty()) throw InputError(input.string() + ": no header: not a benchmark database");
    for (auto& entry : header) {
      const std::string& shard = entry.first;  // not a structured binding: the lambdas below capture it
      std::map<std::string, std::string>& keys = entry.second;
      // A count the header holds, or InputError naming it.
      const auto number = [&](const std::string& text, const std::string& what) {
        std::size_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size())
          throw InputError(input.string() + ": shard '" + shard + "': its header's " + what + " '" + text +
                           "' is not a count (a damaged database, or one an older reachgrasp wrote: rerun that shard)");
        return value;
      };
      const auto slash = shard.find('/');
      const std::size_t k = number(shard.substr(0, slash), "shard"),
                        n = number(slash == std::string::npos ? "" : shard.substr(slash + 1), "shard count");
      if (k < 1 || k > n)
        throw InputError(input.string() + ": header shard '" + shard + "' is not K/N with 1 <= K <= N");
      const Origin origin{keys["bench_file_hash"], number(keys["cells"], "cells"),
                          number(keys["runs_per_cell"], "runs_per_cell"), n, input};
      if (origin.hash.empty())
        throw InputError(input.string() + ": shard " + shard +
                         " records no bench_file_hash (an older reachgrasp wrote it): rerun that shard");
      if (!first) first = origin;
      const auto differs = [&](const char* what, const auto& mine, const auto& theirs) {
        if (mine != theirs) {
          std::ostringstream text;
          text << input.string() << ": shard " << shard << " is of another benchmark than " << first->input.string()
               << " (" << what << " " << mine << ", there " << theirs << ")";
          throw InputError(text.str());
        }
      };
      differs("bench file hash", origin.hash, first->hash);
      differs("shard count", n, first->shards);
      differs("cells", origin.cells, first->cells);
      differs("runs per cell", origin.runs, first->runs);
      if (const auto [at, fresh] = shard_of.emplace(k, input); !fresh)
        throw InputError(input.string() + ": shard " + shard + " is also in " + at->second.string());
    }
  }

  const fs::path temporary = out.string() + ".tmp" + std::to_string(::getpid());
  if (fs::symlink_status(temporary).type() != fs::file_type::not_found)
    throw InputError(temporary.string() + ": exists (left by a killed merge?); remove it");
  std::vector<std::size_t> missing;
  const auto discard = [&] {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  };
  try {
    if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
    Database db(temporary, true);
    db.execute(bench::kSchema);
    for (const fs::path& input : inputs) {
      db.query("ATTACH DATABASE ?1 AS input", {input.string()});
      try {
        db.execute("BEGIN; INSERT INTO header SELECT * FROM input.header; INSERT INTO runs SELECT * FROM input.runs; "
                   "INSERT INTO skipped SELECT * FROM input.skipped; COMMIT;");
      } catch (const std::exception& error) {
        db.execute("ROLLBACK");
        throw InputError(input.string() + ": cannot be merged (overlapping rows): " + error.what());
      }
      db.execute("DETACH DATABASE input");
    }
    // A cell is complete with all its runs, or skipped.
    std::set<std::size_t> complete;
    for (const Row& row : db.query("SELECT cell FROM runs GROUP BY cell HAVING COUNT(*) = ?1 "
                                   "UNION SELECT cell FROM skipped",
                                   {static_cast<std::int64_t>(first->runs)}))
      complete.insert(static_cast<std::size_t>(std::get<std::int64_t>(row[0])));
    for (std::size_t cell = 0; cell < first->cells; ++cell)
      if (!complete.count(cell)) missing.push_back(cell);
  } catch (...) {
    discard();
    throw;
  }
  if (!missing.empty() && !allow_missing) {
    discard();
    std::string absent;
    for (std::size_t k = 1; k <= first->shards; ++k)
      if (!shard_of.count(k))
        absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first->shards);
    std::string list;
    for (std::size_t i = 0; i < std::min<std::size_t>(missing.size(), 10); ++i)
      list += (i ? ", " : "") + std::to_string(missing[i]);
    throw InputError("reachgrasp bench merge: " + std::to_string(missing.size()) + " of " +
                     std::to_string(first->cells) + " cells have not all their runs (cells " + list +
                     (missing.size() > 10 ? ", ..." : "") + ")" + (absent.empty() ? "" : "; shards absent: " + absent) +
                     "; give --allow-missing to merge what there is");
  }
  fs::rename(temporary, out);
  return missing;
}

void summarise_bench_database(const fs::path& database, std::ostream& summary) {
  if (!fs::is_regular_file(database)) throw InputError(database.string() + ": no such database");
  Database db(database, false);
  write_summary(db, summary, nullptr);
}

}  // namespace reachgrasp
