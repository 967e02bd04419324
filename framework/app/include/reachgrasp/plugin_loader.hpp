#pragma once
// Finding and loading plugin libraries with Boost.DLL (DESIGN §2).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

// Deletes a plugin object, then lets go of the library that made it: a library stays
// loaded while any object it made is alive.
struct PluginDeleter {
  std::shared_ptr<const void> library;
  // Also lets go of the library: a PluginPtr that is reset (not destroyed) keeps its
  // deleter, which held the library until then.
  void operator()(Plugin* plugin) {
    delete plugin;
    library.reset();
  }
};

template <class Interface>
using PluginPtr = std::unique_ptr<Interface, PluginDeleter>;

// What one library file declares about itself.
struct PluginInfo {
  std::filesystem::path file;
  std::string kind;
  std::string name;
  std::string summary;
};

// Loads plugins by kind and name. The plugin NAME of kind KIND is the library
// `libreachgrasp_KIND_NAME.so`, looked up in the search path in order (first found
// wins). Nothing is loaded from the current directory implicitly: an empty directory name
// in the search path is refused (InputError). A library file is checked before the
// dynamic loader sees it (a complete ELF shared object for this machine), so a truncated
// or foreign file is refused with a message, never a crash.
class PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::filesystem::path> search_path);

  // The search path of the command: `extra` directories (from --plugin-path), then
  // those of REACHGRASP_PLUGIN_PATH (':'-separated, empty entries skipped), then the plugins installed next to
  // the running program (<bindir>/../<libdir>/reachgrasp/plugins).
  static std::vector<std::filesystem::path> default_search_path(
      const std::vector<std::filesystem::path>& extra = {});
  // The search path of a program the framework is embedded in rather than installed as
  // <prefix>/bin (the Python module: the running program is python3): as
  // default_search_path, with the plugins installed beside the framework's library
  // (<libdir>/reachgrasp/plugins, the same directory in a build and an install tree) in
  // place of those next to the running program.
  static std::vector<std::filesystem::path> embedded_search_path(
      const std::vector<std::filesystem::path>& extra = {});
  // The directory above the running program's: an install's prefix (<prefix>/bin/reachgrasp),
  // whose share/reachgrasp holds the experiments; the build tree for a built command.
  static std::filesystem::path installation_prefix();

  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  // Loads plugin `name` of kind Interface::kKind. Throws InputError when no library has
  // that name (listing the names available), or when the library is refused: no
  // descriptor, another ABI version, a descriptor of another kind or name, no factory,
  // or a factory that makes no object of the interface. Messages name the file.
  template <class Interface>
  PluginPtr<Interface> load(const std::string& name) const {
    PluginPtr<Plugin> plugin = load_plugin(Interface::kKind, name);
    auto* typed = dynamic_cast<Interface*>(plugin.get());
    if (typed == nullptr) refuse_type(Interface::kKind, name);
    PluginDeleter deleter = plugin.get_deleter();
    plugin.release();
    return PluginPtr<Interface>(typed, std::move(deleter));
  }

  // Loads plugin `name` of `kind` as its base class (same checks as load).
  PluginPtr<Plugin> load_plugin(const std::string& kind, const std::string& name) const;

  // Every plugin library in the search path, in path order, kinds sorted. A library that
  // is refused throws InputError naming the file, or with `refused`, adds that message
  // there and the search goes on.
  std::vector<PluginInfo> discover(std::vector<std::string>* refused = nullptr) const;

  // The names of the plugins of one kind found in the search path, sorted.
  std::vector<std::string> available(const std::string& kind) const;

 private:
  [[noreturn]] void refuse_type(const std::string& kind, const std::string& name) const;

  std::vector<std::filesystem::path> search_path_;
};

}  // namespace reachgrasp
