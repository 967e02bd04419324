// One IK solve per solver and hand, on reachable targets made by forward kinematics of
// a mid-range configuration, without a warm start (every start may be needed), graded
// with R <= 1e-3, the normals within their tolerance and no object (the collision checks
// between fingers off, as in the IK conformance suite).
// Run: build/bin/ik_benchmark
#include <string>

#include <benchmark/benchmark.h>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/reachability.hpp"

namespace {

void BM_IkSolve(benchmark::State& state, const std::string& solver_name, const std::string& hand_name) {
  const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const auto hand = loader.load<reachgrasp::Hand>(hand_name);
  const auto solver = loader.load<reachgrasp::IkSolver>(solver_name);
  Eigen::VectorXd lower, upper;
  hand->variable_bounds(lower, upper);
  // Mid-range joints; unbounded variables (position, wrist) at small values.
  Eigen::VectorXd q(hand->variable_count());
  for (Eigen::Index i = 0; i < q.size(); ++i)
    q[i] = std::isfinite(lower[i]) && std::isfinite(upper[i]) ? 0.5 * (lower[i] + upper[i]) : 0.1 * static_cast<double>(i % 3);
  reachgrasp::FingertipKinematics fk;
  hand->forward_kinematics(q, fk, false);
  reachgrasp::IkRequest request;
  request.targets.points = fk.positions;
  request.targets.normals = hand->has_fingertip_normals() ? fk.normals : reachgrasp::FingerPoints::Zero(3, fk.positions.cols());
  reachgrasp::ReachCriterion criterion;
  criterion.reach_tolerance = 1e-3;
  criterion.check_fingertip_collision = criterion.check_hand_self = false;
  const reachgrasp::Reachability reachability(*hand, nullptr, criterion);
  request.reachability = &reachability;
  reachgrasp::IkResult result;
  for (auto _ : state) benchmark::DoNotOptimize(result = solver->solve(*hand, request));
  state.counters["iterations"] = result.iterations;
  state.counters["starts"] = result.starts;
  state.SetLabel(reachgrasp::to_string(result.status));
}

}  // namespace

int main(int argc, char** argv) {
  for (const std::string hand : {"two_finger_opening", "sah"})
    for (const std::string solver : {"closed_form", "ceres", "nlopt", "lm"}) {
      if (solver == "closed_form" && hand == "sah") continue;  // the SAH has no closed form
      benchmark::RegisterBenchmark(("BM_IkSolve/" + solver + "/" + hand).c_str(), BM_IkSolve, solver, hand)
          ->Unit(benchmark::kMicrosecond);
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
