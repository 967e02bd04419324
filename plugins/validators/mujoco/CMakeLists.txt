# The MuJoCo hold check, where Debian's libmujoco-dev (2.2.2) is installed.
find_package(mujoco QUIET)
if(NOT mujoco_FOUND)
  message(STATUS "plugins/validators/mujoco: MuJoCo not found (libmujoco-dev): not built")
  return()
endif()
# libmujoco needs libqhull_r. Loaded first, libqhull_r's own qh_fprintf would then serve
# the qhull C++ API of reachgrasp_qhull too, and it cannot write to libqhullcpp's
# qh_FILEstderr ((FILE *) 1): a crash on qhull's first message (found by
# fuzz_contacts_and_set). libqhullcpp ahead of libmujoco keeps its qh_fprintf first, as in
# a process that loads reachgrasp_qhull before this plugin.
reachgrasp_add_plugin(validator mujoco SOURCES mujoco_validator.cpp mjcf.cpp
                      LIBRARIES -Wl,--no-as-needed Qhull::qhullcpp -Wl,--as-needed mujoco::mujoco)
