#pragma once
// The [object] section of an experiment file: a shape and its sizes, or a contour or mesh
// file, made into a planar Object (DESIGN §1.1) or a 3-D object's closed mesh (issue 14).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "reachgrasp/mesh.hpp"
#include "reachgrasp/solid.hpp"
#include "reachgrasp/object.hpp"
#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

// Most boundary points an object may be resampled to (memory: ~200 bytes a point).
inline constexpr std::size_t kMaxObjectPoints = 1000000;
// A 3-D object's contact candidates, at most: a mesh file with more is decimated.
inline constexpr std::size_t kMaxSpatialPoints = 100000;

// What the [object] section of an experiment file asks for. Lengths are in the
// object's own unit (the paper's examples: arbitrary units; the SAH examples: mm).
struct ObjectSpec {
  // Planar: rectangle | trapezium | ellipse | star | polygon | point_file.
  // 3-D: sphere | box | cylinder | superquadric | mesh.
  std::string shape;
  // Planar: boundary points after arc-length resampling. 3-D: contact candidates (a
  // primitive: the first of its resolutions with at least as many vertices; a mesh file:
  // midpoint subdivision until it has at least as many, decimation to at most as many
  // (decimate_mesh), and as read when the key is not given, decimated to
  // kMaxSpatialPoints if it has more). 8..kMaxObjectPoints.
  std::size_t points = 200;
  double width = 12.0;        // rectangle, box: extent along x, > 0
  double height = 6.0;        // rectangle, trapezium, box: extent along y, > 0
  double depth = 6.0;         // box: extent along z, > 0
  double radius = 30.0;       // sphere, cylinder: > 0
  double length = 60.0;       // cylinder: extent along its axis z, > 0
  double c = 3.0;             // superquadric: semi-axis along z (a, b: along x, y), > 0
  double e1 = 1.0;            // superquadric: exponent along z, in (0, 2]
  double e2 = 1.0;            // superquadric: exponent round z, in (0, 2]
  double bottom = 10.0;       // trapezium: length of the edge at y = -height/2, > 0
  double top = 4.0;           // trapezium: length of the edge at y = +height/2, > 0
  double a = 6.0;             // ellipse, superquadric: semi-axis along x, > 0
  double b = 3.0;             // ellipse, superquadric: semi-axis along y, > 0
  double scale = 1.0;         // star: multiplies r(φ); mesh: object units per file unit (after `unit`); > 0
  std::string unit = "mm";    // mesh: the file's length unit, m | cm | mm | in, converted to mm
  bool repair = true;         // mesh: re-wind and close small holes (mesh.hpp's repair_mesh), or refuse
  std::string solid = "mesh";  // mesh: what the hand must not enter, mesh (the mesh itself) | hull (its convex hull)
  double max_hole = MeshRepair{}.max_hole;  // mesh: longest hole closed, a fraction of the box diagonal, >= 0
  double p = 3.0;             // star: r(φ) = p / (1 + eps cos(m φ)), p > 0
  double eps = 0.5;           // star: 0 <= eps < 1
  int m = 3;                  // star: number of lobes, >= 1
  std::filesystem::path file;  // polygon, point_file, mesh: resolved path of the data file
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

// Whether the spec's shape is a 3-D one (sphere, box, cylinder, superquadric, mesh).
bool is_spatial_shape(const std::string& shape);

// A 3-D object's closed mesh, wound outward, centred on its centre of mass, with at least
// `points` vertices (object_spec.hpp's points), and its description: the primitives of
// mesh.hpp (a box's faces as grids; a sphere, a superquadric and a cylinder's side with
// twice as many segments round z as along it, as near square as their sizes allow); a mesh
// file read by reachgrasp_mesh_io (loaded for it alone), its coordinates times the unit's
// millimetres and `scale`, repaired (`repair`, `max_hole`) or refused. InputError as make_object, a mesh file's naming the file and
// what keeps its mesh from bounding a solid.
struct SpatialObject {
  TriangleMesh mesh;
  std::string description;
  std::vector<std::string> repairs;  // a mesh file's: what repair_mesh did, one sentence each
  // A decimated mesh file's: point k is the file's vertex file_vertices[k] (empty: vertex k).
  std::vector<std::uint32_t> file_vertices;
  // A sphere's and a box's exact solid (BallSolid, BoxSolid), a cylinder's (its Prism);
  // null for the others, whose solid SpatialProblem makes: a mesh file's as `solid` says,
  // a superquadric's its mesh's convex hull (the mesh itself: it is convex).
  std::shared_ptr<const Solid> solid;
  bool solid_is_hull = true;  // when solid is null: its hull (else the mesh itself)
};
SpatialObject make_spatial_object(const ObjectSpec& spec);

}  // namespace reachgrasp
