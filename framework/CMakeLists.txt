# The framework's libraries (README, "Architecture"):
#   core/   libreachgrasp: geometry, wrenches, FC, ICR, search, the plugin interfaces;
#           what every plugin links.
#   qhull/  libreachgrasp_qhull: qhull's hull of any dimension (the `qhull` FC plugin,
#           the ICR on 3-D surfaces, tests); apart, so that a planar run need not load qhull.
#   mesh_io/ libreachgrasp_mesh_io: mesh files (assimp).
#   spatial/ libreachgrasp_spatial: 3-D objects' grasp problem and solid (qhull, FCL).
#   app/    libreachgrasp_app: experiment files, the plugin loader, result.json, figures,
#           the bench and its database; what the command links. Its libreachgrasp_sqlite
#           (the database's connection) is loaded only by the commands that open one.
#   cli/    the reachgrasp command.
#   python/ the Python package reachgrasp (pybind11) over the app.
function(reachgrasp_framework_library target)
  add_library(reachgrasp::${target} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  # Installed, each finds the others beside it (the app needs reachgrasp_qhull).
  set_target_properties(${target} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
    INSTALL_RPATH "$ORIGIN")
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  install(TARGETS ${target} EXPORT reachgraspTargets LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
  install(DIRECTORY include/reachgrasp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(qhull)
add_subdirectory(mesh_io)
add_subdirectory(spatial)
add_subdirectory(app)
add_subdirectory(cli)
if(REACHGRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
