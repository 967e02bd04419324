// The reachability cost as the walk evaluates it (DESIGN §1.5): one IK call of the
// experiment's solver, graded by the full criterion against the object's solid, with a
// warm start from a neighbouring grasp's configuration. Paper Example 3 (the SAH on the
// 160 x 140 rectangle, experiments/paper/ex3_sah_rectangle.ini, as configured there).
//
// The targets: the grasp the search finds is solved once; its neighbours (each contact
// shifted along the contour) are then split by what that solver makes of them, warm
// started from the found configuration: near ones (shifts up to ±3 points, 1.5 mm) that
// it reaches, and far ones (shifts of 40 to 120 points) that it does not. Each benchmark
// iteration solves one target, in turn; `median_us` is the median over the targets of
// their own time, `solves` the local solves and `iterations` the
// solver's iterations per call. The `_unwatched` cases solve the same targets with the
// lm option watch_hinges off (its default is on).
// Run: build/bin/reach_cost_benchmark --benchmark_repetitions=5
#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/search.hpp"

namespace {

using reachgrasp::Grasp;

struct Setup {
  reachgrasp::PluginLoader loader{{REACHGRASP_PLUGIN_DIR}};
  reachgrasp::Experiment experiment = reachgrasp::load_experiment(
      std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex3_sah_rectangle.ini", {}, loader);
  reachgrasp::Reachability reachability{*experiment.hand, experiment.problem->solid(), experiment.search.reach};
  reachgrasp::Experiment unwatched = reachgrasp::load_experiment(
      std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/ex3_sah_rectangle.ini", {"ik.watch_hinges=false"},
      loader);
  Eigen::VectorXd found;
  std::vector<reachgrasp::IkRequest> reachable, unreachable;

  Setup() {
    const reachgrasp::SearchResult result = reachgrasp::run_search(experiment);
    if (result.status != reachgrasp::SearchStatus::found) throw std::runtime_error("ex3 found no grasp");
    found = result.ik.variables;
    const std::size_t ring = experiment.problem->size();
    std::mt19937_64 random(7);
    std::uniform_int_distribution<int> near(-3, 3), far(40, 120), sign(0, 1);
    for (int trial = 0; trial < 400 && (reachable.size() < 50 || unreachable.size() < 50); ++trial) {
      const bool want_near = trial % 2 == 0;
      Grasp grasp;
      for (std::size_t i = 0; i < result.grasp.size(); ++i) {
        const std::size_t contact = result.grasp[i];
        const int shift = want_near ? near(random) : (sign(random) ? 1 : -1) * far(random);
        grasp.push_back(static_cast<std::size_t>((static_cast<long>(contact) + shift + 10 * static_cast<long>(ring)) %
                                                 static_cast<long>(ring)));
      }
      const reachgrasp::IkRequest target{reachgrasp::contact_targets(experiment.problem->surface(), grasp), &found, &reachability};
      if (!reachability.contacts_compatible(target.targets)) continue;
      const bool solved = experiment.ik->solve(*experiment.hand, target).status == reachgrasp::IkStatus::solved;
      if (want_near && solved && reachable.size() < 50) reachable.push_back(target);
      if (!want_near && !solved && unreachable.size() < 50) unreachable.push_back(target);
    }
  }
};

const Setup& setup() {
  static const Setup instance;
  return instance;
}

void BM_ReachCost(benchmark::State& state, bool reachable, bool watch_hinges) {
  const Setup& s = setup();
  const reachgrasp::IkSolver& ik = *(watch_hinges ? s.experiment : s.unwatched).ik;
  const std::vector<reachgrasp::IkRequest>& targets = reachable ? s.reachable : s.unreachable;
  if (targets.empty()) {
    state.SkipWithError("no targets of this kind");
    return;
  }
  std::vector<double> microseconds;
  double solves = 0.0, iterations = 0.0;
  std::size_t next = 0;
  for (auto _ : state) {
    const reachgrasp::IkRequest& target = targets[next++ % targets.size()];
    const auto begin = std::chrono::steady_clock::now();
    const reachgrasp::IkResult result = ik.solve(*s.experiment.hand, target);
    microseconds.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count());
    solves += result.starts;
    iterations += result.iterations;
    benchmark::DoNotOptimize(result.cost);
  }
  std::nth_element(microseconds.begin(), microseconds.begin() + static_cast<long>(microseconds.size() / 2),
                   microseconds.end());
  state.counters["median_us"] = microseconds[microseconds.size() / 2];
  state.counters["solves"] = solves / static_cast<double>(microseconds.size());
  state.counters["iterations"] = iterations / static_cast<double>(microseconds.size());
  state.counters["targets"] = static_cast<double>(targets.size());
}

BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_unreachable, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_reachable_warm, true, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_unreachable_unwatched, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_reachable_warm_unwatched, true, false)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
