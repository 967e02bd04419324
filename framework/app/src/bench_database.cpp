#include "bench_database.hpp"

#include <sqlite3.h>

#include <cstring>

#include "reachgrasp/error.hpp"

namespace reachgrasp::bench {

const char* const kSchema = R"sql(
CREATE TABLE header(
  shard TEXT NOT NULL,            -- "K/N" of the run that wrote these rows
  key TEXT NOT NULL,              -- version, git_commit, build_type, compiler, host, cpu, start_time, ...
  value TEXT NOT NULL);
CREATE TABLE runs(
  cell INTEGER NOT NULL,          -- index of the combination in the benchmark's Cartesian product
  run INTEGER NOT NULL,           -- 1..runs
  experiment TEXT NOT NULL,       -- experiment file stem
  combination TEXT NOT NULL,      -- the varied keys, "section.key=value ..."
  config TEXT NOT NULL,           -- the effective configuration (JSON), defaults included
  status TEXT NOT NULL,           -- found | not_found | error
  termination TEXT NOT NULL,      -- the search's own status, or the error message
  icrs INTEGER, evaluations INTEGER, ik_solves INTEGER, fc_calls INTEGER,
  cost REAL, epsilon REAL,        -- of the reported grasp (NULL without one)
  seconds_total REAL, seconds_setup REAL, seconds_search REAL, seconds_start_selection REAL,
  seconds_icrs REAL, seconds_sampling REAL, seconds_cost REAL,
  PRIMARY KEY (cell, run));
CREATE TABLE skipped(
  cell INTEGER PRIMARY KEY, experiment TEXT NOT NULL, combination TEXT NOT NULL,
  reason TEXT NOT NULL);          -- why a plugin declared it cannot handle the combination
)sql";

const std::vector<std::string> kRunColumns = {
    "cell", "run", "experiment", "combination", "config", "status", "termination", "icrs", "evaluations",
    "ik_solves", "fc_calls", "cost", "epsilon", "seconds_total", "seconds_setup", "seconds_search",
    "seconds_start_selection", "seconds_icrs", "seconds_sampling", "seconds_cost"};

namespace {

constexpr int kBusyMilliseconds = 5000;

// "FILE: SQLite's message (the system's reason)", e.g. "bench.db: disk I/O error (File too
// large)", "bench.db: database is locked (held by another process for more than 5 s)".
std::string describe(sqlite3* db, const std::filesystem::path& file, const char* message) {
  std::string text = file.string() + ": " + (message ? message : db ? sqlite3_errmsg(db) : "out of memory");
  if (db && (sqlite3_errcode(db) & 0xff) == SQLITE_BUSY)
    text += " (held by another process for more than " + std::to_string(kBusyMilliseconds / 1000) + " s)";
  else if (const int error = db ? sqlite3_system_errno(db) : 0; error != 0)
    text += std::string(" (") + std::strerror(error) + ")";
  else if (db && (sqlite3_errcode(db) & 0xff) == SQLITE_IOERR)  // the reason is lost when SQLite rolls back
    text += " (the disk is full or a file-size limit, ulimit -f, is reached?)";
  return text;
}

}  // namespace

Database::Database(const std::filesystem::path& file, bool create) : file_(file) {
  const int flags = SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0) | SQLITE_OPEN_FULLMUTEX | SQLITE_OPEN_NOFOLLOW;
  if (sqlite3_open_v2(file.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = describe(db_, file, nullptr);
    sqlite3_close(db_);
    throw InputError(message);
  }
  // A reader holding the file (an analysis script, `bench summary`) delays a write by at
  // most this long; SQLite retries meanwhile.
  sqlite3_busy_timeout(db_, kBusyMilliseconds);
}

Database::~Database() { sqlite3_close(db_); }

void Database::execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = describe(db_, file_, error);
    sqlite3_free(error);
    throw InputError(message);
  }
}

std::vector<Row> Database::query(const std::string& sql, const Row& values) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
    throw InputError(describe(db_, file_, nullptr));
  struct Finalize {
    sqlite3_stmt* s;
    ~Finalize() { sqlite3_finalize(s); }
  } finalize{statement};
  for (std::size_t i = 0; i < values.size(); ++i) {
    const int index = static_cast<int>(i) + 1;
    if (const auto* v = std::get_if<std::int64_t>(&values[i])) sqlite3_bind_int64(statement, index, *v);
    else if (const auto* d = std::get_if<double>(&values[i])) sqlite3_bind_double(statement, index, *d);
    else if (const auto* t = std::get_if<std::string>(&values[i]))
      sqlite3_bind_text(statement, index, t->c_str(), static_cast<int>(t->size()), SQLITE_TRANSIENT);
    else sqlite3_bind_null(statement, index);
  }
  std::vector<Row> rows;
  for (;;) {
    const int step = sqlite3_step(statement);
    if (step == SQLITE_DONE) break;
    if (step != SQLITE_ROW) throw InputError(describe(db_, file_, nullptr));
    Row row;
    for (int c = 0; c < sqlite3_column_count(statement); ++c) {
      switch (sqlite3_column_type(statement, c)) {
        case SQLITE_INTEGER: row.emplace_back(static_cast<std::int64_t>(sqlite3_column_int64(statement, c))); break;
        case SQLITE_FLOAT: row.emplace_back(sqlite3_column_double(statement, c)); break;
        case SQLITE_NULL: row.emplace_back(nullptr); break;
        default: row.emplace_back(std::string(reinterpret_cast<const char*>(sqlite3_column_text(statement, c))));
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace reachgrasp::bench
