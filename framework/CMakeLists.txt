# The framework library: everything but the plugins and the command.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE REACHGRASP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT REACHGRASP_GIT_COMMIT)
  set(REACHGRASP_GIT_COMMIT "unknown")
endif()

file(GLOB REACHGRASP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
# qhull's hull of any dimension is its own library (below): the core, which every run
# loads, does not load qhull.
set(REACHGRASP_QHULL_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/src/convex_hull.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/src/qhull_quality.cpp")
list(REMOVE_ITEM REACHGRASP_SOURCES ${REACHGRASP_QHULL_SOURCES})
add_library(reachgrasp SHARED ${REACHGRASP_SOURCES})
add_library(reachgrasp::reachgrasp ALIAS reachgrasp)
target_include_directories(reachgrasp PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
# Public: the headers use Eigen and forward-declare Boost.Program_options types that
# plugins fill in; everything else (qhull, Boost.DLL, JSON) stays private.
target_link_libraries(reachgrasp
  PUBLIC Eigen3::Eigen Boost::program_options
  PRIVATE Boost::filesystem nlohmann_json::nlohmann_json SQLite::SQLite3
          Threads::Threads ${CMAKE_DL_LIBS})
target_compile_features(reachgrasp PUBLIC cxx_std_20)
target_compile_definitions(reachgrasp
  PUBLIC BOOST_DLL_USE_STD_FS
  PRIVATE REACHGRASP_VERSION="${PROJECT_VERSION}"
          REACHGRASP_GIT_COMMIT="${REACHGRASP_GIT_COMMIT}"
          REACHGRASP_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
          REACHGRASP_PLUGIN_DIR_FROM_BIN="${REACHGRASP_PLUGIN_DIR_FROM_BIN}")
set_target_properties(reachgrasp PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_options(reachgrasp PRIVATE -Wall -Wextra -Wpedantic)

# ConvexHull (convex_hull.hpp): qhull's reentrant C++ API, for the `qhull` FC plugin and
# the tests.
add_library(reachgrasp_qhull SHARED ${REACHGRASP_QHULL_SOURCES})
add_library(reachgrasp::reachgrasp_qhull ALIAS reachgrasp_qhull)
target_link_libraries(reachgrasp_qhull PUBLIC reachgrasp PRIVATE Qhull::qhullcpp Qhull::qhull_r)
set_target_properties(reachgrasp_qhull PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_options(reachgrasp_qhull PRIVATE -Wall -Wextra -Wpedantic)

install(TARGETS reachgrasp reachgrasp_qhull EXPORT reachgraspTargets
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY include/reachgrasp DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

add_subdirectory(cli)

# qhull 8.0's C++ headers (QhullSet<T>(...) constructors) are not valid C++20; the one
# file that includes them is compiled as C++17.
set_source_files_properties(src/convex_hull.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
