#pragma once
// The summary of a benchmark database (internal to the application library).

#include <iosfwd>

#include "bench_database.hpp"

namespace reachgrasp {

class OutputDirectory;

namespace bench {

// Per experiment and combination (in cell order): runs, success rate, median and IQR of
// time and evaluations, against the reference times of the header. Writes the table to
// `out` and, given `output`, summary.txt and bench.svg (median time with IQR whisker,
// success rate) there.
void write_summary(Database& db, std::ostream& out, OutputDirectory* output);

}  // namespace bench
}  // namespace reachgrasp
