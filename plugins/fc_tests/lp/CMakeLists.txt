find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
reachgrasp_add_plugin(fc_test lp SOURCES lp_test.cpp LIBRARIES "${GLPK_LIBRARY}")
target_include_directories(reachgrasp_fc_test_lp PRIVATE "${GLPK_INCLUDE_DIR}")
