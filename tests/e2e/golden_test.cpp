// The paper's examples against their results stored in the repository
// (tests/data/golden/<experiment>.json), so that a change of architecture that is meant
// to change nothing can be seen to change nothing (issue 12): the status, the contacts
// found, the cost, the number of ICRS and every ICRS's seed and regions. Contacts, counts
// and regions must be equal; costs within 1e-9 relative (a reordered sum may move the
// last bits).
//
// The stored results are written from a run, never by hand: after a change that is MEANT
// to change them, regenerate with
//   REACHGRASP_UPDATE_GOLDEN=1 build/bin/e2e_tests --gtest_filter='*Golden*'
// and say in the commit why they changed.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

using nlohmann::json;

// What the comparison covers, taken from a result.json.
json summary_of(const json& result) {
  json icrs = json::array();
  for (const json& one : result["search"]["icrs"])
    icrs.push_back({{"assignment", one["assignment"]}, {"seed", one["seed"]}, {"regions", one["regions"]}});
  json summary = {{"status", result["status"]},
                  {"termination", result["search"]["termination"]},
                  {"starts", result["search"]["starts"]},
                  {"icrs_count", result["search"]["icrs"].size()},
                  {"icrs", icrs},
                  {"contacts", nullptr},
                  {"cost", nullptr}};
  if (result["grasp"].is_object()) {
    summary["contacts"] = result["grasp"]["contacts"];
    summary["cost"] = result["grasp"]["cost"];
  }
  return summary;
}

// One key a line, one ICRS a line: a change shows as the lines it touches.
std::string format_summary(const json& summary) {
  std::string text = "{";
  for (auto it = summary.begin(); it != summary.end(); ++it) {
    text += std::string(it == summary.begin() ? "" : ",") + "\n \"" + it.key() + "\": ";
    if (it.key() != "icrs") {
      text += it.value().dump();
      continue;
    }
    text += "[";
    for (std::size_t k = 0; k < it.value().size(); ++k) text += (k ? ",\n  " : "\n  ") + it.value()[k].dump();
    text += "\n ]";
  }
  return text + "\n}\n";
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, ThePaperExampleGivesItsStoredResult) {
  const std::string name = GetParam();
  const RunOutcome run = run_experiment(paper_experiment(name), {}, "golden_" + name);
  ASSERT_TRUE(run.result.is_object()) << run.command.err;
  const json now = summary_of(run.result);
  const std::filesystem::path file = std::string(REACHGRASP_SOURCE_DIR) + "/tests/data/golden/" + name + ".json";
  if (std::getenv("REACHGRASP_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(file) << format_summary(now);
    GTEST_SKIP() << "wrote " << file;
  }
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  const json stored = json::parse(read_file(file));
  for (const char* key : {"status", "termination", "starts", "icrs_count", "contacts"})
    EXPECT_EQ(now[key], stored[key]) << key;
  // Region by region, so that a difference says which ICRS.
  ASSERT_EQ(now["icrs"].size(), stored["icrs"].size());
  for (std::size_t k = 0; k < stored["icrs"].size(); ++k) EXPECT_EQ(now["icrs"][k], stored["icrs"][k]) << "ICRS " << k;
  if (stored["cost"].is_number()) {
    const double a = now["cost"].get<double>(), b = stored["cost"].get<double>();
    EXPECT_LE(std::abs(a - b), 1e-9 * std::max(1.0, std::abs(b))) << a << " vs " << b;
  } else {
    EXPECT_TRUE(now["cost"].is_null());
  }
}

INSTANTIATE_TEST_SUITE_P(Paper, Golden,
                         ::testing::Values("ex1a_rectangle_open6.1", "ex1b_rectangle_open2", "ex2_trapezium_open6.1",
                                           "ex3_sah_rectangle", "ex4_sah_ellipse", "ex5_sah_star"),
                         [](const auto& info) {
                           std::string name = info.param.substr(0, info.param.find('_'));
                           return name;
                         });

}  // namespace
}  // namespace reachgrasp::testing
