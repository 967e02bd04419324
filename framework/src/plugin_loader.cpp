#include "reachgrasp/plugin_loader.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include <dlfcn.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "reachgrasp/error.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

const std::string kPrefix = "libreachgrasp_";
const std::string kSuffix = ".so";
const std::vector<std::string> kKinds = {"hand", "fc_test", "sampler", "ik"};

using Factory = std::unique_ptr<Plugin>();

std::string library_file_name(const std::string& kind, const std::string& name) {
  return kPrefix + kind + "_" + name + kSuffix;
}

// Opens a library and checks its descriptor; the library stays open while the
// returned pointer (or a copy) lives.
struct OpenedLibrary {
  std::shared_ptr<boost::dll::shared_library> library;
  const PluginDescriptor* descriptor;
};

OpenedLibrary open_library(const fs::path& file) {
  auto library = std::make_shared<boost::dll::shared_library>();
  std::error_code error;
  // RTLD_NODELETE: the code of a plugin stays mapped after its last object is gone.
  // Libraries with static state (Ceres' glog and gflags registries) are not safe to
  // unload, and LeakSanitizer cannot attribute what an unloaded library still holds.
  const auto mode = boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now |
                    static_cast<boost::dll::load_mode::type>(RTLD_NODELETE);
  library->load(file, error, mode);
  if (error) throw InputError("plugin library " + file.string() + ": cannot be loaded: " + error.message());
  if (!library->has("reachgrasp_plugin_descriptor"))
    throw InputError("plugin library " + file.string() +
                     ": refused: no symbol 'reachgrasp_plugin_descriptor' (not a reachgrasp plugin?)");
  const auto& descriptor = library->get<const PluginDescriptor>("reachgrasp_plugin_descriptor");
  if (descriptor.abi_version != kPluginAbiVersion)
    throw InputError("plugin library " + file.string() + ": refused: built for plugin ABI version " +
                     std::to_string(descriptor.abi_version) + ", this reachgrasp has version " +
                     std::to_string(kPluginAbiVersion) + "; rebuild the plugin");
  if (!library->has("reachgrasp_create_plugin"))
    throw InputError("plugin library " + file.string() +
                     ": refused: no factory symbol 'reachgrasp_create_plugin' (use REACHGRASP_PLUGIN)");
  return {std::move(library), &descriptor};
}

// Kind and name from a file name "libreachgrasp_KIND_NAME.so", if it is one.
bool parse_file_name(const std::string& file_name, std::string& kind, std::string& name) {
  if (file_name.size() <= kPrefix.size() + kSuffix.size() || file_name.rfind(kPrefix, 0) != 0 ||
      file_name.compare(file_name.size() - kSuffix.size(), kSuffix.size(), kSuffix) != 0)
    return false;
  const std::string stem = file_name.substr(kPrefix.size(), file_name.size() - kPrefix.size() - kSuffix.size());
  for (const std::string& k : kKinds)
    if (stem.size() > k.size() + 1 && stem.rfind(k + "_", 0) == 0) {
      kind = k;
      name = stem.substr(k.size() + 1);
      return true;
    }
  return false;
}

}  // namespace

PluginLoader::PluginLoader(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {}

std::vector<fs::path> PluginLoader::default_search_path(const std::vector<fs::path>& extra) {
  std::vector<fs::path> path = extra;
  if (const char* env = std::getenv("REACHGRASP_PLUGIN_PATH")) {
    std::stringstream dirs(env);
    for (std::string dir; std::getline(dirs, dir, ':');)
      if (!dir.empty()) path.emplace_back(dir);
  }
  const fs::path program = boost::dll::program_location();
  path.push_back((program.parent_path() / REACHGRASP_PLUGIN_DIR_FROM_BIN).lexically_normal());
  return path;
}

PluginPtr<Plugin> PluginLoader::load_plugin(const std::string& kind, const std::string& name) const {
  const std::string file_name = library_file_name(kind, name);
  for (const fs::path& dir : search_path_) {
    const fs::path file = dir / file_name;
    std::error_code error;
    if (!fs::is_regular_file(file, error)) continue;
    OpenedLibrary opened = open_library(file);
    if (opened.descriptor->kind != kind || opened.descriptor->name != name)
      throw InputError("plugin library " + file.string() + ": refused: its descriptor says " +
                       opened.descriptor->kind + " '" + opened.descriptor->name + "', its file name " + kind +
                       " '" + name + "'");
    auto& factory = opened.library->get_alias<Factory>("reachgrasp_create_plugin");
    std::unique_ptr<Plugin> plugin = factory();
    if (!plugin) throw InputError("plugin library " + file.string() + ": refused: its factory made nothing");
    set_plugin_descriptor(*plugin, *opened.descriptor);
    return PluginPtr<Plugin>(plugin.release(), PluginDeleter{opened.library});
  }
  std::string known;
  for (const std::string& n : available(kind)) known += (known.empty() ? "" : ", ") + n;
  std::string dirs;
  for (const fs::path& dir : search_path_) dirs += (dirs.empty() ? "" : ", ") + dir.string();
  throw InputError("unknown " + kind + " plugin '" + name + "' (available: " + (known.empty() ? "none" : known) +
                   "; searched " + dirs + ")");
}

void PluginLoader::refuse_type(const std::string& kind, const std::string& name) const {
  throw InputError("plugin " + kind + " '" + name + "': refused: its factory made an object that is not a " + kind);
}

std::vector<std::string> PluginLoader::available(const std::string& kind) const {
  std::set<std::string> names;
  for (const fs::path& dir : search_path_) {
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(dir, error)) {
      std::string k, n;
      if (parse_file_name(entry.path().filename().string(), k, n) && k == kind) names.insert(n);
    }
  }
  return {names.begin(), names.end()};
}

std::vector<PluginInfo> PluginLoader::discover() const {
  std::vector<PluginInfo> found;
  std::set<std::pair<std::string, std::string>> seen;
  for (const std::string& kind : kKinds)
    for (const std::string& name : available(kind)) {
      if (!seen.insert({kind, name}).second) continue;
      for (const fs::path& dir : search_path_) {
        const fs::path file = dir / library_file_name(kind, name);
        std::error_code error;
        if (!fs::is_regular_file(file, error)) continue;
        const OpenedLibrary opened = open_library(file);
        found.push_back({file, opened.descriptor->kind, opened.descriptor->name, opened.descriptor->summary});
        break;
      }
    }
  return found;
}

}  // namespace reachgrasp
