#pragma once
// What `reachgrasp plugins` lists: every plugin found, with its capabilities and options.

#include <optional>
#include <string>
#include <vector>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/plugin_loader.hpp"

namespace reachgrasp {

// One key of a plugin's section of an experiment file.
struct PluginOption {
  std::string key;
  std::optional<std::string> default_value;  // as the effective configuration writes it; none: no default
  ConfigEntry::Type type = ConfigEntry::Type::text;  // the type the option declares (of its default)
  std::string description;                   // one line, with units
};

struct PluginDescription {
  PluginInfo info;                    // library file, kind, name, summary
  std::string capabilities;           // Plugin::capabilities(); empty: anything
  std::vector<PluginOption> options;  // in the order the plugin declares them
  std::string options_help;           // the options as `reachgrasp plugins` prints them; empty when none
};

// Every plugin of loader.discover(refused), in its order, loaded to ask for its
// capabilities and options. A library that is refused throws InputError naming the file,
// or with `refused`, adds that message there and is left out.
std::vector<PluginDescription> describe_plugins(const PluginLoader& loader, std::vector<std::string>* refused = nullptr);

}  // namespace reachgrasp
