#pragma once
// The SQLite database of `reachgrasp bench` (internal to the application library).

#include <cmath>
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
