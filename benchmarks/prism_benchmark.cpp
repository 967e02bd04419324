// Distance queries against a planar object's solid (reachgrasp::Prism): points, segments
// and boxes around the paper's star r(φ) = 3 / (1 + 0.5 cos 3φ) scaled by 9 (radius 18 to
// 54), thickness 10, with 200, 1000 and 10000 contour vertices. Queries are drawn once
// (seed 7) in the star's bounding box grown by 15, then split by outcome: `separated`
// (distance > 0) and `meeting` (<= 0); each iteration is one query, cycling through 4096.
// Segments: length uniform in [5, 30]; boxes: half extents uniform in [1, 8], uniform
// random rotation. Run: build/bin/prism_benchmark (medians: --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true).
//
// Against FCL 0.7 (the reference of tests/framework/prism_test.cpp), on the very same query
// pools: the prism as a closed triangle mesh (BVHModel<OBBRSSd>, caps fanned from the
// origin, built once outside the timing, as are the FCL objects of every query), the
// query as a sphere of radius 1e-9 (point), a capsule of radius 1e-9 (segment) or a Boxd.
// BM_Fcl/<shape>/... is fcl::distance (GST_LIBCCD, distance_tolerance 1e-12 as in the
// test, no nearest points; ours also returns witness and direction), BM_FclCollide/... is
// fcl::collide (GST_LIBCCD, one contact, none computed). `agree` is the fraction of the
// pool where FCL's answer matches ours (distance to 1e-6 when separated; meeting vs not).
// Only `separated` asks the same question of both (there FCL matches ours to ~1e-10).
// FCL's mesh is a surface, so on a meeting query fcl::distance returns -1 (a flag, not a
// depth) when the shape crosses it, and the positive distance to the surface when it lies
// wholly inside; never the depth of the deepest point that Prism returns. fcl::collide is
// a yes/no and says "no" for a shape wholly inside (the test adds an inside test for
// that): every meeting point, ~11% of meeting segments, ~1% of meeting boxes.
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>
#include <benchmark/benchmark.h>
#include <fcl/fcl.h>

#include "reachgrasp/prism.hpp"

namespace {

constexpr unsigned kSeed = 7;
constexpr double kThickness = 10.0;
constexpr std::size_t kQueries = 4096;
constexpr double kFclRadius = 1e-9;  // points and segments as tiny spheres and capsules

std::vector<Eigen::Vector2d> star_contour(int vertices) {
  std::vector<Eigen::Vector2d> contour;
  for (int k = 0; k < vertices; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / vertices, r = 9.0 * 3.0 / (1.0 + 0.5 * std::cos(3.0 * phi));
    contour.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  return contour;
}

reachgrasp::Prism star(int vertices) { return reachgrasp::Prism(star_contour(vertices), kThickness); }

// The same solid for FCL: a closed mesh, counter-clockwise contour, caps as a fan from the
// origin (the star is star-shaped about it; ear clipping gives slivers that hurt GJK).
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> star_mesh(int vertices) {
  const std::vector<Eigen::Vector2d> c = star_contour(vertices);
  const double h = kThickness / 2;
  const auto at = [&](int i, double z) { return fcl::Vector3d(c[i % vertices].x(), c[i % vertices].y(), z); };
  auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  mesh->beginModel();
  for (int i = 0; i < vertices; ++i) {
    mesh->addTriangle(fcl::Vector3d(0, 0, h), at(i, h), at(i + 1, h));
    mesh->addTriangle(fcl::Vector3d(0, 0, -h), at(i + 1, -h), at(i, -h));
    mesh->addTriangle(at(i, -h), at(i + 1, -h), at(i + 1, h));
    mesh->addTriangle(at(i, -h), at(i + 1, h), at(i, h));
  }
  mesh->endModel();
  return mesh;
}

struct Query {
  Eigen::Vector3d a, b;       // segment ends, or box centre and half extents
  Eigen::Matrix3d rotation;   // boxes
};

enum class Kind { kPoint, kSegment, kBox };
enum class Outcome { kSeparated, kMeeting, kAny };
enum class Fcl { kDistance, kCollide };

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

// The query as an FCL object: a tiny sphere at the point, a thin capsule along the segment
// (FCL's capsule is centred, along z), the box.
std::unique_ptr<fcl::CollisionObjectd> fcl_object(Kind kind, const Query& q) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  if (kind == Kind::kPoint) {
    shape = std::make_shared<fcl::Sphered>(kFclRadius);
    pose.translation() = q.a;
  } else if (kind == Kind::kSegment) {
    shape = std::make_shared<fcl::Capsuled>(kFclRadius, (q.b - q.a).norm());
    pose.translation() = 0.5 * (q.a + q.b);
    pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), q.b - q.a).toRotationMatrix();
  } else {
    shape = std::make_shared<fcl::Boxd>(2.0 * q.b);
    pose.linear() = q.rotation;
    pose.translation() = q.a;
  }
  return std::make_unique<fcl::CollisionObjectd>(shape, pose);
}

// One contour size, one kind, one outcome: built on first use, shared by ours and FCL's
// benchmarks (the same pool, the same order) and by Google Benchmark's repeated runs.
struct Setup {
  reachgrasp::Prism prism;
  std::vector<Query> pool;
  std::vector<double> ours;  // our distance of each query
  std::shared_ptr<fcl::CollisionObjectd> mesh;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  double agree[2] = {-1.0, -1.0};  // per Fcl job, once measured
};

Setup& setup(int vertices, Kind kind, Outcome outcome) {
  static std::map<std::tuple<int, Kind, Outcome>, std::unique_ptr<Setup>> cache;
  std::unique_ptr<Setup>& s = cache[{vertices, kind, outcome}];
  if (!s) {
    s.reset(new Setup{star(vertices), {}, {}, {}, {}});
    s->pool = queries(s->prism, kind, outcome);
    for (const Query& q : s->pool) s->ours.push_back(run(s->prism, kind, q));
  }
  return *s;
}

Setup& fcl_setup(int vertices, Kind kind, Outcome outcome) {
  static std::map<int, std::shared_ptr<fcl::CollisionObjectd>> meshes;
  Setup& s = setup(vertices, kind, outcome);
  if (!s.mesh) {
    std::shared_ptr<fcl::CollisionObjectd>& mesh = meshes[vertices];
    if (!mesh) mesh = std::make_shared<fcl::CollisionObjectd>(star_mesh(vertices));
    s.mesh = mesh;
    for (const Query& q : s.pool) s.objects.push_back(fcl_object(kind, q));
  }
  return s;
}

const fcl::DistanceRequestd& distance_request() {
  static const fcl::DistanceRequestd request = [] {
    fcl::DistanceRequestd r;
    r.distance_tolerance = 1e-12;
    r.gjk_solver_type = fcl::GST_LIBCCD;
    return r;
  }();
  return request;
}

const fcl::CollisionRequestd& collision_request() {
  static const fcl::CollisionRequestd request = [] {
    fcl::CollisionRequestd r;
    r.gjk_solver_type = fcl::GST_LIBCCD;
    return r;
  }();
  return request;
}

// FCL's answer, in our terms: the distance (the sphere's and capsule's radius added back),
// or 0 / 1 for meeting / not.
double fcl_run(const Setup& s, Kind kind, Fcl job, std::size_t i, fcl::CollisionResultd& collision) {
  if (job == Fcl::kCollide) {
    collision.clear();
    return fcl::collide(s.mesh.get(), s.objects[i].get(), collision_request(), collision) > 0 ? 0.0 : 1.0;
  }
  fcl::DistanceResultd result;
  fcl::distance(s.mesh.get(), s.objects[i].get(), distance_request(), result);
  return result.min_distance + (kind == Kind::kBox ? 0.0 : kFclRadius);
}

std::string label(int vertices) {
  return "star x9, thickness 10, seed 7, " + std::to_string(vertices) + " vertices";
}

void BM_Prism(benchmark::State& state, Kind kind, Outcome outcome) {
  const Setup& s = setup(static_cast<int>(state.range(0)), kind, outcome);
  std::size_t next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(run(s.prism, kind, s.pool[next]));
    next = next + 1 == s.pool.size() ? 0 : next + 1;
  }
  state.SetLabel(label(static_cast<int>(state.range(0))));
}

void BM_Fcl(benchmark::State& state, Kind kind, Outcome outcome, Fcl job) {
  Setup& s = fcl_setup(static_cast<int>(state.range(0)), kind, outcome);
  fcl::CollisionResultd collision;
  std::size_t next = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fcl_run(s, kind, job, next, collision));
    next = next + 1 == s.pool.size() ? 0 : next + 1;
  }
  double& agree = s.agree[static_cast<int>(job)];
  if (agree < 0.0) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < s.pool.size(); ++i) {
      const double ours = s.ours[i], fcl = fcl_run(s, kind, job, i, collision);
      count += job == Fcl::kCollide ? (fcl == 0.0) == (ours <= 0.0)
                                    : ours > 0.0 ? std::abs(ours - fcl) <= 1e-6 : fcl <= 0.0;
    }
    agree = static_cast<double>(count) / static_cast<double>(s.pool.size());
  }
  state.counters["agree"] = agree;
  state.SetLabel(label(static_cast<int>(state.range(0))));
}

void BM_PrismBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(star(static_cast<int>(state.range(0))).thickness());
  state.SetLabel("star x9, " + std::to_string(state.range(0)) + " vertices (includes making the contour)");
}

}  // namespace

int main(int argc, char** argv) {
  const struct {
    const char *ours, *fcl;
    Kind kind;
  } kinds[] = {{"point", "sphere", Kind::kPoint}, {"segment", "capsule", Kind::kSegment}, {"box", "box", Kind::kBox}};
  const std::pair<const char*, Outcome> outcomes[] = {
      {"separated", Outcome::kSeparated}, {"meeting", Outcome::kMeeting}, {"any", Outcome::kAny}};
  for (const auto& [ours, fcl, kind] : kinds)
    for (const auto& [outcome_name, outcome] : outcomes) {
      const std::string suffix = std::string("/") + outcome_name;
      benchmark::RegisterBenchmark(("BM_Prism/" + std::string(ours) + suffix).c_str(), BM_Prism, kind, outcome)
          ->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_Fcl/" + std::string(fcl) + suffix).c_str(), BM_Fcl, kind, outcome,
                                   Fcl::kDistance)
          ->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
      benchmark::RegisterBenchmark(("BM_FclCollide/" + std::string(fcl) + suffix).c_str(), BM_Fcl, kind, outcome,
                                   Fcl::kCollide)
          ->Arg(200)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
    }
  benchmark::RegisterBenchmark("BM_PrismBuild", BM_PrismBuild)->Arg(1000)->Arg(1000000)->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
