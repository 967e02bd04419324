#pragma once
// The summary of a benchmark database (internal to the application library).

#include <iosfwd>

#include "bench_database.hpp"

namespace reachgrasp {

class OutputDirectory;

namespace bench {

// Per experiment and combination (in cell order), then per varied key and value (all runs
// holding it): runs, success rate, median and IQR of time and evaluations, against the
// reference times of the header. Writes the tables to `out` and, given `output`,
// summary.txt and bench.svg (per key: time box plots and success rates) there.
void write_summary(Database& db, std::ostream& out, OutputDirectory* output);

// One self-contained HTML page: the header, bench.svg's plot and the tables.
std::string render_report(Database& db);

}  // namespace bench
}  // namespace reachgrasp
