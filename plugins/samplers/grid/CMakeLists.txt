reachgrasp_add_plugin(sampler grid SOURCES grid_sampler.cpp)
