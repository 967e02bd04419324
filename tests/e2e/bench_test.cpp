// `reachgrasp bench`: shards merged hold the same runs as one unsharded benchmark
// (timings aside), refused combinations are skipped with their reason, bad benchmark
// files are bad input.
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <future>
#include <iterator>
#include <thread>

#include <gtest/gtest.h>
#include <sqlite3.h>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

namespace fs = std::filesystem;

// The rows of SQL statements on a database, each as "v1|v2|...|" (NULL as NULL).
std::vector<std::string> query_rows(const fs::path& database, const std::vector<std::string>& statements) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK) << database;
  std::vector<std::string> rows;
  const auto collect = [](void* out, int columns, char** values, char**) {
    std::string row;
    for (int c = 0; c < columns; ++c) row += std::string(values[c] ? values[c] : "NULL") + "|";
    static_cast<std::vector<std::string>*>(out)->push_back(row);
    return 0;
  };
  for (const std::string& sql : statements)
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), collect, &rows, nullptr), SQLITE_OK) << sql;
  sqlite3_close(db);
  return rows;
}

// Every run, timings and the header aside, as text rows in a fixed order.
std::vector<std::string> runs_without_timings(const fs::path& database) {
  return query_rows(database, {"SELECT cell, run, seed, experiment, combination, config, status, termination, icrs, "
                               "evaluations, ik_solves, fc_calls, cost, epsilon FROM runs ORDER BY cell, run",
                               "SELECT 'skipped', cell, combination, reason FROM skipped ORDER BY cell"});
}

fs::path write_bench_file(const fs::path& dir, const std::string& text) {
  const fs::path file = dir / "bench.ini";
  std::ofstream(file) << text;
  return file;
}

TEST(Bench, TwoShardsMergedHoldTheSameRunsAsOneUnshardedBenchmark) {
  const fs::path dir = scratch_directory("bench_shards");
  // A 3-finger hand in one cell: the antipodal test refuses it, and the cell is skipped.
  std::ofstream(dir / "three.ini") << "[object]\nshape = trapezium\nbottom = 10\ntop = 4\nheight = 8\n"
                                      "[contact]\nfriction = 0.3\n[hand]\nplugin = free_fingertips\n";
  const fs::path bench = write_bench_file(
      dir, "experiment = " + paper_experiment("ex1a_rectangle_open6.1") + "\nexperiment = " +
               paper_experiment("ex2_trapezium_open6.1") + "\nexperiment = three.ini\nruns = 2\n"
               "fc_test.plugin = qhull two_finger_antipodal\nsampler.plugin = grid random\nsearch.seed = 1..2\n");
  const std::string plugins = REACHGRASP_TEST_PLUGIN_DIR;
  const CommandResult whole = run_command({"bench", bench.string(), "--out", (dir / "whole").string(), "--plugin-path", plugins});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_NE(whole.out.find("skipped"), std::string::npos) << whole.out;
  for (const char* shard : {"1/2", "2/2"}) {
    const CommandResult part = run_command({"bench", bench.string(), "--out", (dir / ("shard" + std::string(1, shard[0]))).string(),
                                            "--shard", shard, "--jobs", "2", "--plugin-path", plugins});
    ASSERT_EQ(part.exit_code, 0) << part.err;
  }
  const CommandResult merge = run_command({"bench", "merge", (dir / "merged.db").string(), (dir / "shard1/bench.db").string(),
                                           (dir / "shard2/bench.db").string()});
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  const std::vector<std::string> expected = runs_without_timings(dir / "whole/bench.db");
  // 3 experiments x 2 FC tests x 2 samplers x 2 seeds = 24 cells; the 4 antipodal cells
  // of the 3-finger experiment are skipped: 20 x 2 runs + 4 skipped rows.
  EXPECT_EQ(expected.size(), 20u * 2u + 4u);
  EXPECT_EQ(runs_without_timings(dir / "merged.db"), expected);
  // The skipped cells say why.
  bool reason = false;
  for (const std::string& row : expected) reason |= row.find("two planar frictional contacts only") != std::string::npos;
  EXPECT_TRUE(reason);
  // Merging a shard twice is refused.
  const CommandResult twice = run_command({"bench", "merge", (dir / "twice.db").string(), (dir / "shard1/bench.db").string(),
                                           (dir / "shard1/bench.db").string()});
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir / "twice.db"));
  fs::remove_all(dir);
}

// Issue 11: merge accepted shards of different benchmark files, or 1/2 with 2/4, and
// never said that a cell was missing.
TEST(Bench, MergeRefusesShardsOfAnotherBenchmarkAndReportsMissingCells) {
  const fs::path dir = scratch_directory("bench_merge_checks");
  const std::string ex1a = "experiment = " + paper_experiment("ex1a_rectangle_open6.1") + "\n";
  const auto shard = [&](const std::string& text, const std::string& name, const std::string& k_of_n) {
    fs::create_directories(dir / name);
    std::ofstream(dir / name / "b.ini") << text;
    const CommandResult r = run_command({"bench", (dir / name / "b.ini").string(), "--out", (dir / name).string(), "--shard", k_of_n});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return (dir / name / "bench.db").string();
  };
  const std::string four = ex1a + "search.seed = 1..4\n";
  const std::string a12 = shard(four, "a12", "1/2"), a22 = shard(four, "a22", "2/2"), a24 = shard(four, "a24", "2/4");
  const std::string b22 = shard(ex1a + "search.seed = 5..8\n", "b22", "2/2");
  const auto merge = [&](std::vector<std::string> args) {
    args.insert(args.begin(), {"bench", "merge"});
    return run_command(args);
  };
  const auto refused = [&](const CommandResult& r, const std::string& message) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "m.db"));
  };
  const std::string m = (dir / "m.db").string();
  refused(merge({m, a12, b22}), "is of another benchmark than " + a12 + " (bench file hash");
  refused(merge({m, a12, a24}), "(shard count 4, there 2)");
  // One shard of two: cells 1 and 3 (seeds 2 and 4) are missing.
  refused(merge({m, a12}), "2 of 4 cells have not all their runs (cells 1, 3); shards absent: 2/2; give --allow-missing");
  const CommandResult partial = merge({"--allow-missing", m, a12});
  EXPECT_EQ(partial.exit_code, 0) << partial.err;
  EXPECT_NE(partial.out.find("2 cell(s) lack runs"), std::string::npos) << partial.out;
  EXPECT_EQ(runs_without_timings(m).size(), 2u);
  fs::remove(m);
  const CommandResult whole = merge({m, a12, a22});
  EXPECT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(whole.out.find("lack runs"), std::string::npos) << whole.out;
  EXPECT_EQ(runs_without_timings(m).size(), 4u);
  fs::remove_all(dir);
}

// Issue 11: a benchmark whose bench.db a reader held aborted (exit 134: an exception in a
// worker thread). A lock held for 1 s only delays a write (SQLite's busy timeout is 5 s);
// a lock held until the benchmark ends makes its next write fail after 5 s: exit 2 and
// the reason. Neither depends on how fast the runs are (the sanitizer build is ~30x
// slower); the benchmark has enough runs to be still writing when the lock is taken.
TEST(Bench, ALockOnTheDatabaseDelaysTheBenchOrEndsItWithTheReason) {
  const fs::path dir = scratch_directory("bench_locked");
  for (const bool held_to_the_end : {false, true}) {
    const fs::path out = dir / (held_to_the_end ? "held" : "brief");
    const fs::path files = out.string() + "_files";
    fs::create_directories(files);
    const fs::path bench = write_bench_file(files, "experiment = " + paper_experiment("ex3_sah_rectangle") +
                                                       (held_to_the_end ? "\nsearch.seed = 1..12\n" : "\nsearch.seed = 1..3\n"));
    auto command = std::async(std::launch::async, [&] {
      return run_command({"bench", bench.string(), "--out", out.string(), "--jobs", "2"});
    });
    // As soon as the database exists, lock it as a writer would (readers then wait too).
    for (int waited = 0; !fs::exists(out / "bench.db") && waited < 60000; waited += 5)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((out / "bench.db").c_str(), &db), SQLITE_OK);
    sqlite3_busy_timeout(db, 60000);
    ASSERT_EQ(sqlite3_exec(db, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    CommandResult result;
    if (held_to_the_end) {
      result = command.get();
    } else {
      std::this_thread::sleep_for(std::chrono::seconds(1));
    }
    sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    if (held_to_the_end) {
      EXPECT_EQ(result.exit_code, 2) << result.err;
      EXPECT_NE(result.err.find("bench.db: database is locked (held by another process for more than 5 s)"), std::string::npos)
          << result.err;
    } else {
      result = command.get();
      EXPECT_EQ(result.exit_code, 0) << result.err;
      EXPECT_EQ(runs_without_timings(out / "bench.db").size(), 3u);
    }
  }
  fs::remove_all(dir);
}

TEST(Bench, BadBenchmarkFilesAreBadInputAndWriteNothing) {
  const fs::path dir = scratch_directory("bench_bad");
  const std::string ex1a = "experiment = " + paper_experiment("ex1a_rectangle_open6.1") + "\n";
  fs::create_directories(dir / "other");  // a second experiment of the same name
  fs::copy_file(paper_experiment("ex1a_rectangle_open6.1"), dir / "other" / "ex1a_rectangle_open6.1.ini");
  for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
           {ex1a + "colour = red\n", "bench.ini:2: colour = red: unknown key 'colour' (expected experiment"},
           {ex1a + "seed = 1..3\n", "bench.ini:2: seed = 1..3: unknown key 'seed' (did you mean 'seeds'?)"},
           {ex1a + "runs = 0\n", "bench.ini:2: runs = 0: expected an integer >= 1"},
           {ex1a + "runs = 2\nruns = 3\n", "bench.ini:3: runs = 3: runs is set twice"},
           {ex1a + "warmup = -1\n", "bench.ini:2: warmup = -1: expected an integer >= 0"},
           {ex1a + "seeds = -3..2\n", "expected seeds >= 0 (integers, or a range A..B), got '-3'"},
           {ex1a + "seeds = 1.5\n", "expected seeds >= 0 (integers, or a range A..B), got '1.5'"},
           {ex1a + "seeds = 1..3\nsearch.seed = 4 5\n", "both seeds and search.seed are given"},
           {ex1a + "hand.max_opening = 6..5:0.5\n", "'6..5:0.5': FIRST > LAST"},
           {ex1a + "hand.max_opening = 5..6:0\n", "'5..6:0': the step must be > 0"},
           {ex1a + "hand.max_opening = 5..6:-1\n", "'5..6:-1': the step must be > 0"},
           {ex1a + "hand.max_opening = 5..x:0.5\n", "'5..x:0.5': not numbers"},
           {ex1a + "hand.max_opening = 0..1:1e-9\n", "more than 100000 values"},
           {ex1a + "search.seed = -9223372036854775807..9223372036854775807:3\n", "more than 100000 values"},
           {ex1a + "search.seed = 5..2\n", "expected a range FIRST..LAST"},
           {ex1a + "hand.max_openin = 3\n", "unknown key 'max_openin'"},
           {ex1a + "search.seed = 1..100000\nsampler.samples = 1..100\n", "make more than 1000000 cells"},
           {ex1a + "experiment = other/ex1a_rectangle_open6.1.ini\n", "another experiment file is also named 'ex1a_rectangle_open6.1'"},
           {"runs = 2\n", "no 'experiment = PATH' line"},
           {"experiment = missing.ini\n", "no such experiment file"}}) {
    const fs::path bench = write_bench_file(dir, text);
    const CommandResult result = run_command({"bench", bench.string(), "--out", (dir / "out").string()});
    EXPECT_EQ(result.exit_code, 2) << text;
    EXPECT_NE(result.err.find(message), std::string::npos) << result.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << text;
  }
  fs::remove_all(dir);
}

// Issue 15: `runs = 5` repeated one seed, ranges were integers only, the first cell paid
// the warm-up, the configuration was text, and the plot had one bar per cell.
TEST(Bench, SeedsGiveDifferentSearchesAndTheSummaryGroupsByAlternative) {
  const fs::path dir = scratch_directory("bench_seeds");
  const fs::path bench = write_bench_file(dir, "experiment = " + paper_experiment("ex2_trapezium_open6.1") +
                                                   "\nseeds = 1..10\nwarmup = 2\nsampler.plugin = random halton\n"
                                                   "hand.max_opening = 5.5..6.5:0.5\n");
  const CommandResult r = run_command({"bench", bench.string(), "--out", (dir / "out").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path db = dir / "out" / "bench.db";
  // 2 samplers x 3 openings, each with the 10 seeds recorded once (the warm-ups are not).
  EXPECT_EQ(query_rows(db, {"SELECT DISTINCT combination FROM runs ORDER BY cell"}),
            (std::vector<std::string>{"sampler.plugin=random hand.max_opening=5.5|",
                                      "sampler.plugin=random hand.max_opening=6|",
                                      "sampler.plugin=random hand.max_opening=6.5|",
                                      "sampler.plugin=halton hand.max_opening=5.5|",
                                      "sampler.plugin=halton hand.max_opening=6|",
                                      "sampler.plugin=halton hand.max_opening=6.5|"}));
  EXPECT_EQ(query_rows(db, {"SELECT COUNT(*), COUNT(DISTINCT seed), MIN(seed), MAX(seed), MIN(run), MAX(run) FROM runs "
                            "GROUP BY cell"}),
            std::vector<std::string>(6, "10|10|1|10|1|10|"));
  // Each run's configuration holds its seed, typed: SQL compares it without CAST.
  EXPECT_EQ(query_rows(db, {"SELECT COUNT(*) FROM runs WHERE json_extract(config, '$.search.seed') = seed AND "
                            "typeof(json_extract(config, '$.search.seed')) = 'integer' AND "
                            "typeof(json_extract(config, '$.hand.max_opening')) = 'real' AND "
                            "typeof(json_extract(config, '$.sampler.plugin')) = 'text'"}),
            std::vector<std::string>{"60|"});
  // The seeds are different searches: the random sampler's ten differ in what they find.
  const std::vector<std::string> random_outcomes =
      query_rows(db, {"SELECT DISTINCT evaluations, cost FROM runs WHERE cell = 0"});
  EXPECT_GE(random_outcomes.size(), 5u) << ::testing::PrintToString(random_outcomes);
  EXPECT_EQ(query_rows(db, {"SELECT value FROM header WHERE key IN ('runs_per_cell', 'warmup') ORDER BY key"}),
            (std::vector<std::string>{"10|", "2|"}));
  // The summary: a table per varied key, each value over all its runs (3 openings x 10
  // seeds per sampler).
  const auto line_of = [&](const std::string& start) {
    const auto at = r.out.find("\nex2_trapezium_open6.1  " + start);
    return at == std::string::npos ? std::string() : r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
  };
  EXPECT_NE(r.out.find("by sampler.plugin (every other key's values and every seed):"), std::string::npos) << r.out;
  EXPECT_NE(line_of("random ").find(" 30 "), std::string::npos) << r.out;
  EXPECT_NE(line_of("5.5 ").find(" 20 "), std::string::npos) << r.out;
  // bench.svg: one panel per key, a box (quartiles) and a median line per value.
  std::ifstream svg_file(dir / "out" / "bench.svg");
  const std::string svg((std::istreambuf_iterator<char>(svg_file)), std::istreambuf_iterator<char>());
  const auto count = [](const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count(svg, ">by sampler.plugin<"), 1u);
  EXPECT_EQ(count(svg, ">by hand.max_opening<"), 1u);
  EXPECT_EQ(count(svg, "class=\"time\""), 2u + 3u);
  EXPECT_EQ(count(svg, "class=\"median\""), 2u + 3u);
  EXPECT_EQ(count(svg, "class=\"success\""), 2u + 3u);
  // bench report: one HTML page with the header, the plot and the tables.
  const CommandResult report = run_command({"bench", "report", db.string(), "--out", (dir / "page.html").string()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  std::ifstream page_file(dir / "page.html");
  const std::string page((std::istreambuf_iterator<char>(page_file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(count(page, "<svg"), 1u);
  EXPECT_EQ(count(page, "<table"), 1u + 1u + 2u) << "header, combinations, one per key";
  EXPECT_NE(page.find("<td>runs_per_cell</td><td>10</td>"), std::string::npos);
  EXPECT_NE(page.find("<td>sampler.plugin=halton hand.max_opening=6.5</td><td>10</td>"), std::string::npos);
  const CommandResult missing = run_command({"bench", "report", (dir / "none.db").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.db: no such database"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

// Arguments as a slip of the hand gives them (issue 11): `bench merge --help a.db` created
// a database named --help, --shard -1/-1 ran nothing, `bench summary` overwrote the
// summary.txt and bench.svg beside the database.
TEST(Bench, OptionsAndShardsAreCheckedAndSummaryWritesOnlyToStandardOutput) {
  const fs::path dir = scratch_directory("bench_arguments");
  const std::string here = "cd " + quote(dir.string()) + " && " + quote(REACHGRASP_COMMAND);
  EXPECT_EQ(WEXITSTATUS(std::system((here + " bench merge --help a.db >/dev/null").c_str())), 0);
  EXPECT_EQ(WEXITSTATUS(std::system((here + " bench merge a.db --frobnicate 2>/dev/null").c_str())), 2);
  EXPECT_TRUE(fs::is_empty(dir)) << "no file named after an option";

  const fs::path bench =
      write_bench_file(dir, "experiment = " + paper_experiment("ex1a_rectangle_open6.1") + "\nsearch.seed = 1..2\n");
  for (const char* shard : {"-1/-1", "0/2", "3/2", "1/", "x/2", "1/2/3"}) {
    const CommandResult r = run_command({"bench", bench.string(), "--out", (dir / "out").string(), "--shard", shard});
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_NE(r.err.find("expected K/N with 1 <= K <= N"), std::string::npos) << shard << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << shard;
  }
  ASSERT_EQ(run_command({"bench", bench.string(), "--out", (dir / "out").string()}).exit_code, 0);
  fs::remove(dir / "out" / "summary.txt");
  fs::remove(dir / "out" / "bench.svg");
  const CommandResult summary = run_command({"bench", "summary", (dir / "out" / "bench.db").string()});
  EXPECT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(summary.out.find("ex1a_rectangle_open6.1"), std::string::npos) << summary.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.txt"));
  EXPECT_FALSE(fs::exists(dir / "out" / "bench.svg"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace reachgrasp::testing
