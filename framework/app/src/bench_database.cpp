#include "bench_database.hpp"

#include "beside.hpp"

namespace reachgrasp::bench {

const char* const kSchema = R"sql(
CREATE TABLE header(
  shard TEXT NOT NULL,            -- "K/N" of the run that wrote these rows
  key TEXT NOT NULL,              -- version, git_commit, build_type, compiler, host, cpu, start_time, ...
  value TEXT NOT NULL);
CREATE TABLE runs(
  cell INTEGER NOT NULL,          -- index of the combination in the benchmark's Cartesian product
  run INTEGER NOT NULL,           -- 1..(runs per cell): seed by seed, each seed's runs together
  seed INTEGER,                   -- the run's search.seed (NULL: an error before it was read)
  experiment TEXT NOT NULL,       -- experiment file stem
  combination TEXT NOT NULL,      -- the varied keys, "section.key=value ..."
  config TEXT NOT NULL,           -- the effective configuration (JSON), defaults included
  status TEXT NOT NULL,           -- found | not_found | error
  termination TEXT NOT NULL,      -- the search's own status, or the error message
  icrs INTEGER, evaluations INTEGER, ik_solves INTEGER, fc_calls INTEGER,
  cost REAL, epsilon REAL,        -- of the reported grasp (NULL without one)
  seconds_total REAL, seconds_setup REAL, seconds_search REAL, seconds_start_selection REAL,
  seconds_icrs REAL, seconds_sampling REAL, seconds_cost REAL,
  hold TEXT,                      -- the [validate] plugin's judgement of a found grasp: held | dropped | failed (NULL: none)
  PRIMARY KEY (cell, run));
CREATE TABLE skipped(
  cell INTEGER PRIMARY KEY, experiment TEXT NOT NULL, combination TEXT NOT NULL,
  reason TEXT NOT NULL);          -- why a plugin declared it cannot handle the combination
)sql";

const std::vector<std::string> kRunColumns = {
    "cell", "run", "seed", "experiment", "combination", "config", "status", "termination", "icrs", "evaluations",
    "ik_solves", "fc_calls", "cost", "epsilon", "seconds_total", "seconds_setup", "seconds_search",
    "seconds_start_selection", "seconds_icrs", "seconds_sampling", "seconds_cost", "hold"};

Database::Database(const std::filesystem::path& file, bool create)
    : file_(file),
      connection_(variable_beside<ConnectionOpener>(REACHGRASP_SQLITE_FILE, "reachgrasp_open_sqlite_connection")(
          file, create)) {}

}  // namespace reachgrasp::bench
