reachgrasp_add_plugin(fc_test simplex SOURCES simplex_test.cpp)
