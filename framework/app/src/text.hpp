#pragma once
// Small text helpers shared by the framework's readers (internal).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "reachgrasp/error.hpp"
#include "reachgrasp/stop_token.hpp"

namespace reachgrasp::text {

// Throws Interrupted naming `input` when a stop is requested: what readers call in
// their loops.
inline void stop_if_requested(const StopToken& stop, const std::string& input) {
  if (stop.stop_requested()) throw Interrupted(input + ": interrupted while reading it");
}

// The whole content of a text input: `file` must be a regular file (a directory, a device
// such as /dev/zero or a pipe is refused without blocking) of at most `max_bytes`.
// Throws InputError "FILE: why", `what` naming the input ("experiment file"), and
// Interrupted when `stop` asks between chunks.
std::string read_text_file(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes,
                           const StopToken& stop = {});

// One `key = value` line of an INI-like file.
struct KeyValue {
  std::string section;  // the last `[section]` header before it ("" before any)
  std::string key;
  std::string value;
  std::string origin;   // "FILE:LINE" (or what else it came from, e.g. "--set ...")
};

// The `key = value` lines of `content` (read from `name`), in order: `#` and `;` start
// comments, blank lines are skipped, keys and values are trimmed. `[section]` headers are
// allowed only when `on_section` is given; it is called with each header's name and
// origin ("FILE:LINE") and may throw. Throws InputError "FILE:LINE: ..." for a line that
// is neither, a header that is not closed or not allowed, an empty key.
std::vector<KeyValue> read_key_values(const std::string& content, const std::string& name,
                                      const std::function<void(const std::string&, const std::string&)>& on_section = {});

// `text` without leading and trailing blanks (spaces, tabs, carriage returns).
inline std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace reachgrasp::text
