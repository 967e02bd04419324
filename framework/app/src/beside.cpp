#include "beside.hpp"

#include <map>
#include <mutex>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include "reachgrasp/error.hpp"

namespace reachgrasp {

const void* symbol_beside(const char* file, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, boost::dll::shared_library> libraries;
  const std::lock_guard lock(mutex);
  const auto path = boost::dll::this_line_location().parent_path() / file;
  auto [it, fresh] = libraries.try_emplace(file);
  if (fresh) {
    std::error_code error;
    it->second.load(path, error, boost::dll::load_mode::rtld_local | boost::dll::load_mode::rtld_now);
    if (error) {
      libraries.erase(it);
      throw InputError("cannot load " + path.string() + ": " + error.message());
    }
  }
  if (!it->second.has(symbol)) throw InputError(path.string() + " has no symbol " + symbol);
  return &it->second.get<const char>(symbol);
}

}  // namespace reachgrasp
