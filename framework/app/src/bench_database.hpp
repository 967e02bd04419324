#pragma once
// The SQLite database of `reachgrasp bench` (internal to the application library).

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace reachgrasp::bench {

using Value = std::variant<std::nullptr_t, std::int64_t, double, std::string>;
using Row = std::vector<Value>;

// An open SQLite database (sqlite_connection.cpp, in the library libreachgrasp_sqlite,
// which links SQLite). It is loaded only by the commands that use a database: SQLite
// binds some 1 500 symbols when it is loaded, about 0.4 ms of every process start.
class Connection {
 public:
  virtual ~Connection() = default;
  virtual void execute(const std::string& sql) = 0;
  virtual std::vector<Row> query(const std::string& sql, const Row& values) = 0;
};
// reachgrasp_open_sqlite_connection: opens `file` (creating it if `create`).
using ConnectionOpener = std::unique_ptr<Connection> (*)(const std::filesystem::path& file, bool create);

// One open database; statements run with bound values. Throws InputError naming the file,
// SQLite's message and the system's reason on any SQLite error (a damaged file, a full
// disk, a lock held longer than the busy timeout).
class Database {
 public:
  Database(const std::filesystem::path& file, bool create);

  // Runs SQL (several statements allowed) without results.
  void execute(const std::string& sql) { connection_->execute(sql); }
  // Runs one statement with `values` bound to ?1.., returns every result row.
  std::vector<Row> query(const std::string& sql, const Row& values = {}) { return connection_->query(sql, values); }

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::unique_ptr<Connection> connection_;
};

// A value as a number (integers converted; NaN for text and NULL) or as text ("" unless text).
inline double as_double(const Value& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::nan("");
}

inline std::string as_text(const Value& value) {
  if (const auto* t = std::get_if<std::string>(&value)) return *t;
  return {};
}

// The schema (README.md, "Benchmarks"): header, runs, skipped.
extern const char* const kSchema;
// Columns of `runs`, in order.
extern const std::vector<std::string> kRunColumns;

}  // namespace reachgrasp::bench
