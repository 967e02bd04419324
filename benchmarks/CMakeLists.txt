find_package(benchmark REQUIRED)
# One full search per paper example (the search alone: experiment loading and output
# are outside the timed loop). Run: build/bin/search_benchmark
add_executable(search_benchmark search_benchmark.cpp)
target_link_libraries(search_benchmark PRIVATE reachgrasp benchmark::benchmark)
target_compile_definitions(search_benchmark PRIVATE
  REACHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REACHGRASP_PLUGIN_DIR="${REACHGRASP_PLUGIN_OUTPUT_DIR}")
