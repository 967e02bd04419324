# libreachgrasp_app: the application around the core (experiment files, plugin loading,
# outputs, the bench and its database).
find_package(SQLite3 REQUIRED)

# libreachgrasp_sqlite: the bench database's connection (bench_database.hpp), loaded by
# the app from beside itself when a command opens a database.
add_library(reachgrasp_sqlite SHARED sqlite/sqlite_connection.cpp)
set_target_properties(reachgrasp_sqlite PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  INSTALL_RPATH "$ORIGIN")
target_include_directories(reachgrasp_sqlite PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(reachgrasp_sqlite PRIVATE reachgrasp SQLite::SQLite3)
target_compile_options(reachgrasp_sqlite PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS reachgrasp_sqlite LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")

find_package(Threads REQUIRED)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE REACHGRASP_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT REACHGRASP_GIT_COMMIT)
  set(REACHGRASP_GIT_COMMIT "unknown")
endif()

file(GLOB REACHGRASP_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(reachgrasp_app SHARED ${REACHGRASP_APP_SOURCES})
reachgrasp_framework_library(reachgrasp_app)
target_link_libraries(reachgrasp_app
  PUBLIC reachgrasp
  PRIVATE Boost::filesystem nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(reachgrasp_app
  PRIVATE REACHGRASP_VERSION="${PROJECT_VERSION}"
          REACHGRASP_GIT_COMMIT="${REACHGRASP_GIT_COMMIT}"
          REACHGRASP_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
          REACHGRASP_PLUGIN_DIR_FROM_BIN="${REACHGRASP_PLUGIN_DIR_FROM_BIN}"
          REACHGRASP_PLUGIN_DIR_FROM_LIB="${REACHGRASP_PLUGIN_DIR_FROM_LIB}")
# A 3-D object's problem is reachgrasp_spatial's (qhull, FCL), a mesh file is read by
# reachgrasp_mesh_io (assimp): both loaded at run time from beside this library when an
# experiment needs them (linked, they cost milliseconds of every process start).
add_dependencies(reachgrasp_app reachgrasp_spatial reachgrasp_sqlite)
target_include_directories(reachgrasp_app PRIVATE "${PROJECT_SOURCE_DIR}/framework/spatial/include"
                                                  "${PROJECT_SOURCE_DIR}/framework/qhull/include")
target_compile_definitions(reachgrasp_app PRIVATE
  REACHGRASP_SPATIAL_FILE="$<TARGET_SONAME_FILE_NAME:reachgrasp_spatial>"
  REACHGRASP_SQLITE_FILE="$<TARGET_SONAME_FILE_NAME:reachgrasp_sqlite>")
if(TARGET reachgrasp_mesh_io)
  add_dependencies(reachgrasp_app reachgrasp_mesh_io)
  target_include_directories(reachgrasp_app PRIVATE "${PROJECT_SOURCE_DIR}/framework/mesh_io/include")
  target_compile_definitions(reachgrasp_app PRIVATE
    REACHGRASP_MESH_IO_FILE="$<TARGET_SONAME_FILE_NAME:reachgrasp_mesh_io>")
endif()
