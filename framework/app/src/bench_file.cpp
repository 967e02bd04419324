// Benchmark files (bench.hpp): their keys, and the cells of their Cartesian product.

#include "reachgrasp/bench.hpp"

#include <cstdint>
#include <iomanip>
#include <set>
#include <sstream>

#include "reachgrasp/error.hpp"
#include "text.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {
namespace {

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

}  // namespace reachgrasp
