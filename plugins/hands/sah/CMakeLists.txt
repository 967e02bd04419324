reachgrasp_add_plugin(hand sah SOURCES sah.cpp)
