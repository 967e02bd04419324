reachgrasp_add_plugin(fc_test qhull SOURCES qhull_test.cpp LIBRARIES reachgrasp_qhull)
