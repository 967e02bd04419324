// A plugin library with a descriptor but no factory symbol: the loader must refuse it.
#include <boost/config.hpp>

#include "reachgrasp/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT const reachgrasp::PluginDescriptor reachgrasp_plugin_descriptor{
    reachgrasp::kPluginAbiVersion, "hand", "no_factory", "exports no factory"};
