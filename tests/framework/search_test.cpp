// The search of DESIGN §1.6 with the in-tree plugins: limits, starts, restarts,
// determinism. (The paper's examples themselves are in tests/e2e.)
#include "reachgrasp/search.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/problem.hpp"
#include "reachgrasp/sampler.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {
namespace {

SearchResult search(const std::string& example, const std::vector<std::string>& overrides) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const Experiment experiment = load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/" + example + ".ini",
                                          overrides, loader);
  return run_search(experiment);
}

const std::string kUnreachable = "ex1b_rectangle_open2";

// A sampler that throws, or returns a grasp just past its box's first region.
class BrokenSampler final : public BoxSampler {
 public:
  explicit BrokenSampler(bool outside) : outside_(outside) {}

 protected:
  void do_sample(const RegionSet& box, RandomEngine&, std::vector<Grasp>& out) const override {
    if (!outside_) throw std::runtime_error("out of ideas");
    Grasp grasp;
    grasp.push_back((box.region(0).interval()->hi() + 1) % box.region(0).surface_size());  // one past the region's end
    for (std::size_t i = 1; i < box.finger_count(); ++i) grasp.push_back(box.region(i).at(0));
    out.push_back(grasp);
  }

 private:
  bool outside_;
};

// Issue 12: a sampler that threw escaped the search (an internal error, exit 3), and
// one outside its box was a logic_error; both are now the search's status.
TEST(Search, ASamplerThatThrowsOrLeavesItsBoxEndsTheSearchWithPluginError) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const Experiment e =
      load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/" + kUnreachable + ".ini", {}, loader);
  for (const bool outside : {false, true}) {
    const BrokenSampler sampler(outside);
    const SearchResult r = search_reachable_grasp(*e.problem, *e.hand, *e.fc_test, sampler, *e.ik, e.search);
    EXPECT_EQ(r.status, SearchStatus::plugin_error);
    EXPECT_EQ(r.message.rfind("sampler 'unnamed': sample: ", 0), 0u) << r.message;
    EXPECT_NE(r.message.find(outside ? ", outside its box [" : "out of ideas"), std::string::npos) << r.message;
    EXPECT_EQ(r.icrs.size(), 1u);  // the first box's sampling ended it
  }
}

TEST(Search, StopsAtTheIterationLimit) {
  const SearchResult r = search(kUnreachable, {"search.max_iterations=5"});
  EXPECT_EQ(r.status, SearchStatus::iteration_limit);
  EXPECT_EQ(r.iterations, 5u);
  EXPECT_EQ(r.icrs.size(), 5u);
  EXPECT_TRUE(r.has_grasp);  // the cheapest grasp seen is still reported
}

TEST(Search, StopsAtTheEvaluationLimit) {
  const SearchResult r = search(kUnreachable, {"search.max_evaluations=50"});
  EXPECT_EQ(r.status, SearchStatus::evaluation_limit);
  EXPECT_EQ(r.evaluations, 50u);
}

TEST(Search, StopsAtTheTimeLimit) {
  const SearchResult r = search(kUnreachable, {"search.max_seconds=1e-9"});
  EXPECT_EQ(r.status, SearchStatus::time_limit);
}

TEST(Search, FrictionlessTwoFingerGraspsAreNeverFcSoThereIsNoStart) {
  const SearchResult r = search(kUnreachable, {"contact.friction=0", "search.start="});
  EXPECT_EQ(r.status, SearchStatus::no_start);
  EXPECT_FALSE(r.has_grasp);
  EXPECT_GT(r.fc_calls, 0u);
}

TEST(Search, AGivenStartThatIsNotFcIsReported) {
  const SearchResult r = search(kUnreachable, {"search.start=10,80"});
  EXPECT_EQ(r.status, SearchStatus::no_start);
  EXPECT_NE(r.message.find("(10, 80) is not force closure"), std::string::npos) << r.message;
}

TEST(Search, RestartsFromGraspsOutsideEveryExploredBox) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const Experiment experiment =
      load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/" + kUnreachable + ".ini",
                      {"search.max_starts=3", "search.start="}, loader);
  const SearchResult r = run_search(experiment);
  ASSERT_EQ(r.starts.size(), 3u);
  EXPECT_EQ(r.status, SearchStatus::exhausted);
  const auto in_a_box_before = [&](const Grasp& g, std::size_t start) {
    for (const IcrsRecord& record : r.icrs)
      if (record.start < start && (record.regions.box.contains(g) || record.regions.box.contains(Grasp{g[1], g[0]})))
        return true;
    return false;
  };
  for (std::size_t s = 1; s < r.starts.size(); ++s)
    EXPECT_FALSE(in_a_box_before(r.starts[s], s)) << "start " << s << " " << r.starts[s].to_string() << " lies in an earlier box";
  // Starts are chosen by quality, the best ε of start_candidates = 100 FC draws: each
  // start's ε is above the 90th percentile of the ε of uniformly random FC grasps outside
  // the boxes explored before it (by chance below it with probability 0.9^100 < 3e-5),
  // never a boundary grasp of ε near 0.
  const WrenchModel& wrenches = experiment.problem->planar()->wrenches();
  std::mt19937_64 random(7);
  std::uniform_int_distribution<std::size_t> contact(0, wrenches.object().size() - 1);
  for (std::size_t s = 0; s < r.starts.size(); ++s) {
    std::vector<double> epsilons;
    while (epsilons.size() < 400) {
      const Grasp g{contact(random), contact(random)};
      const GraspQuality quality = evaluate_grasp_quality(wrenches, g);
      if (quality.status == FcStatus::force_closure && g[0] != g[1] && !in_a_box_before(g, s)) epsilons.push_back(quality.epsilon);
    }
    std::nth_element(epsilons.begin(), epsilons.begin() + 360, epsilons.end());
    EXPECT_GT(evaluate_grasp_quality(wrenches, r.starts[s]).epsilon, epsilons[360]) << "start " << s;
  }
}

// restart_after: a start whose walk computes that many ICRS in a row without a grasp of
// lower merit is given up for the next (the paper's walk of ex1b explores 46 ICRS).
TEST(Search, AbandonsAStartWhoseWalkStopsImproving) {
  const SearchResult paper = search(kUnreachable, {"search.max_starts=1"});
  const SearchResult r = search(kUnreachable, {"search.max_starts=4", "search.restart_after=3"});
  ASSERT_EQ(r.starts.size(), 4u);
  EXPECT_EQ(r.status, SearchStatus::exhausted);
  EXPECT_NE(r.message.find("abandoned after restart_after = 3 ICRS"), std::string::npos) << r.message;
  std::vector<std::size_t> per_start(r.starts.size(), 0);
  for (const IcrsRecord& record : r.icrs) ++per_start[record.start];
  EXPECT_LT(per_start[0], paper.icrs.size()) << "the first start's walk was cut short";
  for (std::size_t s = 0; s < per_start.size(); ++s) EXPECT_GE(per_start[s], 3u) << "start " << s;
  // Until it was abandoned, the first start walked as the paper's walk does.
  for (std::size_t i = 0; i < per_start[0]; ++i)
    EXPECT_EQ(r.icrs[i].regions.box.regions(), paper.icrs[i].regions.box.regions()) << "ICRS " << i;
}

TEST(Search, IsReproducibleForASeedAndVariesWithIt) {
  const SearchResult a = search(kUnreachable, {"search.start=", "search.max_starts=2"});
  const SearchResult b = search(kUnreachable, {"search.start=", "search.max_starts=2"});
  ASSERT_EQ(a.icrs.size(), b.icrs.size());
  for (std::size_t i = 0; i < a.icrs.size(); ++i) EXPECT_EQ(a.icrs[i].regions.box.regions(), b.icrs[i].regions.box.regions());
  EXPECT_EQ(a.starts, b.starts);
  bool differs = false;
  for (int seed = 2; seed < 6 && !differs; ++seed)
    differs = search(kUnreachable, {"search.start=", "search.max_starts=1", "search.seed=" + std::to_string(seed)})
                  .starts.front() != a.starts.front();
  EXPECT_TRUE(differs) << "the seed does not drive the choice of start";
}

TEST(Search, EveryIcrsSeedIsTheStartOrAVertexOfAnEarlierBox) {
  const SearchResult r = search(kUnreachable, {});
  ASSERT_GT(r.icrs.size(), 1u);
  EXPECT_EQ(r.icrs.front().regions.seed, r.starts.front());
  std::vector<Grasp> corners;
  for (std::size_t i = 1; i < r.icrs.size(); ++i) {
    bool is_vertex = false;
    for (std::size_t j = 0; j < i && !is_vertex; ++j) {
      r.icrs[j].regions.box.representatives(corners);
      is_vertex = std::find(corners.begin(), corners.end(), r.icrs[i].regions.seed) != corners.end();
    }
    EXPECT_TRUE(is_vertex) << "ICRS " << i << " seed " << r.icrs[i].regions.seed.to_string();
  }
  // No grasp is expanded twice.
  for (std::size_t i = 0; i < r.icrs.size(); ++i)
    for (std::size_t j = i + 1; j < r.icrs.size(); ++j) EXPECT_NE(r.icrs[i].regions.seed, r.icrs[j].regions.seed);
}

}  // namespace
}  // namespace reachgrasp
