// One force-closure call per FC plugin on planar 2-finger (4 wrenches) and 4-finger
// (8 wrenches) grasps of the paper's rectangle (μ = 0.5). Run: build/bin/fc_benchmark
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/wrench.hpp"

namespace {

void BM_ForceClosure(benchmark::State& state, const std::string& plugin, reachgrasp::Grasp grasp) {
  const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const auto test = loader.load<reachgrasp::ForceClosureTest>(plugin);
  reachgrasp::ObjectSpec spec;
  spec.shape = "rectangle";
  const reachgrasp::Object object = reachgrasp::make_object(spec);
  const reachgrasp::WrenchModel wrenches(object, 0.5);
  const reachgrasp::GraspWrenches w = wrenches.grasp_wrenches(grasp);
  const reachgrasp::GraspContacts contacts = wrenches.grasp_contacts(grasp);
  for (auto _ : state)
    benchmark::DoNotOptimize(test->evaluate(w, reachgrasp::kPlanarWrenchesPerContact, &contacts));
  state.SetLabel(reachgrasp::to_string(test->evaluate(w, reachgrasp::kPlanarWrenchesPerContact, &contacts).status));
}

}  // namespace

int main(int argc, char** argv) {
  const reachgrasp::Grasp two{33, 125}, four{188, 88, 16, 116};
  for (const std::string plugin : {"qhull", "lp", "two_finger_antipodal", "facet_enumeration"}) {
    benchmark::RegisterBenchmark(("BM_ForceClosure/" + plugin + "/2_fingers").c_str(), BM_ForceClosure, plugin, two);
    if (plugin != "two_finger_antipodal")
      benchmark::RegisterBenchmark(("BM_ForceClosure/" + plugin + "/4_fingers").c_str(), BM_ForceClosure, plugin, four);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
