// Distance queries against a planar object's solid (reachgrasp::Prism): points, segments
// and boxes around the paper's star r(φ) = 3 / (1 + 0.5 cos 3φ) scaled by 9 (radius 18 to
// 54), thickness 10, with 200, 1000 and 10000 contour vertices. Queries are drawn once
// (seed 7) in the star's bounding box grown by 15, then split by outcome: `separated`
// (distance > 0) and `meeting` (<= 0); each iteration is one query, cycling through 4096.
// Segments: length uniform in [5, 30]; boxes: half extents uniform in [1, 8], uniform
// random rotation. Run: build/bin/prism_benchmark
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>

#include "reachgrasp/prism.hpp"

namespace {

constexpr unsigned kSeed = 7;
constexpr double kThickness = 10.0;
constexpr std::size_t kQueries = 4096;

reachgrasp::Prism star(int vertices) {
  std::vector<Eigen::Vector2d> contour;
  for (int k = 0; k < vertices; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / vertices, r = 9.0 * 3.0 / (1.0 + 0.5 * std::cos(3.0 * phi));
    contour.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  return reachgrasp::Prism(std::move(contour), kThickness);
}

struct Query {
  Eigen::Vector3d a, b;       // segment ends, or box centre and half extents
  Eigen::Matrix3d rotation;   // boxes
};

enum class Kind { kPoint, kSegment, kBox };
enum class Outcome { kSeparated, kMeeting, kAny };

double run(const reachgrasp::Prism& prism, Kind kind, const Query& q) {
  switch (kind) {
    case Kind::kPoint: return prism.point(q.a).distance;
    case Kind::kSegment: return prism.segment(q.a, q.b).distance;
    case Kind::kBox: return prism.box(q.a, q.rotation, q.b).distance;
  }
  return 0.0;
}

std::vector<Query> queries(const reachgrasp::Prism& prism, Kind kind, Outcome outcome) {
  std::mt19937_64 random(kSeed);
  std::uniform_real_distribution<double> x(-69.0, 42.0), y(-62.0, 62.0), z(-20.0, 20.0), unit(-1.0, 1.0);
  std::vector<Query> out;
  while (out.size() < kQueries) {
    Query q{{x(random), y(random), z(random)}, {}, Eigen::Matrix3d::Identity()};
    if (kind == Kind::kSegment) {
      const Eigen::Vector3d along = Eigen::Vector3d(unit(random), unit(random), unit(random)).normalized();
      q.b = q.a + (5.0 + 12.5 * (unit(random) + 1.0)) * along;
    } else if (kind == Kind::kBox) {
      q.b = Eigen::Vector3d(4.5 + 3.5 * unit(random), 4.5 + 3.5 * unit(random), 4.5 + 3.5 * unit(random));
      const Eigen::Vector4d quaternion(unit(random), unit(random), unit(random), unit(random));
      q.rotation = Eigen::Quaterniond(quaternion.normalized()).toRotationMatrix();
    }
    const double distance = run(prism, kind, q);
    if (outcome == Outcome::kAny || (outcome == Outcome::kSeparated) == (distance > 0.0)) out.push_back(q);
  }
  return out;
}

void BM_Prism(benchmark::State& state, Kind kind, Outcome outcome) {
  const reachgrasp::Prism prism = star(static_cast<int>(state.range(0)));
  const std::vector<Query> pool = queries(prism, kind, outcome);
  std::size_t next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run(prism, kind, pool[next]));
    next = next + 1 == pool.size() ? 0 : next + 1;
  }
  state.SetLabel("star x9, thickness 10, seed 7, " + std::to_string(state.range(0)) + " vertices");
}

void BM_PrismBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(star(static_cast<int>(state.range(0))).thickness());
  state.SetLabel("star x9, " + std::to_string(state.range(0)) + " vertices (includes making the contour)");
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<const char*, Kind> kinds[] = {
      {"point", Kind::kPoint}, {"segment", Kind::kSegment}, {"box", Kind::kBox}};
  const std::pair<const char*, Outcome> outcomes[] = {
      {"separated", Outcome::kSeparated}, {"meeting", Outcome::kMeeting}, {"any", Outcome::kAny}};
  for (const auto& [kind_name, kind] : kinds)
    for (const auto& [outcome_name, outcome] : outcomes)
      benchmark::RegisterBenchmark((std::string("BM_Prism/") + kind_name + "/" + outcome_name).c_str(), BM_Prism, kind,
                                   outcome)
          ->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_PrismBuild", BM_PrismBuild)->Arg(1000)->Arg(1000000)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
