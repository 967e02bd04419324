// Reading a polygon file, whose self-intersection check is a sweep (O(V log V), issue 11):
// a zigzag whose edges all overlap in x, the worst case of the quadratic check it replaced.
// Google Benchmark fits the complexity over V = 2^10 .. 2^18.
#include <filesystem>
#include <fstream>
#include <string>

#include <benchmark/benchmark.h>
#include <unistd.h>

#include "reachgrasp/object_spec.hpp"

namespace {

void BM_ReadZigzagPolygon(benchmark::State& state) {
  const auto vertices = static_cast<long>(state.range(0));
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("reachgrasp_zigzag_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(file);
    for (long i = 0; i + 2 < vertices; ++i) out << (i % 2 ? 1000 : 0) << " " << i << "\n";
    out << -1000 << " " << vertices - 3 << "\n" << -1000 << " " << 0 << "\n";
  }
  reachgrasp::ObjectSpec spec;
  spec.shape = "polygon";
  spec.file = file;
  spec.points = 200;
  spec.given_keys = {"shape", "file", "points"};
  for (auto _ : state) benchmark::DoNotOptimize(reachgrasp::make_object(spec));
  state.SetComplexityN(vertices);
  std::filesystem::remove(file);
}
BENCHMARK(BM_ReadZigzagPolygon)->RangeMultiplier(4)->Range(1 << 10, 1 << 18)->Complexity()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
