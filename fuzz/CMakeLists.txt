# libFuzzer targets (fuzz/README.md), built only with -DREACHGRASP_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DREACHGRASP_FUZZ=ON \
#         -DREACHGRASP_SANITIZE=ON -DREACHGRASP_BUILD_TESTS=OFF -DREACHGRASP_BUILD_BENCHMARKS=OFF
# scripts/fuzz.sh configures, builds and runs them. The framework and the plugins are
# built as usual (with ASan+UBSan when REACHGRASP_SANITIZE=ON); only the targets link
# libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "REACHGRASP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

# Every plugin target of plugins/, so that the targets can load them.
function(reachgrasp_collect_targets dir out)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    reachgrasp_collect_targets("${sub}" sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
reachgrasp_collect_targets("${PROJECT_SOURCE_DIR}/plugins" REACHGRASP_PLUGIN_TARGETS)

foreach(target fuzz_experiment fuzz_object_file fuzz_contacts_and_set)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE reachgrasp_app)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -Wall -Wextra)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${target} PRIVATE
    REACHGRASP_PLUGIN_OUTPUT_DIR="${REACHGRASP_PLUGIN_OUTPUT_DIR}"
    REACHGRASP_FUZZ_EXPERIMENT="${PROJECT_SOURCE_DIR}/experiments/paper/ex1a_rectangle_open6.1.ini")
  add_dependencies(${target} ${REACHGRASP_PLUGIN_TARGETS})
endforeach()

# Coverage feedback from the code under test: without it libFuzzer sees only the edges
# of the targets themselves (and of inlined header code) and mutates nearly blind. The
# framework and every plugin get the coverage instrumentation (no libFuzzer main).
option(REACHGRASP_FUZZ_INSTRUMENT_LIBRARY "Coverage-instrument the framework and plugins for libFuzzer" ON)
if(REACHGRASP_FUZZ_INSTRUMENT_LIBRARY)
  foreach(target reachgrasp reachgrasp_app ${REACHGRASP_PLUGIN_TARGETS})
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
endif()
