// Wall time of one full search per paper example (DESIGN §1.6), as the command runs it
// but without reading the experiment or writing the result. The SAH examples run one
// search per repetition: build/bin/search_benchmark --benchmark_repetitions=5 gives the
// median of five (a whole-run figure: scripts/time-examples.sh).
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/search.hpp"

namespace {

void BM_PaperExampleSearch(benchmark::State& state, const std::string& name,
                           const std::vector<std::string>& overrides = {}) {
  const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const reachgrasp::Experiment experiment = reachgrasp::load_experiment(
      std::string(REACHGRASP_SOURCE_DIR) + "/experiments/paper/" + name + ".ini", overrides, loader);
  reachgrasp::SearchResult result;
  double start_selection = 0, search = 0;  // summed over the iterations
  for (auto _ : state) {
    result = reachgrasp::run_search(experiment);
    benchmark::DoNotOptimize(result.evaluations);
    for (const reachgrasp::PhaseTiming& phase : result.timing) {
      if (phase.phase == "start_selection") start_selection += phase.seconds;
      if (phase.phase == "search") search += phase.seconds;
    }
  }
  state.counters["icrs"] = static_cast<double>(result.icrs.size());
  state.counters["evaluations"] = static_cast<double>(result.evaluations);
  state.counters["starts"] = static_cast<double>(result.starts.size());
  // The mean start selection per search and its share of the search time.
  state.counters["start_selection_s"] = start_selection / static_cast<double>(state.iterations());
  state.counters["start_share"] = search > 0 ? start_selection / search : 0.0;
  state.SetLabel(reachgrasp::to_string(result.status));
}

BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex1a, std::string("ex1a_rectangle_open6.1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex1b, std::string("ex1b_rectangle_open2"))->Unit(benchmark::kMillisecond);
// Restarts: ex1a with fingertips at most 2 apart, random starts, ratio 0.5: none of its
// 10 starts is reachable, so the search explores each and picks the next.
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex1a_L2_random_restarts, std::string("ex1a_rectangle_open6.1"),
                  std::vector<std::string>{"hand.max_opening=2", "search.start=random", "search.quality_ratio=0.5"})
    ->Unit(benchmark::kMillisecond);
// The same with the exact planar FC test confirming the starts (a microsecond, qhull ~20).
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex1a_L2_random_restarts_facets, std::string("ex1a_rectangle_open6.1"),
                  std::vector<std::string>{"hand.max_opening=2", "search.start=random", "search.quality_ratio=0.5",
                                           "fc_test.plugin=facet_enumeration"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex2, std::string("ex2_trapezium_open6.1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex3, std::string("ex3_sah_rectangle"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex4, std::string("ex4_sah_ellipse"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_PaperExampleSearch, ex5, std::string("ex5_sah_star"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
