// One ICRS computation (hull, search zones, region growth; DESIGN §1.4) around an FC
// grasp of the paper's rectangle with 200 and 1000 boundary points, 2 and 4 fingers.
// Run: build/bin/icrs_benchmark
#include <benchmark/benchmark.h>

#include "reachgrasp/independent_contact_regions.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/wrench.hpp"

namespace {

void BM_Icrs(benchmark::State& state) {
  reachgrasp::ObjectSpec spec;
  spec.shape = "rectangle";
  spec.points = static_cast<std::size_t>(state.range(0));
  const reachgrasp::Object object = reachgrasp::make_object(spec);
  const reachgrasp::WrenchModel wrenches(object, 0.5);
  // Straight across the 6-apart faces, and one contact per face; indices scale with N.
  const auto at = [&](double fraction) { return static_cast<std::size_t>(fraction * static_cast<double>(spec.points)); };
  const reachgrasp::Grasp grasp = state.range(1) == 2 ? reachgrasp::Grasp{at(0.165), at(0.665)}
                                                      : reachgrasp::Grasp{at(0.94), at(0.44), at(0.08), at(0.58)};
  std::size_t region_points = 0;
  for (auto _ : state) {
    const auto icrs = reachgrasp::compute_independent_contact_regions(wrenches, grasp, 0.5);
    region_points = 0;
    for (const auto& region : icrs.box.regions()) region_points += region.size();
    benchmark::DoNotOptimize(region_points);
  }
  state.counters["region_points"] = static_cast<double>(region_points);
}

BENCHMARK(BM_Icrs)->ArgNames({"points", "fingers"})->Args({200, 2})->Args({1000, 2})->Args({200, 4})->Args({1000, 4});

}  // namespace

BENCHMARK_MAIN();
