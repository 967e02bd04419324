#include "reachgrasp/plugin_catalog.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>

#include <boost/program_options.hpp>

#include "option_text.hpp"

namespace po = boost::program_options;

namespace reachgrasp {
namespace {

// "    key = default    description", as an experiment file writes the key, the
// descriptions aligned and wrapped at 100 columns.
std::string options_in_file_syntax(const std::vector<PluginOption>& options) {
  std::vector<std::string> left;
  std::size_t width = 0;
  for (const PluginOption& option : options) {
    left.push_back("    " + option.key + " =" + (option.default_value ? " " + *option.default_value : ""));
    width = std::max(width, left.back().size());
  }
  width = std::min<std::size_t>(width + 2, 40);
  constexpr std::size_t kColumns = 100;
  std::ostringstream out;
  if (!options.empty()) out << "  options (defaults as in an experiment file):\n";
  for (std::size_t i = 0; i < options.size(); ++i) {
    std::string line = left[i];
    if (line.size() + 2 > width) {  // a long key and default get a line of their own
      out << line << "\n";
      line.clear();
    }
    line.resize(width, ' ');
    std::istringstream words(options[i].description);
    for (std::string word; words >> word;) {
      if (line.size() > width && line.size() + 1 + word.size() > kColumns) {
        out << line << "\n";
        line.assign(width, ' ');
      }
      line += (line.size() > width ? " " : "") + word;
    }
    out << line << "\n";
  }
  return out.str();
}

}  // namespace

std::vector<PluginDescription> describe_plugins(const PluginLoader& loader, std::vector<std::string>* refused) {
  std::vector<PluginDescription> described;
  for (PluginInfo& info : loader.discover(refused)) {
    const PluginPtr<Plugin> plugin = loader.load_plugin(info.kind, info.name);
    po::options_description options;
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
    description.options_help = options_in_file_syntax(description.options);
  }
  return described;
}

}  // namespace reachgrasp
