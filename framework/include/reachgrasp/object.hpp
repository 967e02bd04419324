#pragma once
// A planar object discretised into contact candidates (DESIGN §1.1).

#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

// An immutable planar object: N boundary points ordered counter-clockwise around a
// closed contour, each with the unit normal pointing INTO the object. Positions are in
// the object frame, whose origin is the centre of mass (area centroid of the contour).
// Indices are circular: N-1 is next to 0.
class Object {
 public:
  // Takes the points and normals as the object (no resampling). Requires N >= 3 equal
  // sizes, finite values and unit normals; centres nothing: callers pass centred data.
  Object(std::vector<Eigen::Vector2d> points, std::vector<Eigen::Vector2d> normals,
         std::string description);

  std::size_t size() const { return points_.size(); }
  const Eigen::Vector2d& point(std::size_t k) const { return points_[k]; }
  const Eigen::Vector2d& normal(std::size_t k) const { return normals_[k]; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  const std::vector<Eigen::Vector2d>& normals() const { return normals_; }
  std::size_t next(std::size_t k) const { return k + 1 == size() ? 0 : k + 1; }
  std::size_t previous(std::size_t k) const { return k == 0 ? size() - 1 : k - 1; }
  // Largest distance from the centre of mass to a boundary point (the torque scale ρ
  // of DESIGN §1.2), > 0.
  double torque_scale() const { return torque_scale_; }
  // Human-readable origin, e.g. "rectangle 12 x 6, 200 points".
  const std::string& description() const { return description_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<Eigen::Vector2d> normals_;
  double torque_scale_ = 0.0;
  std::string description_;
};

// Most boundary points an object may be resampled to (memory: ~100 bytes a point).
inline constexpr std::size_t kMaxObjectPoints = 1000000;

// What the [object] section of an experiment file asks for. Lengths are in the
// object's own unit (the paper's examples: arbitrary units; the SAH examples: mm).
struct ObjectSpec {
  std::string shape;          // rectangle | trapezium | ellipse | star | polygon | point_file
  std::size_t points = 200;   // number of boundary points after arc-length resampling, 8..kMaxObjectPoints
  double width = 12.0;        // rectangle: extent along x, > 0
  double height = 6.0;        // rectangle, trapezium: extent along y, > 0
  double bottom = 10.0;       // trapezium: length of the edge at y = -height/2, > 0
  double top = 4.0;           // trapezium: length of the edge at y = +height/2, > 0
  double a = 6.0;             // ellipse: semi-axis along x, > 0
  double b = 3.0;             // ellipse: semi-axis along y, > 0
  double scale = 1.0;         // star: multiplies r(φ), > 0
  double p = 3.0;             // star: r(φ) = p / (1 + eps cos(m φ)), p > 0
  double eps = 0.5;           // star: 0 <= eps < 1
  int m = 3;                  // star: number of lobes, >= 1
  std::filesystem::path file;  // polygon, point_file: resolved path of the data file
  // Every shape: the object is the prism of this thickness over its contour, z in
  // [-thickness/2, thickness/2], the contacts at z = 0 (DESIGN §1.5); > 0. 20: a flat
  // object, e.g. 20 mm for the SAH examples. It matters only to hands with bodies.
  double thickness = 20.0;

  // Keys that were written explicitly (a key that does not apply to `shape` is an error).
  std::set<std::string> given_keys;
  // Where the section came from, for messages: "experiments/x.ini".
  std::string origin;
};

// Builds the object an ObjectSpec describes: contour, arc-length resampling to
// `points` samples, centre of mass at the origin, inward normals. Throws InputError
// naming the file (and line, for data files) and the key when the spec is invalid:
// "<origin>: [object] <key> = <value>: <what is expected>", "<file>:<line>: <what>".
//
// Keys: every shape reads `shape` and `points` (point_file: `shape` and `file` only);
// a key in `given_keys` that the shape does not read is an error.
//
// Sampling (L = perimeter, N = points, all lengths measured along the boundary):
// - Polygons (rectangle, trapezium, polygon): sample k lies at arc length
//   s_k = (k + 0.5) L / N from the first vertex, walking counter-clockwise; rectangle
//   and trapezium start at their bottom-left corner. A sample therefore lands on a
//   corner only by coincidence. Each sample takes the inward normal of the edge it
//   lies on; a sample within 1e-12 L of a vertex is placed on that vertex and takes
//   the normal of the edge that starts there. Corners are not rounded.
// - Smooth curves (ellipse, star): sample k lies at arc length s_k = k L / N from
//   parameter 0 (ellipse (a, 0) before centring; star φ = 0), with the exact normal of
//   the curve there (from its analytic derivative). The arc-length parametrisation
//   and the area centroid are computed numerically to ~1e-12 relative.
// - point_file: the points as given (no resampling, N = number of points), translated
//   so the area centroid of the polygon they form is the origin.
//
// Data files: one vertex per line, "x y" (polygon) or "x y nx ny" (point_file); `#`
// starts a comment; blank lines are ignored; the contour closes implicitly (a last
// vertex equal to the first is dropped); either orientation is accepted: a clockwise
// contour is reversed, keeping its first vertex first (and each normal with its
// point). The contour must be a simple polygon: at least 3 vertices, no consecutive
// duplicates, non-zero area, no two edges intersecting other than neighbours at
// their shared vertex. point_file normals are normalised; each must point into the
// object (positive dot product with the left normal of the chord p_{k-1} -> p_{k+1}
// of the counter-clockwise contour). At most kMaxObjectPoints vertices; the
// self-intersection check is a sweep, O(V log V). Reading polls `stop` and throws
// Interrupted when it asks.
Object make_object(const ObjectSpec& spec, const StopToken& stop = {});

}  // namespace reachgrasp
