#include "reachgrasp/plugin_catalog.hpp"

#include <sstream>
#include <tuple>

#include <boost/program_options.hpp>

#include "option_text.hpp"

namespace po = boost::program_options;

namespace reachgrasp {

std::vector<PluginDescription> describe_plugins(const PluginLoader& loader, std::vector<std::string>* refused) {
  std::vector<PluginDescription> described;
  for (PluginInfo& info : loader.discover(refused)) {
    const PluginPtr<Plugin> plugin = loader.load_plugin(info.kind, info.name);
    po::options_description options("  options");
    plugin->declare_options(options);
    PluginDescription& description = described.emplace_back();
    description.info = std::move(info);
    description.capabilities = plugin->capabilities();
    for (const auto& option : options.options()) {
      boost::any value;
      PluginOption& entry = description.options.emplace_back();
      entry.key = option->long_name();
      entry.description = option->description();
      if (option->semantic()->apply_default(value)) std::tie(entry.default_value, entry.type) = any_to_text(value);
    }
    if (!options.options().empty()) {
      std::ostringstream help;
      help << options;
      description.options_help = help.str();
    }
  }
  return described;
}

}  // namespace reachgrasp
