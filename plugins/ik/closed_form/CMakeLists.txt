reachgrasp_add_plugin(ik closed_form SOURCES closed_form_ik.cpp)
