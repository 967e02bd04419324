#pragma once
// Libraries of the framework loaded only when a run needs them (a 3-D object's machinery,
// mesh files): they cost milliseconds of every process start that links them.

#include <string>

namespace reachgrasp {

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
