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
target_link_libraries(framework_tests PRIVATE reachgrasp GTest::gtest_main)
target_compile_definitions(framework_tests PRIVATE ${REACHGRASP_TEST_DEFINITIONS})
gtest_discover_tests(framework_tests DISCOVERY_TIMEOUT 60)
