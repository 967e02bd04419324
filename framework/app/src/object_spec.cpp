// The [object] section (object_spec.hpp): the shapes, their keys and values, made into
// objects by contour.hpp's resampling or read from contour files.

#include "reachgrasp/object_spec.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "beside.hpp"
#include "contour_file.hpp"
#include "reachgrasp/mesh_file.hpp"
#include "reachgrasp/contour.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/prism.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;

// The most contact candidates of a 3-D object (memory: ~1 kB a point, most of it the
// primitive wrenches and the search's index of boxes).

// Millimetres per unit of a mesh file, or nullopt for a unit this does not know.
std::optional<double> millimetres_per(const std::string& unit) {
  if (unit == "m") return 1000.0;
  if (unit == "cm") return 10.0;
  if (unit == "mm") return 1.0;
  if (unit == "in") return 25.4;
  return std::nullopt;
}

using Eigen::Vector2d;

// The shapes, in the order messages list them, with the keys each reads.
struct Shape {
  std::string_view name;
  std::vector<std::string_view> keys;
};

const std::vector<Shape>& shapes() {
  static const std::vector<Shape> all = {
      {"rectangle", {"shape", "points", "width", "height", "thickness"}},
      {"trapezium", {"shape", "points", "bottom", "top", "height", "thickness"}},
      {"ellipse", {"shape", "points", "a", "b", "thickness"}},
      {"star", {"shape", "points", "scale", "p", "eps", "m", "thickness"}},
      {"polygon", {"shape", "points", "file", "thickness"}},
      {"point_file", {"shape", "file", "thickness"}},
      {"sphere", {"shape", "points", "radius"}},
      {"box", {"shape", "points", "width", "height", "depth"}},
      {"cylinder", {"shape", "points", "radius", "length"}},
      {"superquadric", {"shape", "points", "a", "b", "c", "e1", "e2"}},
      {"mesh", {"shape", "points", "file", "unit", "scale", "repair", "max_hole", "solid"}},
  };
  return all;
}

// "<origin>: [object] "
std::string section(const ObjectSpec& spec) {
  return (spec.origin.empty() ? "" : spec.origin + ": ") + "[object] ";
}

void require_length(const ObjectSpec& spec, std::string_view key, double value) {
  if (!(std::isfinite(value) && value > 0))
    throw InputError(section(spec) + std::string(key) + " = " + format_number(value) +
                     ": expected a finite length > 0");
  if (value > kLargestLength || value < kSmallestLength)
    throw InputError(section(spec) + std::string(key) + " = " + format_number(value) +
                     ": expected a length within [1e-100, 1e100]" + kRescale);
}

// Throws unless the spec names a shape, gives only keys it reads, and valid values.
void validate(const ObjectSpec& spec) {
  const auto& all = shapes();
  const auto shape = std::find_if(all.begin(), all.end(),
                                  [&](const Shape& s) { return s.name == spec.shape; });
  if (shape == all.end()) {
    std::string names;
    for (const Shape& s : all) names += (names.empty() ? "" : ", ") + std::string(s.name);
    throw InputError(section(spec) + "shape = " + spec.shape + ": expected one of " + names);
  }
  for (const std::string& key : spec.given_keys)
    if (std::find(shape->keys.begin(), shape->keys.end(), key) == shape->keys.end())
      throw InputError(section(spec) + key + " does not apply to shape " + spec.shape);

  if (!is_spatial_shape(spec.shape)) require_length(spec, "thickness", spec.thickness);
  if (spec.shape != "point_file" && spec.points < 8)
    throw InputError(section(spec) + "points = " + std::to_string(spec.points) +
                     ": too few points: expected at least 8");
  if (spec.shape != "point_file" && spec.points > kMaxObjectPoints)
    throw InputError(section(spec) + "points = " + std::to_string(spec.points) + ": too many points: expected at most " +
                     std::to_string(kMaxObjectPoints));
  if (spec.shape == "rectangle") {
    require_length(spec, "width", spec.width);
    require_length(spec, "height", spec.height);
  } else if (spec.shape == "trapezium") {
    require_length(spec, "bottom", spec.bottom);
    require_length(spec, "top", spec.top);
    require_length(spec, "height", spec.height);
  } else if (spec.shape == "ellipse") {
    require_length(spec, "a", spec.a);
    require_length(spec, "b", spec.b);
  } else if (spec.shape == "star") {
    require_length(spec, "scale", spec.scale);
    require_length(spec, "p", spec.p);
    if (!(spec.eps >= 0 && spec.eps < 1))
      throw InputError(section(spec) + "eps = " + format_number(spec.eps) + ": expected 0 <= eps < 1");
    if (spec.m < 1)
      throw InputError(section(spec) + "m = " + std::to_string(spec.m) +
                       ": expected a number of lobes >= 1");
  } else if (spec.shape == "sphere") {
    require_length(spec, "radius", spec.radius);
  } else if (spec.shape == "box") {
    for (const auto& [key, value] : {std::pair{"width", spec.width}, {"height", spec.height}, {"depth", spec.depth}})
      require_length(spec, key, value);
  } else if (spec.shape == "cylinder") {
    require_length(spec, "radius", spec.radius);
    require_length(spec, "length", spec.length);
  } else if (spec.shape == "superquadric") {
    for (const auto& [key, value] : {std::pair{"a", spec.a}, {"b", spec.b}, {"c", spec.c}}) require_length(spec, key, value);
    for (const auto& [key, value] : {std::pair{"e1", spec.e1}, {"e2", spec.e2}})
      if (!(value > 0.0 && value <= 2.0))
        throw InputError(section(spec) + key + " = " + format_number(value) + ": expected an exponent in (0, 2]");
  } else if (spec.file.empty()) {
    throw InputError(section(spec) + "file is required for shape " + spec.shape);
  }
  if (spec.shape == "mesh") {
    require_length(spec, "scale", spec.scale);
    if (!millimetres_per(spec.unit))
      throw InputError(section(spec) + "unit = " + spec.unit + ": expected one of m, cm, mm, in");
    if (spec.solid != "mesh" && spec.solid != "hull")
      throw InputError(section(spec) + "solid = " + spec.solid + ": expected mesh (the mesh itself) or hull (its convex hull)");
    if (!(std::isfinite(spec.max_hole) && spec.max_hole >= 0.0))
      throw InputError(section(spec) + "max_hole = " + format_number(spec.max_hole) +
                       ": expected a finite fraction >= 0 of the mesh's size");
  }
  if (is_spatial_shape(spec.shape) && spec.points > kMaxSpatialPoints)
    throw InputError(section(spec) + "points = " + std::to_string(spec.points) +
                     ": too many points for a 3-D object: expected at most " + std::to_string(kMaxSpatialPoints));
}

// The mesh reader of reachgrasp_mesh_io, loaded at its first use.
ClosedMeshReader mesh_reader() {
#ifdef REACHGRASP_MESH_IO_FILE
  return variable_beside<ClosedMeshReader>(REACHGRASP_MESH_IO_FILE, "reachgrasp_read_closed_mesh_file");
#else
  throw InputError("this reachgrasp was built without mesh files (assimp, libassimp-dev, was not found)");
#endif
}

}  // namespace

Object make_object(const ObjectSpec& spec, const StopToken& stop) {
  validate(spec);
  const std::string n_points = ", " + std::to_string(spec.points) + " points";

  if (spec.shape == "rectangle") {
    const double x = 0.5 * spec.width;
    const double y = 0.5 * spec.height;
    return resample_polygon(
        {{-x, -y}, {x, -y}, {x, y}, {-x, y}}, spec.points,
        "rectangle " + format_number(spec.width) + " x " + format_number(spec.height) + n_points);
  }
  if (spec.shape == "trapezium") {
    const double y = 0.5 * spec.height;
    std::vector<Vector2d> vertices = {{-0.5 * spec.bottom, -y}, {0.5 * spec.bottom, -y},
                                      {0.5 * spec.top, y}, {-0.5 * spec.top, y}};
    const Vector2d centroid = area_centroid(vertices);
    for (Vector2d& v : vertices) v -= centroid;
    return resample_polygon(vertices, spec.points,
                            "trapezium bottom " + format_number(spec.bottom) + ", top " +
                                format_number(spec.top) + ", height " + format_number(spec.height) + n_points);
  }
  if (spec.shape == "ellipse") {
    const double a = spec.a;
    const double b = spec.b;
    const SmoothCurve ellipse{
        [=](double t) { return Vector2d(a * std::cos(t), b * std::sin(t)); },
        [=](double t) { return Vector2d(-a * std::sin(t), b * std::cos(t)); }};
    return resample_smooth(ellipse, spec.points,
                           "ellipse " + format_number(a) + " x " + format_number(b) + " (semi-axes)" + n_points);
  }
  if (spec.shape == "star") {
    // Jia's star r(φ) = scale p / (1 + eps cos mφ).
    const double p = spec.scale * spec.p;
    const double eps = spec.eps;
    const double m = spec.m;
    const auto r = [=](double phi) { return p / (1.0 + eps * std::cos(m * phi)); };
    const auto dr = [=](double phi) {
      const double denominator = 1.0 + eps * std::cos(m * phi);
      return p * eps * m * std::sin(m * phi) / (denominator * denominator);
    };
    SmoothCurve star{
        [=](double phi) { return Vector2d(r(phi) * Vector2d(std::cos(phi), std::sin(phi))); },
        [=](double phi) {
          const Vector2d radial(std::cos(phi), std::sin(phi));
          return Vector2d(dr(phi) * radial + r(phi) * left_of(radial));
        }};
    // A lobe's tip is ~sqrt(1 - eps) / m wide in φ.
    star.cells = static_cast<std::size_t>(
        std::clamp(1024.0 * m / std::sqrt(1.0 - eps), 8192.0, 2097152.0));
    return resample_smooth(star, spec.points,
                           "star scale " + format_number(spec.scale) + ", p " + format_number(spec.p) + ", eps " +
                               format_number(spec.eps) + ", m " + std::to_string(spec.m) + n_points);
  }
  if (spec.shape == "polygon") {
    const FileContour contour = read_contour(spec.file, "x y", stop);
    return resample_polygon(contour.points, spec.points,
                            "polygon " + spec.file.string() + n_points);
  }

  // point_file: the contour as given; each normal must point into the object.
  FileContour contour = read_contour(spec.file, "x y nx ny", stop);
  const std::size_t n = contour.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d chord = contour.points[(k + 1) % n] - contour.points[(k + n - 1) % n];
    if (!(contour.normals[k].dot(left_of(chord)) > 0))
      throw InputError(spec.file.string() + ":" + std::to_string(contour.lines[k]) +
                       ": the normal points out of the object: normals must point into it");
  }
  return Object(std::move(contour.points), std::move(contour.normals),
                "point_file " + spec.file.string() + ", " + std::to_string(n) + " points");
}

bool is_spatial_shape(const std::string& shape) {
  return shape == "sphere" || shape == "box" || shape == "cylinder" || shape == "superquadric" || shape == "mesh";
}

SpatialObject make_spatial_object(const ObjectSpec& spec) {
  validate(spec);
  if (!is_spatial_shape(spec.shape)) throw std::logic_error("make_spatial_object: " + spec.shape + " is planar");
  const auto points = static_cast<double>(spec.points);
  // Rings along z for about `points` vertices, twice as many meridians round it.
  const auto along = static_cast<std::size_t>(std::ceil(0.5 * (1.0 + std::sqrt(2.0 * points - 3.0))));
  SpatialObject object;
  std::string& description = object.description;
  if (spec.shape == "sphere") {
    object.mesh = sphere_mesh(spec.radius, 2 * along, along);
    object.solid = std::make_shared<const BallSolid>(spec.radius);
    description = "sphere radius " + format_number(spec.radius);
  } else if (spec.shape == "superquadric") {
    object.mesh = superquadric_mesh({spec.a, spec.b, spec.c}, spec.e1, spec.e2, 2 * along, along);
    description = "superquadric " + format_number(spec.a) + " x " + format_number(spec.b) + " x " +
                  format_number(spec.c) + " (semi-axes), e1 " + format_number(spec.e1) + ", e2 " + format_number(spec.e2);
  } else if (spec.shape == "box") {
    const auto per_edge = static_cast<std::size_t>(std::ceil(std::sqrt(std::max(points - 2.0, 6.0) / 6.0)));
    object.mesh = box_mesh({spec.width, spec.height, spec.depth}, per_edge);
    object.solid = std::make_shared<const BoxSolid>(Eigen::Vector3d(spec.width, spec.height, spec.depth));
    description = "box " + format_number(spec.width) + " x " + format_number(spec.height) + " x " +
                  format_number(spec.depth);
  } else if (spec.shape == "cylinder") {
    // The side in near-square cells: around cells of 2πr/around by length/along.
    const double circumference = 2.0 * std::numbers::pi * spec.radius;
    const double cell = std::sqrt(circumference * spec.length / points);
    const auto around = static_cast<std::size_t>(std::max(8.0, std::ceil(circumference / cell)));
    const auto segments = static_cast<std::size_t>(std::max(1.0, std::ceil(points / static_cast<double>(around)) - 1.0));
    object.mesh = cylinder_mesh(spec.radius, spec.length, around, segments);
    // Its convex hull, the prism of its rims' regular polygon, as a Prism (exact, and its
    // queries ~10x faster than FCL's on the hull's vertices).
    std::vector<Eigen::Vector2d> rim;
    for (Eigen::Index j = 0; j < static_cast<Eigen::Index>(around); ++j) rim.push_back(object.mesh.vertices.col(j).head<2>());
    object.solid = std::make_shared<const Prism>(std::move(rim), spec.length);
    description = "cylinder radius " + format_number(spec.radius) + ", length " + format_number(spec.length);
  } else {
    const std::optional<MeshRepair> repair =
        spec.repair ? std::optional<MeshRepair>(MeshRepair{spec.max_hole}) : std::nullopt;
    try {
      // More vertices than `points` (or, not given, kMaxSpatialPoints): decimated to it.
      const std::size_t most = spec.given_keys.count("points") ? spec.points : kMaxSpatialPoints;
      ClosedMeshFile read = mesh_reader()(spec.file, *millimetres_per(spec.unit) * spec.scale, repair, most);
      object.mesh = std::move(read.mesh);
      object.repairs = std::move(read.repairs);
      object.file_vertices = std::move(read.file_vertices);
    } catch (const std::runtime_error& error) {
      const std::string what = error.what();
      std::string hint;
      if (!spec.repair) hint = " ([object] repair = true re-winds faces and closes small holes)";
      else if (what.find(": open: ") != std::string::npos)
        hint = " (a hole longer round than [object] max_hole = " + format_number(spec.max_hole) +
               " of the mesh's bounding-box diagonal is not closed)";
      throw InputError(section(spec) + "file: " + what + hint);
    }
    if (spec.given_keys.count("points")) object.mesh = subdivide_mesh(std::move(object.mesh), spec.points);
    if (static_cast<std::size_t>(object.mesh.vertices.cols()) > kMaxSpatialPoints)
      throw InputError(section(spec) + "file: " + spec.file.string() + ": " +
                       std::to_string(object.mesh.vertices.cols()) + " vertices once subdivided: expected at most " +
                       std::to_string(kMaxSpatialPoints));
    description = "mesh " + spec.file.string();
    if (!object.file_vertices.empty())
      description += ", decimated to its vertices kept by CGAL's edge collapse (object.file_vertices: their file numbers)";
    object.solid_is_hull = spec.solid == "hull";
  }
  object.mesh.vertices.colwise() -= centre_of_mass(object.mesh);
  description += ", " + std::to_string(object.mesh.vertices.cols()) + " points";
  for (const std::string& note : object.repairs) description += "; " + note;
  return object;
}

}  // namespace reachgrasp
