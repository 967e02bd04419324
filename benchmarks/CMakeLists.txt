find_package(benchmark REQUIRED)
# Google Benchmark programs, built with everything, run by hand:
#   build/bin/fc_benchmark       one FC call per FC plugin, 2- and 4-finger planar grasps
#   build/bin/icrs_benchmark     one ICRS for 200 and 1000 points; 4 fingers on a 2452-vertex sphere mesh
#   build/bin/ik_benchmark       one IK solve per solver and hand
#   build/bin/search_benchmark   one full search per paper example (the search alone)
#   build/bin/prism_benchmark    point, segment and box distances to a planar object's solid, ours vs FCL
#   build/bin/reach_cost_benchmark  the SAH reachability cost as the walk evaluates it (ex3; a YCB scan
#                                and a cylinder of its size), and a 126k-vertex scan's mesh solid
#   build/bin/object_benchmark   reading a polygon file of 2^10 .. 2^18 vertices (the simplicity sweep)
foreach(bench fc_benchmark icrs_benchmark ik_benchmark search_benchmark prism_benchmark reach_cost_benchmark
              object_benchmark)
  add_executable(${bench} ${bench}.cpp)
  target_link_libraries(${bench} PRIVATE reachgrasp_app benchmark::benchmark)
  target_compile_definitions(${bench} PRIVATE
    REACHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REACHGRASP_PLUGIN_DIR="${REACHGRASP_PLUGIN_OUTPUT_DIR}")
endforeach()
target_link_libraries(icrs_benchmark PRIVATE reachgrasp_qhull)  # the spatial ICRS
target_link_libraries(reach_cost_benchmark PRIVATE reachgrasp_spatial reachgrasp_mesh_io)  # the mesh solid
# FCL (Debian libfcl-dev) is prism_benchmark's reference, as in the tests; the library never links it.
find_package(fcl 0.7 REQUIRED)
target_link_libraries(prism_benchmark PRIVATE fcl)
target_compile_options(prism_benchmark PRIVATE -Wall -Wextra -Wpedantic)
