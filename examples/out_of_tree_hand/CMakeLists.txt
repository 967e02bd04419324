# An out-of-tree hand plugin: a standalone project that builds against an INSTALLED
# reachgrasp (find_package), not against the source tree.
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/reachgrasp/is/installed
#   cmake --build build -j2
#   /where/reachgrasp/is/installed/bin/reachgrasp run rectangle_parallel_jaw.ini \
#       --plugin-path build/plugins --out result
cmake_minimum_required(VERSION 3.22)
project(reachgrasp_parallel_jaw LANGUAGES CXX
        DESCRIPTION "Example out-of-tree reachgrasp hand plugin: a parallel-jaw gripper")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Provides the imported target reachgrasp::reachgrasp and reachgrasp_add_plugin().
find_package(reachgrasp REQUIRED)

# reachgrasp_add_plugin() only sets an output directory when REACHGRASP_PLUGIN_OUTPUT_DIR
# is defined (the in-tree build does that). Here the library goes to a known place,
# <build>/plugins/libreachgrasp_hand_parallel_jaw.so, to pass to --plugin-path.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/plugins")

reachgrasp_add_plugin(hand parallel_jaw SOURCES parallel_jaw.cpp)
target_compile_options(reachgrasp_hand_parallel_jaw PRIVATE -Wall -Wextra -Wpedantic)
