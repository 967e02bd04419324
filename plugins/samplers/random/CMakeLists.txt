reachgrasp_add_plugin(sampler random SOURCES random_sampler.cpp)
