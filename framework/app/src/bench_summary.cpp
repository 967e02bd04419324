// Summaries of benchmark databases: quartiles per combination and per varied key's value,
// the table, bench.svg and the HTML report.

#include "bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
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

// The spread of one quantity over runs (NaN without any: every run an error).
struct Spread {
  double median = std::nan(""), q1 = std::nan(""), q3 = std::nan(""), min = std::nan(""), max = std::nan("");
};

Spread spread_of(const std::vector<double>& values) {
  if (values.empty()) return {};
  return {quantile(values, 0.5), quantile(values, 0.25), quantile(values, 0.75),
          *std::min_element(values.begin(), values.end()), *std::max_element(values.begin(), values.end())};
}

// Runs that share something: an experiment and a combination, or an experiment and one
// value of one varied key (every combination holding it, and every seed).
struct Group {
  Group(std::string experiment_, std::string label_) : experiment(std::move(experiment_)), label(std::move(label_)) {}
  std::string experiment, label;  // label: the combination, or the key's value
  std::size_t runs = 0, found = 0, judged = 0, held = 0;  // judged: found grasps a validator judged
  std::vector<double> times, evaluations;
  Spread time() const { return spread_of(times); }
  double success() const { return runs ? static_cast<double>(found) / static_cast<double>(runs) : 0.0; }
};

// The varied keys' settings of a combination ("k=v k=v", values without spaces).
std::vector<std::pair<std::string, std::string>> settings(const std::string& combination) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream words(combination);
  for (std::string word; words >> word;) {
    const auto equals = word.find('=');
    out.emplace_back(word.substr(0, equals), equals == std::string::npos ? "" : word.substr(equals + 1));
  }
  return out;
}

struct Summary {
  std::vector<Group> combinations;  // in cell order
  // Per varied key, in the order of the first combination: its values' groups.
  std::vector<std::pair<std::string, std::vector<Group>>> alternatives;
};

Summary summarise(Database& db) {
  Summary out;
  std::map<std::pair<std::string, std::string>, std::size_t> combination_at;
  std::map<std::string, std::size_t> key_at;
  std::map<std::pair<std::string, std::string>, std::size_t> alternative_at;  // (key, experiment + value)
  for (const Row& run : db.query("SELECT experiment, combination, status, seconds_total, evaluations, hold FROM runs "
                                 "ORDER BY cell, run")) {
    const std::string experiment = as_text(run[0]), combination = as_text(run[1]);
    const auto add = [&](Group& group) {
      ++group.runs;
      group.found += as_text(run[2]) == "found";
      if (const std::string hold = as_text(run[5]); !hold.empty()) {
        ++group.judged;
        group.held += hold == "held";
      }
      // An error has neither (NULL).
      if (const double t = as_double(run[3]); std::isfinite(t)) group.times.push_back(t);
      if (const double e = as_double(run[4]); std::isfinite(e)) group.evaluations.push_back(e);
    };
    const auto [at, fresh] = combination_at.try_emplace({experiment, combination}, out.combinations.size());
    if (fresh) out.combinations.emplace_back(experiment, combination);
    add(out.combinations[at->second]);
    for (const auto& [key, value] : settings(combination)) {
      const auto [k, new_key] = key_at.try_emplace(key, out.alternatives.size());
      if (new_key) out.alternatives.push_back({key, {}});
      std::vector<Group>& groups = out.alternatives[k->second].second;
      const auto [a, new_value] = alternative_at.try_emplace({key, experiment + "\n" + value}, groups.size());
      if (new_value) groups.emplace_back(experiment, value);
      add(groups[a->second]);
    }
  }
  return out;
}

std::string three_digits(double value) {
  std::ostringstream text;
  text << std::setprecision(3) << value;
  return text.str();
}

// One panel per varied key (or one of the combinations when nothing varies), a row per
// experiment and value: a box from the first to the third quartile of the total time with
// the median across it and whiskers to the extremes, and the success rate beside it.
std::string render_bench_svg(const Summary& summary) {
  std::vector<std::pair<std::string, const std::vector<Group>*>> panels;  // title, rows
  for (const auto& [key, groups] : summary.alternatives) panels.emplace_back("by " + key, &groups);
  if (panels.empty()) panels.emplace_back("by experiment", &summary.combinations);
  const auto label = [](const Group& g) { return g.experiment + (g.label.empty() ? "" : "  " + g.label); };
  std::size_t longest_label = 10;
  double longest = 1e-9;
  std::size_t rows = 0;
  for (const auto& panel : panels)
    for (const Group& g : *panel.second) {
      longest = std::max(longest, g.time().max);
      longest_label = std::max(longest_label, label(g).size());
      ++rows;
    }
  const int row_height = 18, bar_width = 260, title_height = 24;
  const int label_width = 12 + static_cast<int>(6.3 * static_cast<double>(longest_label));
  const int height = 30 + title_height * static_cast<int>(panels.size()) + row_height * static_cast<int>(rows) + 10;
  // The longest whisker ends 60 px short of the success panel: room for its median's label.
  const auto x_of = [&](double t) { return label_width + static_cast<int>((bar_width - 20) * t / longest); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << label_width + 2 * bar_width + 80 << "\" height=\""
      << height << "\" font-family=\"sans-serif\" font-size=\"11\">\n"
      << "<text x=\"" << label_width << "\" y=\"16\" font-weight=\"bold\">total time (s): median, quartiles, "
      << "extremes</text>\n"
      << "<text x=\"" << label_width + bar_width + 40 << "\" y=\"16\" font-weight=\"bold\">success rate</text>\n";
  int y = 30;
  for (const auto& [title, groups] : panels) {
    svg << "<text x=\"4\" y=\"" << y + 14 << "\" font-weight=\"bold\">" << escape(title) << "</text>\n";
    y += title_height;
    for (const Group& g : *groups) {
      const Spread t = g.time();
      const int middle = y + 9;
      svg << "<text x=\"" << label_width - 6 << "\" y=\"" << y + 12 << "\" text-anchor=\"end\">" << escape(label(g))
          << "</text>\n";
      if (!std::isnan(t.median))  // no box for a group of errors only
        svg << "<line x1=\"" << x_of(t.min) << "\" x2=\"" << x_of(t.max) << "\" y1=\"" << middle << "\" y2=\""
            << middle << "\" stroke=\"black\"/>\n"
            << "<rect class=\"time\" x=\"" << x_of(t.q1) << "\" y=\"" << y + 3 << "\" width=\""
            << std::max(1, x_of(t.q3) - x_of(t.q1)) << "\" height=\"12\" fill=\"#9ecae1\" stroke=\"#1f77b4\"/>\n"
            << "<line class=\"median\" x1=\"" << x_of(t.median) << "\" x2=\"" << x_of(t.median) << "\" y1=\""
            << y + 2 << "\" y2=\"" << y + 16 << "\" stroke=\"#08306b\" stroke-width=\"2\"/>\n"
            << "<text x=\"" << x_of(t.max) + 4 << "\" y=\"" << y + 12 << "\">" << three_digits(t.median) << "</text>\n";
      svg << "<rect class=\"success\" x=\"" << label_width + bar_width + 40 << "\" y=\"" << y + 3 << "\" width=\""
          << static_cast<int>(100 * g.success()) << "\" height=\"12\" fill=\"#2ca02c\"/>\n"
          << "<text x=\"" << label_width + bar_width + 146 << "\" y=\"" << y + 12 << "\">"
          << static_cast<int>(std::lround(100 * g.success())) << "%</text>\n";
      y += row_height;
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

// The reference times of the header, by experiment.
std::map<std::string, double> references(Database& db) {
  std::map<std::string, double> out;
  for (const Row& row : db.query("SELECT value FROM header WHERE key = 'reference'")) {
    const std::string text = as_text(row[0]);
    out[text.substr(0, text.find(':'))] = std::stod(text.substr(text.find(':') + 1));
  }
  return out;
}

// A count or a quartile of counts, in full.
std::string count(double value) {
  std::ostringstream text;
  text << std::setprecision(10) << value;
  return text.str();
}

// One table row per group: the cells of the text and HTML tables.
std::vector<std::string> cells_of(const Group& g, const std::map<std::string, double>& reference) {
  const Spread t = g.time(), e = spread_of(g.evaluations);
  std::vector<std::string> cells = {g.experiment, g.label.empty() ? "-" : g.label, std::to_string(g.runs),
                                    std::to_string(std::lround(100.0 * g.success())) + "%",
                                    // Of the found grasps a validator judged ([validate]): the hold rate.
                                    g.judged ? std::to_string(std::lround(100.0 * static_cast<double>(g.held) /
                                                                          static_cast<double>(g.judged))) + "%"
                                             : "-",
                                    three_digits(t.median) + " [" + three_digits(t.q1) + ", " + three_digits(t.q3) + "]",
                                    count(e.median) + " [" + count(e.q1) + ", " + count(e.q3) + "]"};
  const auto r = reference.find(g.experiment);
  cells.push_back(r == reference.end() ? "" : three_digits(r->second));
  cells.push_back(r == reference.end() ? "" : three_digits(t.median / r->second));
  return cells;
}

const std::vector<std::string> kColumns = {"experiment", "combination", "runs", "found", "held",
                                           "time s, median [IQR]", "evaluations [IQR]", "paper s", "ratio"};

// Columns as wide as their widest cell, two spaces apart; the first two left-aligned.
std::string text_table(const std::vector<Group>& groups, const std::map<std::string, double>& reference,
                       const std::string& second_column) {
  std::vector<std::vector<std::string>> rows = {kColumns};
  rows.front()[1] = second_column;
  for (const Group& g : groups) rows.push_back(cells_of(g, reference));
  std::vector<std::size_t> widths(kColumns.size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  std::ostringstream table;
  for (const auto& row : rows) {
    std::ostringstream line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line << (c ? "  " : "") << (c < 2 ? std::left : std::right) << std::setw(static_cast<int>(widths[c])) << row[c];
    const std::string text = line.str();
    table << text.substr(0, text.find_last_not_of(' ') + 1) << "\n";
  }
  return table.str();
}

std::string html_table(const std::vector<Group>& groups, const std::map<std::string, double>& reference,
                       const std::string& second_column) {
  std::ostringstream html;
  html << "<table>\n<tr>";
  for (std::size_t c = 0; c < kColumns.size(); ++c) html << "<th>" << escape(c == 1 ? second_column : kColumns[c]) << "</th>";
  html << "</tr>\n";
  for (const Group& g : groups) {
    html << "<tr>";
    for (const std::string& cell : cells_of(g, reference)) html << "<td>" << escape(cell) << "</td>";
    html << "</tr>\n";
  }
  html << "</table>\n";
  return html.str();
}

std::vector<Row> skipped_rows(Database& db) {
  return db.query("SELECT experiment, combination, reason FROM skipped ORDER BY cell");
}

}  // namespace

void write_summary(Database& db, std::ostream& out, OutputDirectory* output) {
  const std::map<std::string, double> reference = references(db);
  const Summary summary = summarise(db);
  std::string table = text_table(summary.combinations, reference, "combination");
  for (const auto& [key, groups] : summary.alternatives)
    table += "\nby " + key + " (every other key's values and every seed):\n" + text_table(groups, reference, key);
  const std::vector<Row> skipped = skipped_rows(db);
  if (!skipped.empty()) {
    table += "\nskipped (a plugin cannot handle the combination):\n";
    for (const Row& row : skipped)
      table += "  " + as_text(row[0]) + " " + as_text(row[1]) + ": " + as_text(row[2]) + "\n";
  }
  out << table;
  if (output) output->commit({{"summary.txt", table}, {"bench.svg", render_bench_svg(summary)}});
}

std::string render_report(Database& db) {
  const std::map<std::string, double> reference = references(db);
  const Summary summary = summarise(db);
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>reachgrasp bench: "
       << escape(db.file().string()) << "</title>\n<style>body{font-family:sans-serif;margin:2em}"
       << "table{border-collapse:collapse;margin-bottom:1.5em}td,th{border:1px solid #ccc;padding:2px 8px;"
       << "text-align:right}td:nth-child(-n+2),th:nth-child(-n+2),.header td{text-align:left}</style></head><body>\n"
       << "<h1>Benchmark " << escape(db.file().filename().string()) << "</h1>\n<h2>Header</h2>\n<table class=\"header\">\n"
       << "<tr><th>shard</th><th>key</th><th>value</th></tr>\n";
  for (const Row& row : db.query("SELECT shard, key, value FROM header ORDER BY shard, rowid"))
    html << "<tr><td>" << escape(as_text(row[0])) << "</td><td>" << escape(as_text(row[1])) << "</td><td>"
         << escape(as_text(row[2])) << "</td></tr>\n";
  html << "</table>\n<h2>Time and success</h2>\n" << render_bench_svg(summary)
       << "<h2>Per combination</h2>\n" << html_table(summary.combinations, reference, "combination");
  for (const auto& [key, groups] : summary.alternatives)
    html << "<h2>By " << escape(key) << "</h2>\n<p>Every other key's values and every seed together.</p>\n"
         << html_table(groups, reference, key);
  const std::vector<Row> skipped = skipped_rows(db);
  if (!skipped.empty()) {
    html << "<h2>Skipped</h2>\n<ul>\n";
    for (const Row& row : skipped)
      html << "<li>" << escape(as_text(row[0]) + " " + as_text(row[1]) + ": " + as_text(row[2])) << "</li>\n";
    html << "</ul>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace bench

void summarise_bench_database(const fs::path& database, std::ostream& summary) {
  if (!fs::is_regular_file(database)) throw InputError(database.string() + ": no such database");
  bench::Database db(database, false);
  bench::write_summary(db, summary, nullptr);
}

fs::path write_bench_report(const fs::path& database, const fs::path& report) {
  if (!fs::is_regular_file(database)) throw InputError(database.string() + ": no such database");
  const fs::path file = report.empty() ? database.parent_path() / "report.html" : report;
  if (file.filename().empty() || file.filename() == "." || file.filename() == "..")
    throw InputError("--out " + report.string() + ": expected a file name");
  bench::Database db(database, false);
  const std::string html = bench::render_report(db);  // before the directory is claimed: nothing written on error
  OutputDirectory output(file.parent_path().empty() ? fs::path(".") : file.parent_path(), {file.filename().string()});
  output.commit({{file.filename().string(), html}});
  return file;
}

}  // namespace reachgrasp
