// The reachability cost as the walk evaluates it (DESIGN §1.5): one IK call of the
// experiment's solver, graded by the full criterion against the object's solid, with a
// warm start from a neighbouring grasp's configuration. Paper Example 3 (the SAH on the
// 160 x 140 rectangle, experiments/paper/ex3_sah_rectangle.ini, as configured there); the
// SAH on a scanned YCB bottle with every default (experiments/ycb/mustard_sah.ini: the mesh
// itself as the solid, the IK guided by its distance grid) and on a cylinder of its size
// with as many contacts (benchmarks/objects/bottle_cylinder_sah.ini: an exact solid).
//
// The targets: the grasp the search finds is solved once; its neighbours (each contact
// moved along the contour, or along the mesh's edges) are then split by what that solver
// makes of them, warm started from the found configuration: near ones (up to 3 points or
// edges away; on the contour 1.5 mm) that it reaches, and far ones (40 to 120 points, or
// 15 to 40 edges) that it does not. Each benchmark iteration solves one target, in turn;
// `median_us` is the median over the targets of their own time, `solves` the local solves
// and `iterations` the solver's iterations per call. The `_unwatched` cases solve the same
// targets with the lm option watch_hinges off (its default is on). BM_MeshSolidSetup builds
// the mesh solid of the drill subdivided to 126 000 vertices: its time and the process's
// peak resident memory (`peak_rss_mb`).
// Run: build/bin/reach_cost_benchmark --benchmark_repetitions=5
#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <chrono>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/mesh_file.hpp"
#include "reachgrasp/mesh_solid.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/search.hpp"

namespace {

using reachgrasp::Grasp;

struct Setup {
  reachgrasp::PluginLoader loader{{REACHGRASP_PLUGIN_DIR}};
  reachgrasp::Experiment experiment, unwatched;
  std::optional<reachgrasp::Reachability> reachability;
  Eigen::VectorXd found;
  std::vector<reachgrasp::IkRequest> reachable, unreachable;

  explicit Setup(const std::string& file)
      : experiment(reachgrasp::load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/" + file, {}, loader)),
        unwatched(reachgrasp::load_experiment(std::string(REACHGRASP_SOURCE_DIR) + "/" + file, {"ik.watch_hinges=false"},
                                              loader)) {
    reachability.emplace(*experiment.hand, experiment.problem->solid(), experiment.search.reach);
    const reachgrasp::SearchResult result = reachgrasp::run_search(experiment);
    if (result.status != reachgrasp::SearchStatus::found) throw std::runtime_error(file + " found no grasp");
    found = result.ik.variables;
    const reachgrasp::ContactSurface& surface = experiment.problem->surface();
    const std::size_t ring = surface.size();
    std::mt19937_64 random(7);
    // A contact moved `steps` along the contour (either way), or `steps` random edges.
    const auto moved = [&](std::size_t contact, int steps) {
      if (surface.is_contour())
        return static_cast<std::size_t>((static_cast<long>(contact) + steps + 10 * static_cast<long>(ring)) %
                                        static_cast<long>(ring));
      for (int s = 0; s < std::abs(steps); ++s) {
        const auto next = surface.neighbours(contact);
        contact = next[std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(random)];
      }
      return contact;
    };
    const bool contour = surface.is_contour();
    std::uniform_int_distribution<int> near(-3, 3), far(contour ? 40 : 15, contour ? 120 : 40), sign(0, 1);
    for (int trial = 0; trial < 400 && (reachable.size() < 50 || unreachable.size() < 50); ++trial) {
      const bool want_near = trial % 2 == 0;
      Grasp grasp;
      for (std::size_t i = 0; i < result.grasp.size(); ++i)
        grasp.push_back(moved(result.grasp[i], want_near ? near(random) : (sign(random) ? 1 : -1) * far(random)));
      const reachgrasp::IkRequest target{reachgrasp::contact_targets(surface, grasp), &found, &*reachability};
      if (!reachability->contacts_compatible(target.targets)) continue;
      const bool solved = experiment.ik->solve(*experiment.hand, target).status == reachgrasp::IkStatus::solved;
      if (want_near && solved && reachable.size() < 50) reachable.push_back(target);
      if (!want_near && !solved && unreachable.size() < 50) unreachable.push_back(target);
    }
  }
};

const Setup& setup(const std::string& file) {
  static std::map<std::string, std::unique_ptr<const Setup>> instances;
  auto& instance = instances[file];
  if (!instance) instance = std::make_unique<const Setup>(file);
  return *instance;
}

void BM_ReachCost(benchmark::State& state, const std::string& file, bool reachable, bool watch_hinges) {
  const Setup& s = setup(file);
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

const std::string kEx3 = "experiments/paper/ex3_sah_rectangle.ini";
const std::string kScan = "experiments/ycb/mustard_sah.ini";
const std::string kCylinder = "benchmarks/objects/bottle_cylinder_sah.ini";
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_unreachable, kEx3, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_reachable_warm, kEx3, true, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_unreachable_unwatched, kEx3, false, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ex3_reachable_warm_unwatched, kEx3, true, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ycb_mustard_unreachable, kScan, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_ycb_mustard_reachable_warm, kScan, true, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_bottle_cylinder_unreachable, kCylinder, false, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ReachCost, sah_bottle_cylinder_reachable_warm, kCylinder, true, true)
    ->Unit(benchmark::kMicrosecond);

// The mesh solid of a 126 000-vertex scan (the drill subdivided twice): set-up time, and
// the peak resident memory of the process once built.
void BM_MeshSolidSetup(benchmark::State& state) {
  reachgrasp::TriangleMesh mesh = reachgrasp::read_closed_mesh_file(
      std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/objects/ycb/YcbPowerDrill.obj", 1000.0).mesh;
  mesh = reachgrasp::subdivide_mesh(std::move(mesh), 100000);
  mesh.vertices.colwise() -= reachgrasp::centre_of_mass(mesh);
  for (auto _ : state) {
    const reachgrasp::MeshSolid solid(mesh, {});
    benchmark::DoNotOptimize(solid.point(Eigen::Vector3d::Zero()).distance);
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["vertices"] = static_cast<double>(mesh.vertices.cols());
  state.counters["peak_rss_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_MeshSolidSetup)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
