find_package(NLopt REQUIRED)
reachgrasp_add_plugin(ik nlopt SOURCES nlopt_ik.cpp LIBRARIES NLopt::nlopt)
