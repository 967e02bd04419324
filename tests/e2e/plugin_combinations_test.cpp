// Every combination of FC test and box sampler gives the paper's two-finger examples the
// same outcome (found / not found): swapping an algorithm through an experiment file
// changes how, not whether.
#include <tuple>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "command.hpp"

namespace reachgrasp::testing {
namespace {

using Combination = std::tuple<std::string, std::string, std::string>;  // example, fc_test, sampler

class PluginCombinations : public ::testing::TestWithParam<Combination> {};

TEST_P(PluginCombinations, GiveThePaperOutcome) {
  const auto& [example, fc_test, sampler] = GetParam();
  const bool reachable = example != "ex1b_rectangle_open2";
  const auto out = scratch_directory(example + fc_test + sampler);
  const CommandResult run = run_command({"run", paper_experiment(example), "--out", out.string(), "--set",
                                         "fc_test.plugin=" + fc_test, "--set", "sampler.plugin=" + sampler});
  EXPECT_EQ(run.exit_code, reachable ? 0 : 1) << run.err << run.out;
  const nlohmann::json result = nlohmann::json::parse(read_file(out / "result.json"));
  EXPECT_EQ(result["status"], reachable ? "found" : "not_found");
  EXPECT_EQ(result["config"]["fc_test"]["plugin"], fc_test);
  EXPECT_EQ(result["config"]["sampler"]["plugin"], sampler);
  if (reachable) EXPECT_TRUE(result["grasp"]["force_closure"].get<bool>());
  std::filesystem::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(
    PaperExamples, PluginCombinations,
    ::testing::Combine(::testing::Values("ex1a_rectangle_open6.1", "ex1b_rectangle_open2", "ex2_trapezium_open6.1"),
                       ::testing::Values("qhull", "lp", "two_finger_antipodal", "facet_enumeration"),
                       ::testing::Values("grid", "random", "halton")),
    [](const auto& info) {
      std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" + std::get<2>(info.param);
      for (char& c : name)
        if (c == '.') c = 'p';
      return name;
    });

}  // namespace
}  // namespace reachgrasp::testing
