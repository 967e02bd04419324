reachgrasp_add_plugin(ik lm SOURCES lm_ik.cpp)
