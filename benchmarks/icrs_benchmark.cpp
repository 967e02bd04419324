// One ICRS computation (hull, search zones, region growth; DESIGN §1.4) around an FC
// grasp of the paper's rectangle with 200 and 1000 boundary points, 2 and 4 fingers; and
// in R^6 (spatial_icr.hpp, qhull's hull of 32 wrenches included) around 4 contacts at a
// tetrahedron's vertices on a 2452-vertex sphere mesh, 8 cone edges, μ = 0.5, ratio 0.5.
// Run: build/bin/icrs_benchmark
#include <benchmark/benchmark.h>

#include "reachgrasp/independent_contact_regions.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/spatial_icr.hpp"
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

void BM_SpatialIcrs(benchmark::State& state) {
  const reachgrasp::ContactSurface surface = reachgrasp::mesh_surface(reachgrasp::sphere_mesh(1.0, 50, 50));
  reachgrasp::Grasp grasp;
  for (const Eigen::Vector3d direction : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                          Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)}) {
    Eigen::Index nearest = 0;
    (surface.points().colwise() - direction.normalized()).colwise().squaredNorm().minCoeff(&nearest);
    grasp.push_back(static_cast<std::size_t>(nearest));
  }
  const reachgrasp::FrictionModel friction{0.5, 8};
  std::size_t region_points = 0;
  for (auto _ : state) {
    const auto icrs = reachgrasp::compute_spatial_independent_contact_regions(surface, friction, 1.0, grasp, 0.5);
    if (icrs.status != reachgrasp::FcStatus::force_closure) state.SkipWithError("the seed is not FC");
    region_points = 0;
    for (const auto& region : icrs.box.regions()) region_points += region.size();
    benchmark::DoNotOptimize(region_points);
  }
  state.counters["vertices"] = static_cast<double>(surface.size());
  state.counters["region_points"] = static_cast<double>(region_points);
}
BENCHMARK(BM_SpatialIcrs)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
