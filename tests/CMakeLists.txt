find_package(GTest REQUIRED)
include(GoogleTest)

set(REACHGRASP_TEST_DEFINITIONS
  REACHGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REACHGRASP_BINARY_DIR="${PROJECT_BINARY_DIR}"
  REACHGRASP_PLUGIN_DIR="${REACHGRASP_PLUGIN_OUTPUT_DIR}"
  REACHGRASP_COMMAND="$<TARGET_FILE:reachgrasp_cli>")

# Framework unit tests: tests/framework/*_test.cpp, one binary.
file(GLOB FRAMEWORK_TEST_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/framework/*_test.cpp")
add_executable(framework_tests ${FRAMEWORK_TEST_SOURCES})
target_link_libraries(framework_tests PRIVATE reachgrasp_app reachgrasp_spatial GTest::gtest_main)
# FCL (Debian libfcl-dev, with libccd and octomap) is the reference of the prism and
# shape-distance tests only; the library never uses it.
find_package(fcl 0.7 REQUIRED)
target_link_libraries(framework_tests PRIVATE fcl)
target_compile_definitions(framework_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
gtest_discover_tests(framework_tests DISCOVERY_TIMEOUT 60)

# Conformance suites: one per plugin kind, parameterised over plugin names (TEST_P).
file(GLOB CONFORMANCE_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/conformance/*_test.cpp")
if(CONFORMANCE_TEST_SOURCES)
  add_executable(conformance_tests ${CONFORMANCE_TEST_SOURCES})
  target_include_directories(conformance_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/framework")
  target_link_libraries(conformance_tests PRIVATE reachgrasp_app GTest::gtest_main)
  target_compile_definitions(conformance_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
  gtest_discover_tests(conformance_tests DISCOVERY_TIMEOUT 60)
endif()

# Test-only plugin libraries (never installed): two the loader must refuse, a hand whose
# Jacobian has the wrong size, and an IK solver that never converges.
foreach(test_plugin hand_bad_abi hand_no_factory hand_wrong_jacobian ik_stalling)
  add_library(reachgrasp_${test_plugin} MODULE plugins/${test_plugin}.cpp)
  target_link_libraries(reachgrasp_${test_plugin} PRIVATE reachgrasp)
  set_target_properties(reachgrasp_${test_plugin} PROPERTIES
    PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/test_plugins"
    CXX_VISIBILITY_PRESET hidden)
endforeach()

# End-to-end tests: the command as a user runs it.
file(GLOB E2E_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_test.cpp")
add_executable(e2e_tests ${E2E_TEST_SOURCES})
target_include_directories(e2e_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/framework")
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)  # the viewer test decodes the browser's screenshot
target_link_libraries(e2e_tests PRIVATE reachgrasp_app nlohmann_json::nlohmann_json SQLite::SQLite3 ZLIB::ZLIB GTest::gtest_main)
target_compile_definitions(e2e_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS}
  REACHGRASP_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/test_plugins")
add_dependencies(e2e_tests reachgrasp_cli reachgrasp_hand_bad_abi reachgrasp_hand_no_factory reachgrasp_ik_stalling)
gtest_discover_tests(e2e_tests DISCOVERY_TIMEOUT 60)

# An out-of-tree hand plugin builds against the INSTALLED package and runs an experiment.
add_test(NAME out_of_tree_plugin
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh" "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}")
# RESOURCE_LOCK: installs of the build tree write its install_manifest.txt.
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 600 RESOURCE_LOCK build_tree_install)

# The Python package (framework/python) with pytest (Debian python3-pytest), by the
# interpreter it is built for: a CTest test per file of tests/python, which compare it
# with the command of this build.
if(TARGET reachgrasp_python)
  get_target_property(python reachgrasp_python REACHGRASP_PYTHON_EXECUTABLE)
  execute_process(COMMAND "${python}" -c "import pytest" RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing)
    message(STATUS "tests/python: ${python} cannot import pytest (Debian python3-pytest): not run")
  else()
    file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py")
    foreach(test IN LISTS python_tests)
      get_filename_component(name "${test}" NAME_WE)
      # No cache or bytecode written into the source tree.
      add_test(NAME python_${name} COMMAND "${python}" -m pytest -q -p no:cacheprovider "${test}")
      set_tests_properties(python_${name} PROPERTIES TIMEOUT 600 ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;REACHGRASP_COMMAND=$<TARGET_FILE:reachgrasp_cli>;REACHGRASP_CMAKE=${CMAKE_COMMAND}")
    endforeach()
    set_tests_properties(python_test_install PROPERTIES RESOURCE_LOCK build_tree_install)
  endif()
endif()

# Hostile input (issue 11): crashes, hangs, wrong statuses and stray files, judged from
# outside the real command; prints "misbehaved M of N".
add_test(NAME hostile_inputs
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/hostile/hostile.sh" "$<TARGET_FILE:reachgrasp_cli>" "${PROJECT_SOURCE_DIR}")
set_tests_properties(hostile_inputs PROPERTIES TIMEOUT 900)


# The mujoco validator on found grasps and its controls (libmujoco-dev).
if(TARGET reachgrasp_validator_mujoco AND TARGET reachgrasp_hand_urdf)
  add_executable(validator_tests validator/mujoco_validator_test.cpp)
  target_include_directories(validator_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/e2e")
  target_link_libraries(validator_tests PRIVATE reachgrasp_app nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(validator_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
  add_dependencies(validator_tests reachgrasp_cli reachgrasp_hand_urdf reachgrasp_validator_mujoco)
  gtest_discover_tests(validator_tests DISCOVERY_TIMEOUT 60)
endif()

# The URDF hands against geometry of the test's own: KDL (kdl_parser: Debian
# libkdl-parser-dev) for their kinematics, urdfdom for their collision elements.
find_library(KDL_PARSER_LIBRARY kdl_parser)
find_library(OROCOS_KDL_LIBRARY orocos-kdl)
find_package(urdfdom QUIET)
if(KDL_PARSER_LIBRARY AND OROCOS_KDL_LIBRARY AND urdfdom_FOUND AND TARGET reachgrasp_hand_urdf)
  add_executable(urdf_tests urdf/urdf_hands_test.cpp)
  target_include_directories(urdf_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/framework" "${CMAKE_CURRENT_SOURCE_DIR}/e2e"
                             /usr/include/eigen3)
  target_link_libraries(urdf_tests PRIVATE reachgrasp_app nlohmann_json::nlohmann_json urdfdom::urdfdom_model
                        ${KDL_PARSER_LIBRARY} ${OROCOS_KDL_LIBRARY} GTest::gtest_main)
  target_compile_definitions(urdf_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
  add_dependencies(urdf_tests reachgrasp_cli reachgrasp_hand_urdf)
  gtest_discover_tests(urdf_tests DISCOVERY_TIMEOUT 60)
else()
  message(STATUS "tests/urdf: kdl_parser, orocos-kdl or urdfdom not found (libkdl-parser-dev): not built")
endif()

# Mesh files (reachgrasp_mesh_io, assimp).
if(TARGET reachgrasp_mesh_io)
  add_executable(mesh_io_tests mesh_io/mesh_file_test.cpp)
  target_include_directories(mesh_io_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/framework")
  target_link_libraries(mesh_io_tests PRIVATE reachgrasp_mesh_io GTest::gtest_main)
  gtest_discover_tests(mesh_io_tests DISCOVERY_TIMEOUT 60)
endif()

# The mesh itself as the solid (reachgrasp_spatial's MeshSolid), on the project's meshes.
if(TARGET reachgrasp_spatial AND TARGET reachgrasp_mesh_io)
  add_executable(spatial_tests spatial/mesh_solid_test.cpp)
  target_link_libraries(spatial_tests PRIVATE reachgrasp_spatial reachgrasp_mesh_io GTest::gtest_main)
  target_compile_definitions(spatial_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
  gtest_discover_tests(spatial_tests DISCOVERY_TIMEOUT 60)
endif()

# hands/urdf's convex mesh bodies (FCL) against the core's exact box distances.
if(TARGET reachgrasp_spatial)
  add_executable(fcl_convex_tests urdf/fcl_convex_test.cpp)
  target_link_libraries(fcl_convex_tests PRIVATE reachgrasp_spatial GTest::gtest_main)
  gtest_discover_tests(fcl_convex_tests DISCOVERY_TIMEOUT 60)
endif()
