find_package(urdfdom QUIET)
find_package(console_bridge QUIET)
if(NOT urdfdom_FOUND OR NOT console_bridge_FOUND OR NOT TARGET reachgrasp_mesh_io OR NOT TARGET reachgrasp_spatial)
  message(STATUS "hands/urdf: urdfdom, console_bridge, assimp or fcl not found (liburdfdom-dev, libassimp-dev, "
                 "libfcl-dev): the plugin is not built")
  return()
endif()
# Collision meshes are read by reachgrasp_mesh_io (assimp) and taken as their convex hulls,
# with FCL's distances (reachgrasp_spatial's fcl_convex.hpp).
reachgrasp_add_plugin(hand urdf SOURCES urdf_hand.cpp urdf_model.cpp
                      LIBRARIES urdfdom::urdfdom_model console_bridge::console_bridge reachgrasp::reachgrasp_mesh_io
                                reachgrasp::reachgrasp_spatial)
