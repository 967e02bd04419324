# libreachgrasp_qhull: ConvexHull (convex_hull.hpp), qhull's reentrant C++ API.
add_library(reachgrasp_qhull SHARED src/convex_hull.cpp src/qhull_quality.cpp src/spatial_icr.cpp)
reachgrasp_framework_library(reachgrasp_qhull)
target_link_libraries(reachgrasp_qhull PUBLIC reachgrasp PRIVATE Qhull::qhullcpp Qhull::qhull_r)
# qhull 8.0's C++ headers (QhullSet<T>(...) constructors) are not valid C++20; the one
# file that includes them is compiled as C++17.
set_source_files_properties(src/convex_hull.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
