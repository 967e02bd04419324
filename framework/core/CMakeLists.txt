# libreachgrasp: the core every plugin links (no files, no database, no plugin loading).
file(GLOB REACHGRASP_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(reachgrasp SHARED ${REACHGRASP_CORE_SOURCES})
reachgrasp_framework_library(reachgrasp)
# Public: the headers use Eigen, Boost.Program_options (plugin options) and Boost.DLL's
# alias macro (plugin_export.hpp).
target_link_libraries(reachgrasp PUBLIC Eigen3::Eigen Boost::program_options)
# Private: GLPK's simplex for force synthesis (grip.cpp); the lp FC test plugin uses it too.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
target_include_directories(reachgrasp PRIVATE "${GLPK_INCLUDE_DIR}")
target_link_libraries(reachgrasp PRIVATE "${GLPK_LIBRARY}")
target_compile_features(reachgrasp PUBLIC cxx_std_20)
target_compile_definitions(reachgrasp PUBLIC BOOST_DLL_USE_STD_FS)
