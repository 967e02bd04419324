#pragma once
// Contour files of the [object] section (polygon, point_file; object_spec.hpp), internal
// to the application library.

#include <filesystem>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

// Lengths and coordinates are kept within [1e-100, 1e100] in magnitude: squared distances
// then neither overflow nor underflow (1e300 made every vertex a "repeat").
inline constexpr double kLargestLength = 1e100, kSmallestLength = 1e-100;
inline constexpr const char* kRescale = " (rescale the object's units)";

// A contour read from a data file; lines[k] is the 1-based file line of vertex k.
struct FileContour {
  std::vector<Eigen::Vector2d> points;
  std::vector<Eigen::Vector2d> normals;  // point_file only
  std::vector<int> lines;
};

// Reads a polygon or point file into a simple, counter-clockwise contour whose area
// centroid is the origin (the rules of object_spec.hpp). `layout` is "x y" or
// "x y nx ny". InputError "FILE:LINE: what"; Interrupted when `stop` asks.
FileContour read_contour(const std::filesystem::path& file, std::string_view layout, const StopToken& stop);

}  // namespace reachgrasp
