reachgrasp_add_plugin(sampler halton SOURCES halton_sampler.cpp)
