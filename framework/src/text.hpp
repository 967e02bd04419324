#pragma once
// Small text helpers shared by the framework's readers (internal).

#include <string>

namespace reachgrasp::text {

// `text` without leading and trailing blanks (spaces, tabs, carriage returns).
inline std::string trim(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace reachgrasp::text
