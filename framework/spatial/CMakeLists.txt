# libreachgrasp_spatial: a 3-D object's grasp problem (spatial_problem.hpp: R^6 wrenches,
# ε and ICRS by qhull's 6-D hull) and its solid, the mesh's convex hull with FCL's
# distances (fcl_convex.hpp), which a URDF hand's mesh links use too.
find_package(fcl 0.7 REQUIRED)
add_library(reachgrasp_spatial SHARED src/fcl_convex.cpp src/spatial_problem.cpp)
reachgrasp_framework_library(reachgrasp_spatial)
target_link_libraries(reachgrasp_spatial PUBLIC reachgrasp reachgrasp_qhull PRIVATE fcl)
