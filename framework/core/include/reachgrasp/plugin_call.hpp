#pragma once
// Calling a plugin's own code, for the framework's libraries (not part of the plugin API):
// what it throws becomes PluginError naming the plugin and the entry point,
// "hand 'sah': forward_kinematics: why".

#include <exception>
#include <string>

#include "reachgrasp/error.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp::detail {

// "KIND 'NAME': ENTRY: "
inline std::string plugin_entry(const char* kind, const Plugin& plugin, const char* entry) {
  return std::string(kind) + " '" + plugin.name() + "': " + entry + ": ";
}

// Calls `hook` (a plugin's code); a PluginError of a nested entry point passes as it is.
template <typename Hook>
auto call_plugin(const char* kind, const Plugin& plugin, const char* entry, const Hook& hook) -> decltype(hook()) {
  try {
    return hook();
  } catch (const PluginError&) {
    throw;
  } catch (const std::exception& error) {
    throw PluginError(plugin_entry(kind, plugin, entry) + error.what());
  } catch (...) {
    throw PluginError(plugin_entry(kind, plugin, entry) + "unknown exception");
  }
}

}  // namespace reachgrasp::detail
