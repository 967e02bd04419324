# The Python package reachgrasp (README, "Python"): reachgrasp/*.py around the
# extension reachgrasp._reachgrasp (module.cpp, pybind11), built into
# <build>/python/reachgrasp and installed into <prefix>/${REACHGRASP_PYTHON_INSTALL_DIR}/reachgrasp.
# Built when Python's headers, pybind11 (Debian pybind11-dev) and, for the interpreter
# found, NumPy (python3-numpy) are there; skipped with a configure message otherwise.
# CMake takes the first python3 it finds; -DPython3_EXECUTABLE=/usr/bin/python3 chooses.
if(REACHGRASP_SANITIZE)
  # The interpreter is not built with ASan, whose runtime must be loaded first.
  message(STATUS "Python module: not built (REACHGRASP_SANITIZE: python3 does not load the ASan runtime)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "Python module: not built (no Python 3 interpreter with its headers: Debian python3-dev)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: not built (pybind11 not found: Debian pybind11-dev)")
  return()
endif()
execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import numpy" RESULT_VARIABLE numpy_missing
                OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(STATUS "Python module: not built (${Python3_EXECUTABLE} cannot import numpy: Debian python3-numpy, "
                 "or -DPython3_EXECUTABLE=... for another interpreter)")
  return()
endif()

set(package_dir "${PROJECT_BINARY_DIR}/python/reachgrasp")
# NO_EXTRAS: no link-time optimisation (a minute of the build on one core) and no strip.
pybind11_add_module(reachgrasp_python MODULE NO_EXTRAS module.cpp)
target_link_libraries(reachgrasp_python PRIVATE reachgrasp_app)
target_compile_options(reachgrasp_python PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(reachgrasp_python PRIVATE REACHGRASP_VERSION_STRING="${PROJECT_VERSION}")
# Installed, the extension finds the framework's libraries by its RPATH, and the
# framework finds its plugins beside itself (PluginLoader::embedded_search_path).
cmake_path(ABSOLUTE_PATH REACHGRASP_PYTHON_INSTALL_DIR BASE_DIRECTORY "${CMAKE_INSTALL_PREFIX}"
           OUTPUT_VARIABLE python_install_dir)
file(RELATIVE_PATH libdir_from_package "${python_install_dir}/reachgrasp" "${CMAKE_INSTALL_FULL_LIBDIR}")
set_target_properties(reachgrasp_python PROPERTIES
  OUTPUT_NAME _reachgrasp
  CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${package_dir}"
  INSTALL_RPATH "$ORIGIN/${libdir_from_package}"
  # The interpreter of the tests (tests/CMakeLists.txt).
  REACHGRASP_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}")

# The package's Python files beside the extension, copied at build time.
file(GLOB package_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/reachgrasp/*.py")
set(package_copies "")
foreach(source IN LISTS package_sources)
  get_filename_component(name "${source}" NAME)
  add_custom_command(OUTPUT "${package_dir}/${name}" DEPENDS "${source}"
                     COMMAND "${CMAKE_COMMAND}" -E copy "${source}" "${package_dir}/${name}")
  list(APPEND package_copies "${package_dir}/${name}")
endforeach()
add_custom_target(reachgrasp_python_package ALL DEPENDS ${package_copies})
add_dependencies(reachgrasp_python reachgrasp_python_package)

install(TARGETS reachgrasp_python LIBRARY DESTINATION "${REACHGRASP_PYTHON_INSTALL_DIR}/reachgrasp")
install(FILES ${package_sources} DESTINATION "${REACHGRASP_PYTHON_INSTALL_DIR}/reachgrasp")
message(STATUS "Python module: built for ${Python3_EXECUTABLE} (${Python3_VERSION}) into ${package_dir}, "
               "installed into ${python_install_dir}/reachgrasp")
