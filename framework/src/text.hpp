#pragma once
// Small text helpers shared by the framework's readers (internal).

#include <cstdint>
#include <filesystem>
#include <string>

namespace reachgrasp::text {

// The whole content of a text input: `file` must be a regular file (a directory, a device
// such as /dev/zero or a pipe is refused without blocking) of at most `max_bytes`.
// Throws InputError "FILE: why", `what` naming the input ("experiment file").
std::string read_text_file(const std::filesystem::path& file, const std::string& what, std::uintmax_t max_bytes);

// `text` without leading and trailing blanks (spaces, tabs, carriage returns).
inline std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace reachgrasp::text
