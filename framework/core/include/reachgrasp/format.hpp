#pragma once
// Numbers in messages and files, written so that they read back exactly.

#include <array>
#include <charconv>
#include <string>

namespace reachgrasp {

// The shortest text that reads back as `value` ("6.1", not "6.0999999999999996"; "nan").
inline std::string format_number(double value) {
  std::array<char, 64> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  return std::string(buffer.data(), end);
}

// A vector's coefficients as "(x, y)" (any Eigen vector), each by format_number.
template <class Vector>
std::string format_vector(const Vector& v) {
  std::string text = "(";
  for (decltype(v.size()) i = 0; i < v.size(); ++i) text += (i == 0 ? "" : ", ") + format_number(v[i]);
  return text + ")";
}

}  // namespace reachgrasp
