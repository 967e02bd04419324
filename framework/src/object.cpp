// Objects (DESIGN §1.1): the shapes of make_object, resampled by arc length, and the
// contour files. The sampling rules are documented in object.hpp.

#include "reachgrasp/object.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <utility>

#include <Eigen/Geometry>

#include "reachgrasp/error.hpp"
#include "reachgrasp/stop_token.hpp"
#include "text.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector2d;

// Shortest text that reads back as the same double ("12", "0.5", "-1", "nan").
std::string format(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string format(const Vector2d& v) { return "(" + format(v.x()) + ", " + format(v.y()) + ")"; }

// Lengths and coordinates are kept within [1e-100, 1e100] in magnitude: squared distances
// then neither overflow nor underflow (1e300 made every vertex a "repeat").
constexpr double kLargestLength = 1e100, kSmallestLength = 1e-100;
constexpr const char* kRescale = " (rescale the object's units)";


double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The direction rotated by +90°: for a counter-clockwise contour, the inward side.
Vector2d left_of(const Vector2d& direction) { return {-direction.y(), direction.x()}; }

// Signed area of a closed polygon, > 0 when counter-clockwise.
double signed_area(const std::vector<Vector2d>& v) {
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) twice_area += cross(v[i] - v[0], v[i + 1] - v[0]);
  return 0.5 * twice_area;
}

// Area centroid of a closed polygon of non-zero area.
Vector2d area_centroid(const std::vector<Vector2d>& v) {
  double twice_area = 0.0;
  Vector2d moment = Vector2d::Zero();
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    const Vector2d a = v[i] - v[0];
    const Vector2d b = v[i + 1] - v[0];
    twice_area += cross(a, b);
    moment += (a + b) * cross(a, b);
  }
  return v[0] + moment / (3.0 * twice_area);
}

// ---------------------------------------------------------------------------------
// Resampling.

// Samples a counter-clockwise polygon with its area centroid at the origin.
Object resample_polygon(const std::vector<Vector2d>& vertices, std::size_t n,
                        std::string description) {
  const std::size_t v = vertices.size();
  std::vector<double> start(v + 1, 0.0);  // arc length at which edge j starts
  for (std::size_t j = 0; j < v; ++j)
    start[j + 1] = start[j] + (vertices[(j + 1) % v] - vertices[j]).norm();
  const double perimeter = start[v];
  const double on_vertex = 1e-12 * perimeter;

  std::vector<Vector2d> points(n);
  std::vector<Vector2d> normals(n);
  std::size_t edge = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = (static_cast<double>(k) + 0.5) * perimeter / static_cast<double>(n);
    while (edge + 1 < v && s >= start[edge + 1] - on_vertex) ++edge;
    const Vector2d& a = vertices[edge];
    const Vector2d direction = vertices[(edge + 1) % v] - a;
    const double along = s - start[edge];
    points[k] = along <= on_vertex ? a : Vector2d(a + direction * (along / direction.norm()));
    normals[k] = left_of(direction).normalized();
  }
  return Object(std::move(points), std::move(normals), std::move(description));
}

// A smooth closed counter-clockwise curve c(t), t ∈ [0, 2π), with |c'(t)| > 0.
struct SmoothCurve {
  std::function<Vector2d(double)> position;
  std::function<Vector2d(double)> derivative;
  // Parameter cells of the arc-length table; ~100 across the sharpest feature of the
  // curve keep the arc-length error near 1e-11 relative.
  std::size_t cells = 8192;
};

// Samples a smooth curve by arc length, centred on its area centroid.
Object resample_smooth(const SmoothCurve& curve, std::size_t n, std::string description) {
  // Cumulative arc length over parameter cells, each integrated by 5-point
  // Gauss–Legendre: relative error ~1e-12 when the cells resolve the curve.
  const std::size_t cells = curve.cells;
  const double h = 2.0 * std::numbers::pi / static_cast<double>(cells);
  const auto speed = [&](double t) { return curve.derivative(t).norm(); };
  const auto arc_length = [&](double t0, double t1) {
    constexpr std::array<double, 5> node = {0.0, 0.5384693101056831, -0.5384693101056831,
                                            0.9061798459386640, -0.9061798459386640};
    constexpr std::array<double, 5> weight = {0.5688888888888889, 0.4786286704993665,
                                              0.4786286704993665, 0.2369268850561891,
                                              0.2369268850561891};
    const double mid = 0.5 * (t0 + t1);
    const double half = 0.5 * (t1 - t0);
    double sum = 0.0;
    for (std::size_t i = 0; i < node.size(); ++i) sum += weight[i] * speed(mid + half * node[i]);
    return half * sum;
  };

  // Area centroid by Green's theorem, (1/3A) ∮ c (c × c') dt with A = ½ ∮ c × c' dt, by
  // the trapezoidal rule, which converges geometrically for smooth periodic integrands.
  std::vector<double> cumulative(cells + 1, 0.0);
  double twice_area = 0.0;
  Vector2d moment = Vector2d::Zero();
  for (std::size_t i = 0; i < cells; ++i) {
    const double t = static_cast<double>(i) * h;
    cumulative[i + 1] = cumulative[i] + arc_length(t, t + h);
    const Vector2d c = curve.position(t);
    const double w = cross(c, curve.derivative(t));
    twice_area += w;
    moment += c * w;
  }
  const Vector2d centroid = moment / (1.5 * twice_area);
  const double perimeter = cumulative[cells];

  std::vector<Vector2d> points(n);
  std::vector<Vector2d> normals(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double s = static_cast<double>(k) * perimeter / static_cast<double>(n);
    const auto above = std::upper_bound(cumulative.begin(), cumulative.end(), s);
    const std::size_t i = std::min<std::size_t>(above - cumulative.begin() - 1, cells - 1);
    const double t0 = static_cast<double>(i) * h;
    // Invert s(t) = s within the cell: linear guess, then Newton on the exact integral.
    double t = t0 + h * (s - cumulative[i]) / (cumulative[i + 1] - cumulative[i]);
    for (int iteration = 0; iteration < 8; ++iteration) {
      const double step = (cumulative[i] + arc_length(t0, t) - s) / speed(t);
      t = std::clamp(t - step, t0, t0 + h);
      if (std::abs(step) <= 1e-15 * (1.0 + t)) break;
    }
    points[k] = curve.position(t) - centroid;
    normals[k] = left_of(curve.derivative(t)).normalized();
  }
  return Object(std::move(points), std::move(normals), std::move(description));
}

// ---------------------------------------------------------------------------------
// Contour files.

// A contour read from a data file; lines[k] is the 1-based file line of vertex k.
struct FileContour {
  std::vector<Vector2d> points;
  std::vector<Vector2d> normals;  // point_file only
  std::vector<int> lines;
};

// Parses a whole token as a double (locale-independent; an optional leading '+').
// Overflow gives ±inf, underflow 0 or a subnormal; nullopt when it is not a number.
std::optional<double> parse_number(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (end != token.data() + token.size() || error == std::errc::invalid_argument) return {};
  if (error == std::errc::result_out_of_range)
    return std::strtod(std::string(token).c_str(), nullptr);
  return value;
}

// Reads the numeric rows of a data file, each exactly as many numbers as `layout` has
// words ("x y"), every one finite. Comments and blank lines are skipped.
std::vector<std::pair<int, std::vector<double>>> read_rows(const std::filesystem::path& file,
                                                           std::string_view layout, const StopToken& stop) {
  const std::string name = file.string();
  std::istringstream in(text::read_text_file(file, "object data file", std::uintmax_t{1} << 30, stop));

  const auto columns = static_cast<std::size_t>(std::count(layout.begin(), layout.end(), ' ') + 1);

  std::vector<std::pair<int, std::vector<double>>> rows;
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    if (line % 4096 == 0) text::stop_if_requested(stop, name);
    text = text.substr(0, text.find('#'));
    const auto first = text.find_first_not_of(" \t\r\f\v");
    if (first == std::string::npos) continue;
    text = text.substr(first, text.find_last_not_of(" \t\r\f\v") - first + 1);

    const std::string where = name + ":" + std::to_string(line) + ": ";
    std::istringstream words(text);
    std::vector<double> values;
    for (std::string word; words >> word;) {
      const std::optional<double> value = parse_number(word);
      if (!value || values.size() == columns)
        throw InputError(where + "expected " + std::to_string(columns) + " numbers \"" +
                         std::string(layout) + "\", got \"" + text + "\"");
      if (!std::isfinite(*value))
        throw InputError(where + "\"" + word + "\" is not a finite number");
      values.push_back(*value);
    }
    if (values.size() != columns)
      throw InputError(where + "expected " + std::to_string(columns) + " numbers \"" +
                       std::string(layout) + "\", got \"" + text + "\"");
    if (rows.size() == kMaxObjectPoints)
      throw InputError(where + "more than " + std::to_string(kMaxObjectPoints) + " vertices");
    rows.emplace_back(line, std::move(values));
  }
  if (in.bad()) throw InputError(name + ": read error");
  if (rows.empty()) throw InputError(name + ": no vertices (the file is empty or only comments)");
  return rows;
}

// Whether closed segments ab and cd share a point.
bool segments_intersect(const Vector2d& a, const Vector2d& b, const Vector2d& c,
                        const Vector2d& d) {
  const auto opposite = [](double x, double y) { return (x > 0 && y < 0) || (x < 0 && y > 0); };
  // For p collinear with segment qr: whether p lies on it.
  const auto within = [](const Vector2d& q, const Vector2d& r, const Vector2d& p) {
    return p.x() >= std::min(q.x(), r.x()) && p.x() <= std::max(q.x(), r.x()) &&
           p.y() >= std::min(q.y(), r.y()) && p.y() <= std::max(q.y(), r.y());
  };
  const double c_side = cross(b - a, c - a);
  const double d_side = cross(b - a, d - a);
  const double a_side = cross(d - c, a - c);
  const double b_side = cross(d - c, b - c);
  if (opposite(c_side, d_side) && opposite(a_side, b_side)) return true;
  return (c_side == 0 && within(a, b, c)) || (d_side == 0 && within(a, b, d)) ||
         (a_side == 0 && within(c, d, a)) || (b_side == 0 && within(c, d, b));
}

// Throws unless the contour is a simple polygon of non-zero area (see object.hpp).
void check_simple_polygon(const FileContour& contour, const std::string& name, const StopToken& stop) {
  const std::vector<Vector2d>& v = contour.points;
  const std::size_t n = v.size();
  const auto line = [&](std::size_t k) { return std::to_string(contour.lines[k]); };
  const auto at = [&](std::size_t k) { return name + ":" + line(k) + ": "; };
  if (n < 3)
    throw InputError(name + ": " + std::to_string(n) +
                     (n == 1 ? " vertex" : " vertices") + ": a polygon needs at least 3");

  // Consecutive vertices closer than 1e-9 of the contour's size are duplicates: their
  // edge has no usable direction (hence no normal).
  Eigen::AlignedBox2d bounds;
  for (const Vector2d& p : v) bounds.extend(p);
  const double too_close = 1e-9 * bounds.diagonal().norm();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t earlier = std::min(k, (k + 1) % n);
    const std::size_t later = std::max(k, (k + 1) % n);
    if ((v[earlier] - v[later]).norm() <= too_close)
      throw InputError(at(later) + "vertex " + format(v[later]) + " repeats the vertex of line " + line(earlier) +
                       (v[earlier] == v[later] ? "" : " within 1e-9 of the contour size") +
                       " (consecutive vertices must differ)");
  }

  std::size_t farthest = 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((v[k] - v[0]).squaredNorm() > (v[farthest] - v[0]).squaredNorm()) farthest = k;
  const Vector2d span = v[farthest] - v[0];
  const bool collinear = std::all_of(v.begin(), v.end(), [&](const Vector2d& p) {
    return std::abs(cross(p - v[0], span)) <= 1e-12 * span.squaredNorm();
  });
  if (collinear)
    throw InputError(name + ": the polygon has zero area (all vertices are collinear)");

  // Neighbouring edges meet at their shared vertex; they intersect only by doubling back.
  for (std::size_t k = 0; k < n; ++k) {
    const Vector2d in = v[k] - v[(k + n - 1) % n];
    const Vector2d out = v[(k + 1) % n] - v[k];
    if (cross(in, out) == 0 && in.dot(out) < 0)
      throw InputError(at(k) + "the polygon self-intersects: the edges from line " +
                       line((k + n - 1) % n) + " to line " + line(k) + " and from line " +
                       line(k) + " to line " + line((k + 1) % n) + " overlap (it doubles back)");
  }
  // Any other two edges must not touch (Shamos & Hoey's sweep, O(n log n)): the first
  // pair of edges to touch is, at some moment of a sweep from left to right, a pair of
  // neighbours in the order of the edges the sweep line crosses.
  struct Edge {
    Vector2d left, right;  // endpoints, lexicographically ordered by (x, y)
  };
  const auto before = [](const Vector2d& p, const Vector2d& q) { return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y()); };
  std::vector<Edge> edges(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vector2d& p = v[i];
    const Vector2d& q = v[(i + 1) % n];
    edges[i] = before(q, p) ? Edge{q, p} : Edge{p, q};
  }
  // Whether edge a lies below edge b where the sweep line crosses both: the later-starting
  // one's left endpoint against the other's line (its right endpoint where they share it).
  const auto below = [&](std::size_t a, std::size_t b) {
    if (a == b) return false;
    const bool a_later = !before(edges[a].left, edges[b].left);
    const Edge& early = edges[a_later ? b : a];
    const Edge& late = edges[a_later ? a : b];
    double side = cross(early.right - early.left, late.left - early.left);
    if (side == 0) side = cross(early.right - early.left, late.right - early.left);
    if (side == 0) return a < b;  // collinear: they overlap, which the neighbours' test finds
    return a_later ? side < 0 : side > 0;
  };
  const auto touch = [&](std::size_t a, std::size_t b) {
    const std::size_t i = std::min(a, b), j = std::max(a, b);
    if (j == i + 1 || (i == 0 && j == n - 1)) return;  // neighbours share a vertex
    if (segments_intersect(v[i], v[i + 1], v[j], v[(j + 1) % n]))
      throw InputError(at(i) + "the polygon self-intersects: the edge from line " + line(i) + " to line " +
                       line(i + 1) + " intersects the edge from line " + line(j) + " to line " + line((j + 1) % n));
  };
  // Events: each edge enters at its left endpoint and leaves at its right one; at one
  // point, entries come first, so that edges meeting there are compared.
  struct Event {
    std::size_t edge;
    bool enters;
  };
  std::vector<Event> events;
  events.reserve(2 * n);
  for (std::size_t i = 0; i < n; ++i) events.push_back({i, true}), events.push_back({i, false});
  const auto point = [&](const Event& e) { return e.enters ? edges[e.edge].left : edges[e.edge].right; };
  std::sort(events.begin(), events.end(), [&](const Event& x, const Event& y) {
    const Vector2d p = point(x), q = point(y);
    if (before(p, q) || before(q, p)) return before(p, q);
    return x.enters > y.enters;
  });
  // The edges the sweep line crosses, bottom to top. Each is erased by the iterator kept
  // at its entry: with floating point the order is not guaranteed transitive, and a
  // lookup by comparison could then miss.
  std::set<std::size_t, decltype(below)> crossing(below);
  std::vector<std::set<std::size_t, decltype(below)>::iterator> position(n, crossing.end());
  for (std::size_t k = 0; k < events.size(); ++k) {
    if (k % 4096 == 0) text::stop_if_requested(stop, name);
    const Event& e = events[k];
    if (e.enters) {
      const auto it = crossing.insert(e.edge).first;
      position[e.edge] = it;
      if (it != crossing.begin()) touch(*std::prev(it), e.edge);
      if (std::next(it) != crossing.end()) touch(e.edge, *std::next(it));
    } else {
      const auto it = position[e.edge];
      if (it != crossing.begin() && std::next(it) != crossing.end()) touch(*std::prev(it), *std::next(it));
      crossing.erase(it);
    }
  }

  double perimeter = 0.0;
  for (std::size_t k = 0; k < n; ++k) perimeter += (v[(k + 1) % n] - v[k]).norm();
  if (std::abs(signed_area(v)) <= 1e-12 * perimeter * perimeter)
    throw InputError(name + ": the polygon has zero area");
}

// Reads a polygon or point file into a simple, counter-clockwise contour whose area
// centroid is the origin. `layout` is "x y" or "x y nx ny".
FileContour read_contour(const std::filesystem::path& file, std::string_view layout, const StopToken& stop) {
  const std::string name = file.string();
  FileContour contour;
  Eigen::AlignedBox2d bounds;
  for (auto& [line, values] : read_rows(file, layout, stop)) {
    if (std::max(std::abs(values[0]), std::abs(values[1])) > kLargestLength)
      throw InputError(name + ":" + std::to_string(line) + ": vertex " + format(Vector2d(values[0], values[1])) +
                       " is beyond 1e100 in magnitude" + kRescale);
    contour.lines.push_back(line);
    contour.points.emplace_back(values[0], values[1]);
    bounds.extend(contour.points.back());
    if (values.size() == 4) {
      const Vector2d normal(values[2], values[3]);
      if (normal.norm() == 0)
        throw InputError(name + ":" + std::to_string(line) + ": zero-length normal " +
                         format(normal));
      contour.normals.push_back(normal.normalized());
    }
  }
  if (!contour.points.empty() && bounds.sizes().maxCoeff() < kSmallestLength)
    throw InputError(name + ": the contour spans only " + format(bounds.sizes()) + ", less than 1e-100" + kRescale);
  if (contour.points.size() > 1 && contour.points.back() == contour.points.front()) {
    contour.points.pop_back();
    contour.lines.pop_back();
    if (!contour.normals.empty()) contour.normals.pop_back();
  }
  check_simple_polygon(contour, name, stop);

  if (signed_area(contour.points) < 0) {
    std::reverse(contour.points.begin() + 1, contour.points.end());
    std::reverse(contour.lines.begin() + 1, contour.lines.end());
    if (!contour.normals.empty()) std::reverse(contour.normals.begin() + 1, contour.normals.end());
  }
  const Vector2d centroid = area_centroid(contour.points);
  for (Vector2d& p : contour.points) p -= centroid;
  return contour;
}

// ---------------------------------------------------------------------------------
// Specs.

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
  };
  return all;
}

// "<origin>: [object] "
std::string section(const ObjectSpec& spec) {
  return (spec.origin.empty() ? "" : spec.origin + ": ") + "[object] ";
}

void require_length(const ObjectSpec& spec, std::string_view key, double value) {
  if (!(std::isfinite(value) && value > 0))
    throw InputError(section(spec) + std::string(key) + " = " + format(value) +
                     ": expected a finite length > 0");
  if (value > kLargestLength || value < kSmallestLength)
    throw InputError(section(spec) + std::string(key) + " = " + format(value) +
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

  require_length(spec, "thickness", spec.thickness);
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
      throw InputError(section(spec) + "eps = " + format(spec.eps) + ": expected 0 <= eps < 1");
    if (spec.m < 1)
      throw InputError(section(spec) + "m = " + std::to_string(spec.m) +
                       ": expected a number of lobes >= 1");
  } else if (spec.file.empty()) {
    throw InputError(section(spec) + "file is required for shape " + spec.shape);
  }
}

}  // namespace

Object::Object(std::vector<Eigen::Vector2d> points, std::vector<Eigen::Vector2d> normals,
               std::string description)
    : points_(std::move(points)),
      normals_(std::move(normals)),
      description_(std::move(description)) {
  const std::string where = "object \"" + description_ + "\": ";
  if (points_.size() != normals_.size())
    throw InputError(where + std::to_string(points_.size()) + " points but " +
                     std::to_string(normals_.size()) + " normals: expected one normal per point");
  if (points_.size() < 3)
    throw InputError(where + std::to_string(points_.size()) + " points: expected at least 3");
  constexpr double unit_tolerance = 1e-6;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (!points_[k].allFinite() || !normals_[k].allFinite())
      throw InputError(where + "point " + std::to_string(k) + " " + format(points_[k]) +
                       " or its normal " + format(normals_[k]) + " is not finite");
    const double length = normals_[k].norm();
    if (std::abs(length - 1.0) > unit_tolerance)
      throw InputError(where + "normal " + std::to_string(k) + " " + format(normals_[k]) +
                       " has length " + format(length) + ": expected a unit vector");
    normals_[k] /= length;
    torque_scale_ = std::max(torque_scale_, points_[k].norm());
  }
  if (!(torque_scale_ > 0))
    throw InputError(where + "every point is at the origin: expected a contour around it");
}

Object make_object(const ObjectSpec& spec, const StopToken& stop) {
  validate(spec);
  const std::string n_points = ", " + std::to_string(spec.points) + " points";

  if (spec.shape == "rectangle") {
    const double x = 0.5 * spec.width;
    const double y = 0.5 * spec.height;
    return resample_polygon(
        {{-x, -y}, {x, -y}, {x, y}, {-x, y}}, spec.points,
        "rectangle " + format(spec.width) + " x " + format(spec.height) + n_points);
  }
  if (spec.shape == "trapezium") {
    const double y = 0.5 * spec.height;
    std::vector<Vector2d> vertices = {{-0.5 * spec.bottom, -y}, {0.5 * spec.bottom, -y},
                                      {0.5 * spec.top, y}, {-0.5 * spec.top, y}};
    const Vector2d centroid = area_centroid(vertices);
    for (Vector2d& v : vertices) v -= centroid;
    return resample_polygon(vertices, spec.points,
                            "trapezium bottom " + format(spec.bottom) + ", top " +
                                format(spec.top) + ", height " + format(spec.height) + n_points);
  }
  if (spec.shape == "ellipse") {
    const double a = spec.a;
    const double b = spec.b;
    const SmoothCurve ellipse{
        [=](double t) { return Vector2d(a * std::cos(t), b * std::sin(t)); },
        [=](double t) { return Vector2d(-a * std::sin(t), b * std::cos(t)); }};
    return resample_smooth(ellipse, spec.points,
                           "ellipse " + format(a) + " x " + format(b) + " (semi-axes)" + n_points);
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
                           "star scale " + format(spec.scale) + ", p " + format(spec.p) + ", eps " +
                               format(spec.eps) + ", m " + std::to_string(spec.m) + n_points);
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

}  // namespace reachgrasp
