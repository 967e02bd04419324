# GLPK_INCLUDE_DIR, GLPK_LIBRARY: found by framework/core (its force synthesis).
reachgrasp_add_plugin(fc_test lp SOURCES lp_test.cpp LIBRARIES "${GLPK_LIBRARY}")
target_include_directories(reachgrasp_fc_test_lp PRIVATE "${GLPK_INCLUDE_DIR}")
