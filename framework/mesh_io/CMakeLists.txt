# libreachgrasp_mesh_io: triangle meshes from files (mesh_file.hpp), with assimp, loaded
# only by what reads meshes.
find_package(assimp QUIET)
if(NOT assimp_FOUND)
  message(STATUS "framework/mesh_io: assimp not found (libassimp-dev): mesh files cannot be read")
  return()
endif()
add_library(reachgrasp_mesh_io SHARED src/mesh_file.cpp src/obj_file.cpp src/decimate.cpp)
reachgrasp_framework_library(reachgrasp_mesh_io)
target_link_libraries(reachgrasp_mesh_io PUBLIC reachgrasp PRIVATE assimp::assimp)
# Decimation by CGAL's Surface_mesh_simplification (libcgal-dev, header-only).
find_path(CGAL_INCLUDE_DIR CGAL/Surface_mesh_simplification/edge_collapse.h REQUIRED)
target_include_directories(reachgrasp_mesh_io SYSTEM PRIVATE "${CGAL_INCLUDE_DIR}")
