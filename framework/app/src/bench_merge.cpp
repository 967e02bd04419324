// `reachgrasp bench merge` (bench.hpp): shard databases of one benchmark into one.

#include "reachgrasp/bench.hpp"

#include <charconv>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <unistd.h>

#include "bench_database.hpp"
#include "reachgrasp/error.hpp"

namespace fs = std::filesystem;

namespace reachgrasp {

using bench::Database;
using bench::Row;
using bench::as_text;

std::vector<std::size_t> merge_bench_databases(const fs::path& out, const std::vector<fs::path>& inputs,
                                               bool allow_missing) {
  if (inputs.empty()) throw InputError("reachgrasp bench merge: no input databases");
  if (fs::exists(out)) throw InputError(out.string() + ": exists already; merge writes a new database");
  for (const fs::path& input : inputs)
    if (!fs::is_regular_file(input)) throw InputError(input.string() + ": no such database");

  // The shards must be of one benchmark: the same file content (its hash), the same
  // count N in every K/N, each K once.
  struct Origin {
    std::string hash;
    std::size_t cells = 0, runs = 0, shards = 0;
    fs::path input;
  };
  std::optional<Origin> first;
  std::map<std::size_t, fs::path> shard_of;
  for (const fs::path& input : inputs) {
    Database db(input, false);
    std::map<std::string, std::map<std::string, std::string>> header;  // shard -> key -> value
    for (const Row& row : db.query("SELECT shard, key, value FROM header"))
      header[as_text(row[0])][as_text(row[1])] = as_text(row[2]);
    if (header.empty()) throw InputError(input.string() + ": no header: not a benchmark database");
    for (auto& entry : header) {
      const std::string& shard = entry.first;  // not a structured binding: the lambdas below capture it
      std::map<std::string, std::string>& keys = entry.second;
      // A count the header holds, or InputError naming it.
      const auto number = [&](const std::string& text, const std::string& what) {
        std::size_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || error != std::errc() || end != text.data() + text.size())
          throw InputError(input.string() + ": shard '" + shard + "': its header's " + what + " '" + text +
                           "' is not a count (a damaged database, or one an older reachgrasp wrote: rerun that shard)");
        return value;
      };
      const auto slash = shard.find('/');
      const std::size_t k = number(shard.substr(0, slash), "shard"),
                        n = number(slash == std::string::npos ? "" : shard.substr(slash + 1), "shard count");
      if (k < 1 || k > n)
        throw InputError(input.string() + ": header shard '" + shard + "' is not K/N with 1 <= K <= N");
      const Origin origin{keys["bench_file_hash"], number(keys["cells"], "cells"),
                          number(keys["runs_per_cell"], "runs_per_cell"), n, input};
      if (origin.hash.empty())
        throw InputError(input.string() + ": shard " + shard +
                         " records no bench_file_hash (an older reachgrasp wrote it): rerun that shard");
      if (!first) first = origin;
      const auto differs = [&](const char* what, const auto& mine, const auto& theirs) {
        if (mine != theirs) {
          std::ostringstream text;
          text << input.string() << ": shard " << shard << " is of another benchmark than " << first->input.string()
               << " (" << what << " " << mine << ", there " << theirs << ")";
          throw InputError(text.str());
        }
      };
      differs("bench file hash", origin.hash, first->hash);
      differs("shard count", n, first->shards);
      differs("cells", origin.cells, first->cells);
      differs("runs per cell", origin.runs, first->runs);
      if (const auto [at, fresh] = shard_of.emplace(k, input); !fresh)
        throw InputError(input.string() + ": shard " + shard + " is also in " + at->second.string());
    }
  }

  const fs::path temporary = out.string() + ".tmp" + std::to_string(::getpid());
  if (fs::symlink_status(temporary).type() != fs::file_type::not_found)
    throw InputError(temporary.string() + ": exists (left by a killed merge?); remove it");
  std::vector<std::size_t> missing;
  const auto discard = [&] {
    std::error_code ignored;
    fs::remove(temporary, ignored);
  };
  try {
    if (!out.parent_path().empty()) fs::create_directories(out.parent_path());
    Database db(temporary, true);
    db.execute(bench::kSchema);
    for (const fs::path& input : inputs) {
      db.query("ATTACH DATABASE ?1 AS input", {input.string()});
      try {
        db.execute("BEGIN; INSERT INTO header SELECT * FROM input.header; INSERT INTO runs SELECT * FROM input.runs; "
                   "INSERT INTO skipped SELECT * FROM input.skipped; COMMIT;");
      } catch (const std::exception& error) {
        db.execute("ROLLBACK");
        throw InputError(input.string() + ": cannot be merged (overlapping rows): " + error.what());
      }
      db.execute("DETACH DATABASE input");
    }
    // A cell is complete with all its runs, or skipped.
    std::set<std::size_t> complete;
    for (const Row& row : db.query("SELECT cell FROM runs GROUP BY cell HAVING COUNT(*) = ?1 "
                                   "UNION SELECT cell FROM skipped",
                                   {static_cast<std::int64_t>(first->runs)}))
      complete.insert(static_cast<std::size_t>(std::get<std::int64_t>(row[0])));
    for (std::size_t cell = 0; cell < first->cells; ++cell)
      if (!complete.count(cell)) missing.push_back(cell);
  } catch (...) {
    discard();
    throw;
  }
  if (!missing.empty() && !allow_missing) {
    discard();
    std::string absent;
    for (std::size_t k = 1; k <= first->shards; ++k)
      if (!shard_of.count(k))
        absent += (absent.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first->shards);
    std::string list;
    for (std::size_t i = 0; i < std::min<std::size_t>(missing.size(), 10); ++i)
      list += (i ? ", " : "") + std::to_string(missing[i]);
    throw InputError("reachgrasp bench merge: " + std::to_string(missing.size()) + " of " +
                     std::to_string(first->cells) + " cells have not all their runs (cells " + list +
                     (missing.size() > 10 ? ", ..." : "") + ")" + (absent.empty() ? "" : "; shards absent: " + absent) +
                     "; give --allow-missing to merge what there is");
  }
  fs::rename(temporary, out);
  return missing;
}

}  // namespace reachgrasp
