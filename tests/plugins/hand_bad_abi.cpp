// A plugin library built for another plugin ABI version: the loader must refuse it.
#include <memory>

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>

#include "reachgrasp/plugin.hpp"

extern "C" BOOST_SYMBOL_EXPORT const reachgrasp::PluginDescriptor reachgrasp_plugin_descriptor{
    reachgrasp::kPluginAbiVersion + 998, "hand", "bad_abi", "built for another ABI version"};

namespace {
std::unique_ptr<reachgrasp::Plugin> create() { return nullptr; }
}  // namespace
BOOST_DLL_ALIAS(create, reachgrasp_create_plugin)
