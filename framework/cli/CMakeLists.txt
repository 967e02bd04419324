add_executable(reachgrasp_cli main.cpp)
set_target_properties(reachgrasp_cli PROPERTIES OUTPUT_NAME reachgrasp
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(reachgrasp_cli PRIVATE reachgrasp_app Boost::program_options)
target_compile_options(reachgrasp_cli PRIVATE -Wall -Wextra -Wpedantic)
target_compile_definitions(reachgrasp_cli PRIVATE REACHGRASP_VERSION_STRING="${PROJECT_VERSION}")
install(TARGETS reachgrasp_cli RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
