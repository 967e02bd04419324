#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/did_you_mean.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

#include <cerrno>
#include <cstring>

#include <dlfcn.h>
#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "beside.hpp"
#include "text.hpp"
#include "reachgrasp/error.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

const std::string kPrefix = "libreachgrasp_";
const std::string kSuffix = ".so";
const std::vector<std::string> kKinds = {"hand", "fc_test", "sampler", "ik", "validator"};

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

#if defined(__x86_64__)
constexpr Elf64_Half kMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr Elf64_Half kMachine = EM_AARCH64;
#else
#error "a plugin's ELF machine for this architecture"
#endif

// Refuses, naming the file, what the dynamic loader must not map: anything but a complete
// 64-bit little-endian ELF shared object for this machine, each of whose segments lies
// inside the file (a truncated library maps pages past its end, and touching them raises
// SIGBUS in the middle of loading).
void check_library_file(const fs::path& file) {
  const auto refuse = [&](const std::string& why) {
    throw InputError("plugin library " + file.string() + ": refused: " + why);
  };
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) refuse(std::string("cannot be opened: ") + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat status {};
  if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode)) refuse("not a regular file");
  const auto size = static_cast<std::uint64_t>(status.st_size);
  const auto read_at = [&](void* into, std::size_t bytes, std::uint64_t offset) {
    return offset + bytes <= size && ::pread(fd, into, bytes, static_cast<off_t>(offset)) == static_cast<ssize_t>(bytes);
  };
  Elf64_Ehdr header{};
  if (!read_at(&header, sizeof header, 0) || std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0)
    refuse("not an ELF file");
  if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != ELFDATA2LSB || header.e_machine != kMachine)
    refuse("an ELF file for another machine");
  if (header.e_type != ET_DYN) refuse("not a shared library");
  if (header.e_phentsize != sizeof(Elf64_Phdr) || header.e_phnum == 0) refuse("no program headers");
  if (header.e_shoff > size || std::uint64_t{header.e_shnum} * header.e_shentsize > size - header.e_shoff)
    refuse("truncated (its section headers end past the end of the file, " + std::to_string(size) + " bytes)");
  for (Elf64_Half k = 0; k < header.e_phnum; ++k) {
    Elf64_Phdr segment{};
    if (!read_at(&segment, sizeof segment, header.e_phoff + std::uint64_t{k} * sizeof segment))
      refuse("truncated (its program headers end past the end of the file)");
    if (segment.p_offset > size || segment.p_filesz > size - segment.p_offset)
      refuse("truncated (a segment ends past the end of the file, " + std::to_string(size) + " bytes)");
  }
}

OpenedLibrary open_library(const fs::path& file) {
  check_library_file(file);
  auto library = std::make_shared<boost::dll::shared_library>();
  // RTLD_NODELETE: the code of a plugin stays mapped after its last object is gone.
  // Libraries with static state (Ceres' glog and gflags registries) are not safe to
  // unload, and LeakSanitizer cannot attribute what an unloaded library still holds.
  load_library(*library, file, RTLD_NODELETE, "plugin library");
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

// `extra`, then REACHGRASP_PLUGIN_PATH's directories, then `installed`.
std::vector<fs::path> search_path_ending_in(const std::vector<fs::path>& extra, const fs::path& installed) {
  std::vector<fs::path> path = extra;
  if (const char* env = std::getenv("REACHGRASP_PLUGIN_PATH")) {
    std::stringstream dirs(env);
    for (std::string dir; std::getline(dirs, dir, ':');)
      if (!dir.empty()) path.emplace_back(dir);
  }
  path.push_back(installed.lexically_normal());
  return path;
}

}  // namespace

PluginLoader::PluginLoader(std::vector<fs::path> search_path) : search_path_(std::move(search_path)) {
  for (const fs::path& dir : search_path_)
    if (dir.empty())
      throw InputError("plugin search path: an empty directory name (--plugin-path '') would be the current "
                       "directory, from which nothing is loaded; name the directory");
}

std::vector<fs::path> PluginLoader::default_search_path(const std::vector<fs::path>& extra) {
  return search_path_ending_in(extra, boost::dll::program_location().parent_path() / REACHGRASP_PLUGIN_DIR_FROM_BIN);
}

std::vector<fs::path> PluginLoader::embedded_search_path(const std::vector<fs::path>& extra) {
  return search_path_ending_in(extra, boost::dll::this_line_location().parent_path() / REACHGRASP_PLUGIN_DIR_FROM_LIB);
}

fs::path PluginLoader::installation_prefix() {
  return boost::dll::program_location().parent_path().parent_path();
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
  const std::vector<std::string> names = available(kind);
  std::string known;
  for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
  std::string dirs;
  for (const fs::path& dir : search_path_) dirs += (dirs.empty() ? "" : ", ") + dir.string();
  throw InputError("unknown " + kind + " plugin '" + name + "'" + did_you_mean(name, names) +
                   " (available: " + (known.empty() ? "none" : known) + "; searched " + dirs + ")");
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

std::vector<PluginInfo> PluginLoader::discover(std::vector<std::string>* refused) const {
  std::vector<PluginInfo> found;
  std::set<std::pair<std::string, std::string>> seen;
  for (const std::string& kind : kKinds)
    for (const std::string& name : available(kind)) {
      if (!seen.insert({kind, name}).second) continue;
      for (const fs::path& dir : search_path_) {
        const fs::path file = dir / library_file_name(kind, name);
        std::error_code error;
        if (!fs::is_regular_file(file, error)) continue;
        try {
          const OpenedLibrary opened = open_library(file);
          found.push_back({file, opened.descriptor->kind, opened.descriptor->name, opened.descriptor->summary});
        } catch (const InputError& error) {
          if (!refused) throw;
          refused->push_back(error.what());
        }
        break;
      }
    }
  return found;
}

}  // namespace reachgrasp
