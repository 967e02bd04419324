#include "reachgrasp/axis_text.hpp"

#include <charconv>
#include <cmath>
#include <vector>

namespace reachgrasp {

std::optional<Eigen::Vector3d> parse_axis(std::string_view text) {
  std::vector<std::string_view> words;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t begin = text.find_first_not_of(" \t", at);
    if (begin == std::string_view::npos) break;
    const std::size_t end = std::min(text.find_first_of(" \t", begin), text.size());
    words.push_back(text.substr(begin, end - begin));
    at = end;
  }
  if (words.size() == 1) {
    const std::string_view name = words[0];
    const bool negative = name.size() == 2 && name[0] == '-';
    const char letter = name.back();
    if ((name.size() == 1 || negative) && letter >= 'x' && letter <= 'z')
      return (negative ? -1.0 : 1.0) * Eigen::Vector3d::Unit(letter - 'x');
  }
  if (words.size() != 3) return std::nullopt;
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const std::string_view word = words[static_cast<std::size_t>(k)];
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), v[k]);
    if (error != std::errc() || end != word.data() + word.size() || !std::isfinite(v[k])) return std::nullopt;
  }
  const double largest = v.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return std::nullopt;
  return (v / largest).normalized();
}

}  // namespace reachgrasp
