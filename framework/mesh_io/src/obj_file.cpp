#include "obj_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace reachgrasp::detail {
namespace {

constexpr std::string_view kBlanks = " \t\r\f\v";

// The next blank-separated token of `line`, removed from it ("" at the end).
std::string_view next_token(std::string_view& line) {
  const auto begin = line.find_first_not_of(kBlanks);
  if (begin == std::string_view::npos) return line = {}, std::string_view{};
  const auto end = std::min(line.find_first_of(kBlanks, begin), line.size());
  const std::string_view token = line.substr(begin, end - begin);
  line.remove_prefix(end);
  return token;
}

template <class T>
bool parse(std::string_view token, T& value) {
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

}  // namespace

TriangleMesh read_obj_file(const std::filesystem::path& file, double scale) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot be opened");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<double> coordinates;
  TriangleMesh mesh;
  std::vector<std::uint32_t> corners;
  std::size_t line_number = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    ++line_number;
    const auto fail = [&](const std::string& what) {
      throw std::runtime_error(name + ":" + std::to_string(line_number) + ": " + what);
    };
    const std::string_view statement = next_token(line);
    if (statement == "v") {
      for (int axis = 0; axis < 3; ++axis) {
        double value = 0.0;
        const std::string_view token = next_token(line);
        const std::string number = std::to_string(coordinates.size() / 3 + 1);
        if (!parse(token, value)) fail("vertex " + number + ": expected three coordinates, got '" + std::string(token) + "'");
        if (!std::isfinite(value)) fail("vertex " + number + " is not finite");
        coordinates.push_back(scale * value);
      }
    } else if (statement == "f") {
      corners.clear();
      const auto count = static_cast<long long>(coordinates.size() / 3);
      for (std::string_view token = next_token(line); !token.empty(); token = next_token(line)) {
        long long index = 0;
        if (!parse(token.substr(0, token.find('/')), index) || index == 0)
          fail("face corner '" + std::string(token) + "': expected a vertex number");
        const long long zero_based = index > 0 ? index - 1 : count + index;
        if (zero_based < 0 || zero_based >= count)
          fail("face corner '" + std::string(token) + "': vertex out of range (" + std::to_string(count) +
               " vertices so far)");
        corners.push_back(static_cast<std::uint32_t>(zero_based));
      }
      if (corners.size() < 3) fail("a face needs at least 3 corners, got " + std::to_string(corners.size()));
      for (std::size_t k = 1; k + 1 < corners.size(); ++k) mesh.faces.push_back({corners[0], corners[k], corners[k + 1]});
    }
  }
  if (coordinates.empty()) throw std::runtime_error(name + ": no vertices");
  mesh.vertices = Eigen::Map<const Eigen::Matrix3Xd>(coordinates.data(), 3, static_cast<Eigen::Index>(coordinates.size() / 3));
  return mesh;
}

}  // namespace reachgrasp::detail
