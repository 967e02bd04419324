// One force-closure call per FC plugin on planar 2-finger (4 wrenches) and 4-finger
// (8 wrenches) grasps of the paper's rectangle (μ = 0.5), and in R^6 on 4-finger grasps
// of a box mesh (8 cone edges each, μ = 0.5): 64 random grasps in turn, FC and not
// (`fc_share` says how many were FC). Run: build/bin/fc_benchmark
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/mesh.hpp"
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

// 64 random 4-finger grasps of a 2 x 1.5 x 1 box mesh: their wrenches (6 x 32) and contacts.
struct SpatialGrasps {
  std::vector<Eigen::MatrixXd> wrenches;
  std::vector<reachgrasp::GraspContacts> contacts;
  SpatialGrasps() {
    const reachgrasp::ContactSurface surface =
        reachgrasp::mesh_surface(reachgrasp::box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 3));
    const double rho = surface.points().colwise().norm().maxCoeff();
    std::mt19937_64 random(6);
    std::uniform_int_distribution<std::size_t> contact(0, surface.size() - 1);
    for (int g = 0; g < 64; ++g) {
      Eigen::MatrixXd w(6, 32), one;
      reachgrasp::GraspContacts c;
      c.points.resize(3, 4), c.normals.resize(3, 4), c.friction = 0.5, c.torque_scale = rho;
      for (Eigen::Index i = 0; i < 4; ++i) {
        const std::size_t k = contact(random);
        reachgrasp::primitive_wrenches(surface, k, reachgrasp::FrictionModel{0.5, 8}, rho, one);
        w.middleCols(8 * i, 8) = one;
        c.points.col(i) = surface.point(k), c.normals.col(i) = surface.normal(k);
      }
      wrenches.push_back(w), contacts.push_back(c);
    }
  }
};

void BM_ForceClosureSpatial(benchmark::State& state, const std::string& plugin) {
  static const SpatialGrasps grasps;
  const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const auto test = loader.load<reachgrasp::ForceClosureTest>(plugin);
  std::size_t next = 0;
  for (auto _ : state) {
    const std::size_t g = next++ % grasps.wrenches.size();
    benchmark::DoNotOptimize(test->evaluate(grasps.wrenches[g], 8, &grasps.contacts[g]));
  }
  int fc = 0;
  for (std::size_t g = 0; g < grasps.wrenches.size(); ++g)
    fc += test->evaluate(grasps.wrenches[g], 8, &grasps.contacts[g]).status == reachgrasp::FcStatus::force_closure;
  state.counters["fc_share"] = fc / static_cast<double>(grasps.wrenches.size());
}

}  // namespace

int main(int argc, char** argv) {
  const reachgrasp::Grasp two{33, 125}, four{188, 88, 16, 116};
  for (const std::string plugin : {"qhull", "lp", "two_finger_antipodal", "facet_enumeration", "simplex"}) {
    benchmark::RegisterBenchmark(("BM_ForceClosure/" + plugin + "/2_fingers").c_str(), BM_ForceClosure, plugin, two);
    if (plugin != "two_finger_antipodal")
      benchmark::RegisterBenchmark(("BM_ForceClosure/" + plugin + "/4_fingers").c_str(), BM_ForceClosure, plugin, four);
  }
  for (const std::string plugin : {"qhull", "lp", "simplex"})
    benchmark::RegisterBenchmark(("BM_ForceClosure/" + plugin + "/R6_4_fingers_8_edges").c_str(), BM_ForceClosureSpatial,
                                 plugin)
        ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
