#pragma once
// The SQLite database of `reachgrasp bench` (internal to the framework library).

#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

struct sqlite3;

namespace reachgrasp::bench {

using Value = std::variant<std::nullptr_t, std::int64_t, double, std::string>;
using Row = std::vector<Value>;

// One open database; statements run with bound values. Throws InputError naming the file,
// SQLite's message and the system's reason on any SQLite error (a damaged file, a full
// disk, a lock held longer than the busy timeout).
class Database {
 public:
  Database(const std::filesystem::path& file, bool create);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  // Runs SQL (several statements allowed) without results.
  void execute(const std::string& sql);
  // Runs one statement with `values` bound to ?1.., returns every result row.
  std::vector<Row> query(const std::string& sql, const Row& values = {});

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  sqlite3* db_ = nullptr;
};

// The schema (README.md, "Benchmarks"): header, runs, skipped.
extern const char* const kSchema;
// Columns of `runs`, in order.
extern const std::vector<std::string> kRunColumns;

}  // namespace reachgrasp::bench
