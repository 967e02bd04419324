// Wall time of one full search per paper example (DESIGN §1.6) and per 3-D SAH experiment
// (experiments/3d/*_sah.ini), as the command runs it but without reading the experiment or
// writing the result. The SAH experiments run one search per repetition:
// build/bin/search_benchmark --benchmark_repetitions=5 gives the median of five (a
// whole-run figure: scripts/time-examples.sh).
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/search.hpp"

namespace {

// `name`: an experiment file under experiments/, without ".ini".
void BM_Search(benchmark::State& state, const std::string& name, const std::vector<std::string>& overrides = {}) {
  const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const reachgrasp::Experiment experiment = reachgrasp::load_experiment(
      std::string(REACHGRASP_SOURCE_DIR) + "/experiments/" + name + ".ini", overrides, loader);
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

BENCHMARK_CAPTURE(BM_Search, ex1a, std::string("paper/ex1a_rectangle_open6.1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, ex1b, std::string("paper/ex1b_rectangle_open2"))->Unit(benchmark::kMillisecond);
// Restarts: ex1a with fingertips at most 2 apart, random starts, ratio 0.5: none of its
// 10 starts is reachable, so the search explores each and picks the next.
BENCHMARK_CAPTURE(BM_Search, ex1a_L2_random_restarts, std::string("paper/ex1a_rectangle_open6.1"),
                  std::vector<std::string>{"hand.max_opening=2", "search.start=random", "search.quality_ratio=0.5"})
    ->Unit(benchmark::kMillisecond);
// The same with the exact planar FC test confirming the starts (a microsecond, qhull ~20).
BENCHMARK_CAPTURE(BM_Search, ex1a_L2_random_restarts_facets, std::string("paper/ex1a_rectangle_open6.1"),
                  std::vector<std::string>{"hand.max_opening=2", "search.start=random", "search.quality_ratio=0.5",
                                           "fc_test.plugin=facet_enumeration"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, ex2, std::string("paper/ex2_trapezium_open6.1"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Search, ex3, std::string("paper/ex3_sah_rectangle"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, ex4, std::string("paper/ex4_sah_ellipse"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, ex5, std::string("paper/ex5_sah_star"))->Unit(benchmark::kMillisecond)->Iterations(1);
// The SAH's first reachable, collision-free grasp on 3-D objects.
BENCHMARK_CAPTURE(BM_Search, sphere_sah, std::string("3d/sphere_sah"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, box_sah, std::string("3d/box_sah"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, cylinder_sah, std::string("3d/cylinder_sah"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, torus_sah, std::string("3d/torus_sah"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Search, l_block_sah, std::string("3d/l_block_sah"))->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
