// The SQLite side of bench_database.hpp: libreachgrasp_sqlite, loaded by the commands
// that open a bench database.
#include "bench_database.hpp"

#include <sqlite3.h>

#include <cstring>

#include "reachgrasp/error.hpp"

namespace reachgrasp::bench {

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

class SqliteConnection final : public Connection {
 public:
  SqliteConnection(const std::filesystem::path& file, bool create);
  ~SqliteConnection() override { sqlite3_close(db_); }
  SqliteConnection(const SqliteConnection&) = delete;
  SqliteConnection& operator=(const SqliteConnection&) = delete;

  void execute(const std::string& sql) override;
  std::vector<Row> query(const std::string& sql, const Row& values) override;

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

SqliteConnection::SqliteConnection(const std::filesystem::path& file, bool create) : file_(file) {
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

void SqliteConnection::execute(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = describe(db_, file_, error);
    sqlite3_free(error);
    throw InputError(message);
  }
}

std::vector<Row> SqliteConnection::query(const std::string& sql, const Row& values) {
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

std::unique_ptr<Connection> open_connection(const std::filesystem::path& file, bool create) {
  return std::make_unique<SqliteConnection>(file, create);
}

}  // namespace
}  // namespace reachgrasp::bench

extern "C" __attribute__((visibility("default"))) const reachgrasp::bench::ConnectionOpener
    reachgrasp_open_sqlite_connection = &reachgrasp::bench::open_connection;
