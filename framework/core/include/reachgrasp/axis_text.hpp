#pragma once
// A direction as an experiment file writes it: x, y, z, -x, -y, -z, or three numbers.

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace reachgrasp {

// The unit vector of `text`: an axis name (x, -y, ...) or three space-separated finite
// numbers not all zero (normalised after scaling by the largest, so 1e200 1e200 0 is the
// diagonal). nullopt for anything else.
std::optional<Eigen::Vector3d> parse_axis(std::string_view text);

}  // namespace reachgrasp
