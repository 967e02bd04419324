# libreachgrasp_spatial: a 3-D object's grasp problem (spatial_problem.hpp: R^6 wrenches,
# ε and ICRS by qhull's 6-D hull) and its solid: the mesh itself (mesh_solid.hpp: CGAL's
# AABB tree, FCL's hierarchy and a distance grid of its own) or its convex hull with
# FCL's distances (fcl_convex.hpp), which a URDF hand's mesh links use too.
find_package(fcl 0.7 REQUIRED)
# CGAL (libcgal-dev) is header-only; its AABB tree needs Boost's headers alone.
find_path(CGAL_INCLUDE_DIR CGAL/AABB_tree.h REQUIRED)
add_library(reachgrasp_spatial SHARED src/fcl_convex.cpp src/spatial_problem.cpp src/mesh_solid.cpp
  src/distance_grid.cpp)
target_include_directories(reachgrasp_spatial SYSTEM PRIVATE "${CGAL_INCLUDE_DIR}")
reachgrasp_framework_library(reachgrasp_spatial)
target_link_libraries(reachgrasp_spatial PUBLIC reachgrasp reachgrasp_qhull PRIVATE fcl)
