# reachgrasp_add_plugin(<kind> <name> SOURCES <files...> [LIBRARIES <libs...>])
#
# Builds one plugin: a MODULE library named reachgrasp_<kind>_<name>, with hidden
# symbols (only the descriptor and the factory are exported), linked to the framework
# only. <kind> is one of hand, fc_test, sampler, ik, validator. The loader finds a plugin by this
# file name, so the name in an experiment file is <name>.
function(reachgrasp_add_plugin kind name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target reachgrasp_${kind}_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  if(TARGET reachgrasp::reachgrasp)
    target_link_libraries(${target} PRIVATE reachgrasp::reachgrasp ${ARG_LIBRARIES})
  else()
    target_link_libraries(${target} PRIVATE reachgrasp ${ARG_LIBRARIES})
  endif()
  # The framework headers are C++20; a project that does not set CMAKE_CXX_STANDARD
  # would otherwise compile them with its compiler's default (C++17 for GCC 11/12).
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED REACHGRASP_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${REACHGRASP_PLUGIN_OUTPUT_DIR}")
  endif()
  if(DEFINED REACHGRASP_PLUGIN_INSTALL_DIR)
    # In-tree plugins are installed in <libdir>/reachgrasp/plugins, beside libreachgrasp
    # and reachgrasp_qhull two levels up.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    # An in-tree plugin links the core alone (README, "Architecture"): a symbol of the
    # application library, left for the command to provide at load, fails the link.
    # (Sanitizer runtimes are provided by the executable, so not under them.)
    if(NOT REACHGRASP_SANITIZE AND NOT REACHGRASP_FUZZ)
      target_link_options(${target} PRIVATE -Wl,--no-undefined)
    endif()
    install(TARGETS ${target} LIBRARY DESTINATION "${REACHGRASP_PLUGIN_INSTALL_DIR}")
  endif()
endfunction()
