// Benchmark files (bench.hpp): their keys, and the cells of their Cartesian product.

#include "reachgrasp/bench.hpp"
#include "reachgrasp/did_you_mean.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>

#include "reachgrasp/error.hpp"
#include "text.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {
namespace {

// A number of the whole of `text`, or nothing.
template <class Number>
std::optional<Number> parse_number(const std::string& text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// "1..20" → 1 2 ... 20; "5.5..6.5:0.25" → 5.5 5.75 6 6.25 6.5 (integers when all three
// are); anything else is itself.
void expand_value(const std::string& word, const std::string& where, std::vector<std::string>& out) {
  const auto dots = word.find("..");
  if (dots == std::string::npos) {
    out.push_back(word);
    return;
  }
  constexpr std::size_t kMaxValues = 100000;
  const auto colon = word.find(':', dots + 2);
  const std::string first = word.substr(0, dots), last = word.substr(dots + 2, colon - dots - 2),
                    step = colon == std::string::npos ? "1" : word.substr(colon + 1);
  const auto refuse = [&](const std::string& why) {
    return InputError(where + ": '" + word + "': " + why +
                      " (expected a range FIRST..LAST of integers, or FIRST..LAST:STEP, e.g. 5.5..6.5:0.25)");
  };
  const auto a = parse_number<long>(first), b = parse_number<long>(last), s = parse_number<long>(step);
  if (a && b && s) {
    if (*a > *b) throw refuse("FIRST > LAST");
    if (*s <= 0) throw refuse("the step must be > 0");
    // In unsigned arithmetic, which cannot overflow: each value a + i s lies in [a, b].
    const unsigned long from = static_cast<unsigned long>(*a), steps = (static_cast<unsigned long>(*b) - from) /
                                                                       static_cast<unsigned long>(*s);
    if (steps >= kMaxValues) throw refuse("more than " + std::to_string(kMaxValues) + " values");
    for (unsigned long i = 0; i <= steps; ++i)
      out.push_back(std::to_string(static_cast<long>(from + i * static_cast<unsigned long>(*s))));
    return;
  }
  const auto x = parse_number<double>(first), y = parse_number<double>(last), h = parse_number<double>(step);
  if (!x || !y || !h || !std::isfinite(*x) || !std::isfinite(*y) || !std::isfinite(*h)) throw refuse("not numbers");
  if (*x > *y) throw refuse("FIRST > LAST");
  if (!(*h > 0.0)) throw refuse("the step must be > 0");
  // The count within a relative 1e-9 of the step, so that 0.1 steps reach LAST.
  const double count = std::floor((*y - *x) / *h + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxValues)) throw refuse("more than " + std::to_string(kMaxValues) + " values");
  for (long i = 0; i < static_cast<long>(count); ++i) {
    std::ostringstream value;
    value << std::setprecision(12) << *x + static_cast<double>(i) * *h;  // 0.1 * 3 as 0.3
    out.push_back(value.str());
  }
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
  std::set<std::string> given;  // runs, warmup, seeds: once each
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
    } else if (key == "runs" || key == "warmup") {
      if (!given.insert(key).second) throw InputError(at + ": " + key + " is set twice");
      constexpr std::size_t kMost = 100000;
      const std::size_t least = key == "runs" ? 1 : 0,
                        count = value.find('-') == std::string::npos
                                    ? parse_number<std::size_t>(value).value_or(kMost + 1)
                                    : kMost + 1;
      if (count < least || count > kMost)
        throw InputError(at + ": expected an integer " + (least ? ">= 1" : ">= 0") + " and <= 100000");
      (key == "runs" ? spec.runs : spec.warmup) = count;
    } else if (key == "seeds") {
      if (!given.insert(key).second) throw InputError(at + ": seeds is set twice");
      std::istringstream words(value);
      for (std::string word; words >> word;) expand_value(word, at, spec.seeds);
      for (const std::string& seed : spec.seeds)
        if (!parse_number<std::int64_t>(seed) || seed.front() == '-')
          throw InputError(at + ": expected seeds >= 0 (integers, or a range A..B), got '" + seed + "'");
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
      throw InputError(at + ": unknown key '" + key + "'" +
                       did_you_mean(key, {"experiment", "seeds", "runs", "warmup", "reference"}) +
                       " (expected experiment, seeds, runs, warmup, reference or an experiment key section.key)");
    }
  }
  if (spec.experiments.empty()) throw InputError(file.string() + ": no 'experiment = PATH' line");
  if (!spec.seeds.empty() && axis_keys.count("search.seed"))
    throw InputError(file.string() + ": both seeds and search.seed are given; seeds sets search.seed per run "
                                     "(use one of them)");
  // Every cell is loaded before anything runs: a product beyond this is a typing slip.
  constexpr std::size_t kMaxCells = 1000000;
  std::size_t cells = spec.experiments.size();
  for (const auto& [key, values] : spec.axes)
    if (cells > kMaxCells / values.size() + 1 || (cells *= values.size()) > kMaxCells)
      throw InputError(file.string() + ": the experiments and the alternatives of its keys make more than " +
                       std::to_string(kMaxCells) + " cells (at " + key + ")");
  if (static_cast<double>(cells) * static_cast<double>(spec.runs_per_cell() + spec.warmup) > 1e7)
    throw InputError(file.string() + ": its cells, seeds, runs and warm-up runs make more than 10^7 runs");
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
