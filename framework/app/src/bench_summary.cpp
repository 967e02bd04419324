// Summaries of benchmark databases: quartiles per combination, the table and bench.svg.

#include "bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "reachgrasp/bench.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/output_directory.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {
namespace bench {
namespace {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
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

}  // namespace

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

}  // namespace bench

void summarise_bench_database(const fs::path& database, std::ostream& summary) {
  if (!fs::is_regular_file(database)) throw InputError(database.string() + ": no such database");
  bench::Database db(database, false);
  bench::write_summary(db, summary, nullptr);
}

}  // namespace reachgrasp
