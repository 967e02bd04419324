find_package(urdfdom QUIET)
find_package(console_bridge QUIET)
find_package(assimp QUIET)
if(NOT urdfdom_FOUND OR NOT console_bridge_FOUND OR NOT assimp_FOUND)
  message(STATUS "hands/urdf: urdfdom, console_bridge or assimp not found (liburdfdom-dev, libassimp-dev): "
                 "the plugin is not built")
  return()
endif()
reachgrasp_add_plugin(hand urdf SOURCES urdf_hand.cpp urdf_model.cpp
                      LIBRARIES urdfdom::urdfdom_model console_bridge::console_bridge assimp::assimp)
