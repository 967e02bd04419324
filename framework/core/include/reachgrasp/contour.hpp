#pragma once
// Planar contours (DESIGN §1.1): a closed polygon's area and centroid, and the
// arc-length resampling that turns a contour into an Object's contact candidates.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/object.hpp"

namespace reachgrasp {

// The z component of a × b.
inline double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The direction rotated by +90°: for a counter-clockwise contour, the inward side.
inline Eigen::Vector2d left_of(const Eigen::Vector2d& direction) { return {-direction.y(), direction.x()}; }

// Signed area of a closed polygon, > 0 when counter-clockwise.
double signed_area(const std::vector<Eigen::Vector2d>& vertices);

// Area centroid of a closed polygon of non-zero area.
Eigen::Vector2d area_centroid(const std::vector<Eigen::Vector2d>& vertices);

// Samples a counter-clockwise polygon whose area centroid is the origin into n points
// (L = perimeter): sample k lies at arc length s_k = (k + 0.5) L / n from the first
// vertex, walking counter-clockwise, so it lands on a corner only by coincidence. Each
// sample takes the inward normal of the edge it lies on; a sample within 1e-12 L of a
// vertex is placed on that vertex and takes the normal of the edge that starts there.
// Corners are not rounded.
Object resample_polygon(const std::vector<Eigen::Vector2d>& vertices, std::size_t n, std::string description);

// A smooth closed counter-clockwise curve c(t), t ∈ [0, 2π), with |c'(t)| > 0.
struct SmoothCurve {
  std::function<Eigen::Vector2d(double)> position;
  std::function<Eigen::Vector2d(double)> derivative;
  // Parameter cells of the arc-length table; ~100 across the sharpest feature of the
  // curve keep the arc-length error near 1e-11 relative.
  std::size_t cells = 8192;
};

// Samples a smooth curve by arc length into n points centred on its area centroid:
// sample k lies at arc length s_k = k L / n from c(0), with the exact inward normal of
// the curve there (from c'). The arc-length parametrisation and the area centroid are
// computed numerically to ~1e-12 relative.
Object resample_smooth(const SmoothCurve& curve, std::size_t n, std::string description);

}  // namespace reachgrasp
