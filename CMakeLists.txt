cmake_minimum_required(VERSION 3.22)
project(reachgrasp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Force-closure grasps reachable by a given hand")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REACHGRASP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(REACHGRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(REACHGRASP_SANITIZE "Build with ASan+UBSan" OFF)
option(REACHGRASP_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
option(REACHGRASP_BUILD_PYTHON "Build the Python module where Python's headers, pybind11 and NumPy are found" ON)
# Debian's python3 looks in /usr/lib/python3/dist-packages; another prefix's goes on PYTHONPATH.
set(REACHGRASP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package reachgrasp is installed, relative to the prefix (or absolute)")
if(REACHGRASP_SANITIZE)
  # Every target: framework, plugins, command, tests (scripts/sanitize.sh).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)

# Every build tree and every install tree has the same shape, so the command finds
# its plugins relative to its own location: <prefix>/bin/reachgrasp and
# <prefix>/<libdir>/reachgrasp/plugins/*.so; the Python module, relative to the
# framework's library in <prefix>/<libdir>.
set(REACHGRASP_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/reachgrasp/plugins")
file(RELATIVE_PATH REACHGRASP_PLUGIN_DIR_FROM_BIN
     "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${REACHGRASP_PLUGIN_INSTALL_DIR}")
file(RELATIVE_PATH REACHGRASP_PLUGIN_DIR_FROM_LIB
     "/prefix/${CMAKE_INSTALL_LIBDIR}" "/prefix/${REACHGRASP_PLUGIN_INSTALL_DIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(REACHGRASP_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${REACHGRASP_PLUGIN_INSTALL_DIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem)
find_package(Qhull REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ReachgraspPlugin)

add_subdirectory(framework)
add_subdirectory(plugins)

if(REACHGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(REACHGRASP_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(REACHGRASP_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- install: headers, library, plugins, CMake package ----------------------
# The experiments (the paper's and the others), the example plugin and the hands' URDF
# descriptions they include, as in the source tree: share/reachgrasp/{experiments,
# examples,hands}, so that an experiment's relative paths (../../hands/...) hold.
install(DIRECTORY experiments examples hands DESTINATION "${CMAKE_INSTALL_DATADIR}/reachgrasp")
include(CMakePackageConfigHelpers)
install(EXPORT reachgraspTargets NAMESPACE reachgrasp::
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/reachgrasp")
configure_package_config_file(cmake/reachgraspConfig.cmake.in
  "${PROJECT_BINARY_DIR}/reachgraspConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/reachgrasp")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/reachgraspConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/reachgraspConfig.cmake"
              "${PROJECT_BINARY_DIR}/reachgraspConfigVersion.cmake"
              cmake/ReachgraspPlugin.cmake
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/reachgrasp")
