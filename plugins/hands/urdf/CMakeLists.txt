find_package(urdfdom QUIET)
find_package(console_bridge QUIET)
find_package(fcl QUIET)
if(NOT urdfdom_FOUND OR NOT console_bridge_FOUND OR NOT TARGET reachgrasp_mesh_io OR NOT fcl_FOUND)
  message(STATUS "hands/urdf: urdfdom, console_bridge, assimp or fcl not found (liburdfdom-dev, libassimp-dev, "
                 "libfcl-dev): the plugin is not built")
  return()
endif()
# Collision meshes are read by reachgrasp_mesh_io (assimp) and taken as their convex hulls
# (reachgrasp_qhull), with FCL's distances (fcl_convex.hpp): all loaded only with this plugin.
reachgrasp_add_plugin(hand urdf SOURCES urdf_hand.cpp urdf_model.cpp fcl_convex.cpp
                      LIBRARIES urdfdom::urdfdom_model console_bridge::console_bridge reachgrasp::reachgrasp_mesh_io
                                fcl reachgrasp::reachgrasp_qhull)
