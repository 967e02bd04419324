# The MuJoCo hold check, where Debian's libmujoco-dev (2.2.2) is installed.
find_package(mujoco QUIET)
if(NOT mujoco_FOUND)
  message(STATUS "plugins/validators/mujoco: MuJoCo not found (libmujoco-dev): not built")
  return()
endif()
reachgrasp_add_plugin(validator mujoco SOURCES mujoco_validator.cpp mjcf.cpp LIBRARIES mujoco::mujoco)
