#include "beside.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "reachgrasp/error.hpp"

namespace reachgrasp {

void load_library(boost::dll::shared_library& library, const std::filesystem::path& file, int extra_flags,
                  const std::string& what) {
  std::error_code error;
  const auto mode = boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now |
                    static_cast<boost::dll::load_mode::type>(extra_flags);
  library.load(file, error, mode);
  if (!error) return;
  // Boost.DLL keeps only an error code; the dynamic loader's own words say why.
  std::string why = error.message();
  if (void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL); handle != nullptr) ::dlclose(handle);
  else if (const char* text = ::dlerror(); text != nullptr) why = text;
  throw InputError(what + " " + file.string() + ": cannot be loaded: " + why);
}

const void* symbol_beside(const char* file, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, boost::dll::shared_library> libraries;
  const std::lock_guard lock(mutex);
  const auto path = boost::dll::this_line_location().parent_path() / file;
  auto [it, fresh] = libraries.try_emplace(file);
  if (fresh) {
    try {
      load_library(it->second, path, 0, "library");
    } catch (...) {
      libraries.erase(it);
      throw;
    }
  }
  if (!it->second.has(symbol)) throw InputError(path.string() + " has no symbol " + symbol);
  return &it->second.get<const char>(symbol);
}

}  // namespace reachgrasp
