#pragma once
// The [object] section of an experiment file: a shape and its sizes, or a contour file,
// made into an Object (DESIGN §1.1).

#include <cstddef>
#include <filesystem>
#include <set>
#include <string>

#include "reachgrasp/object.hpp"
#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

// Most boundary points an object may be resampled to (memory: ~200 bytes a point).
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
// Sampling (contour.hpp): rectangle, trapezium and polygon by resample_polygon,
// rectangle and trapezium starting at their bottom-left corner; ellipse and star by
// resample_smooth from parameter 0 (ellipse (a, 0) before centring; star φ = 0);
// point_file: the points as given (no resampling, N = number of points), translated
// so the area centroid of the polygon they form is the origin.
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
