#pragma once
// Libraries of the framework loaded only when a run needs them (a 3-D object's machinery,
// mesh files, the bench database): they cost milliseconds of every process start that
// links them.

#include <filesystem>
#include <string>

namespace boost::dll {
class shared_library;
}

namespace reachgrasp {

// Loads `library` from `file` (RTLD_NOW | RTLD_LOCAL, with `extra_flags`), or throws
// InputError "<what> FILE: cannot be loaded: <the dynamic loader's own words>".
void load_library(boost::dll::shared_library& library, const std::filesystem::path& file, int extra_flags,
                  const std::string& what);

// The address of `symbol` in the library `file` (a file name, no directory), which lies
// beside this one: loaded at the first call for that file and never unloaded. InputError
// naming the file when it cannot be loaded or lacks the symbol.
const void* symbol_beside(const char* file, const char* symbol);

// The exported variable `symbol` of type T.
template <class T>
const T& variable_beside(const char* file, const char* symbol) {
  return *static_cast<const T*>(symbol_beside(file, symbol));
}

}  // namespace reachgrasp
