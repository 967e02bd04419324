// Contour files (contour_file.hpp): numeric rows, the simple-polygon check (a sweep),
// orientation and centring.

#include "contour_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "reachgrasp/contour.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/object_spec.hpp"
#include "text.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector2d;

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

// Throws unless the contour is a simple polygon of non-zero area (see object_spec.hpp).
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
      throw InputError(at(later) + "vertex " + format_vector(v[later]) + " repeats the vertex of line " + line(earlier) +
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

}  // namespace

FileContour read_contour(const std::filesystem::path& file, std::string_view layout, const StopToken& stop) {
  const std::string name = file.string();
  FileContour contour;
  Eigen::AlignedBox2d bounds;
  for (auto& [line, values] : read_rows(file, layout, stop)) {
    if (std::max(std::abs(values[0]), std::abs(values[1])) > kLargestLength)
      throw InputError(name + ":" + std::to_string(line) + ": vertex " + format_vector(Vector2d(values[0], values[1])) +
                       " is beyond 1e100 in magnitude" + kRescale);
    contour.lines.push_back(line);
    contour.points.emplace_back(values[0], values[1]);
    bounds.extend(contour.points.back());
    if (values.size() == 4) {
      const Vector2d normal(values[2], values[3]);
      if (normal.norm() == 0)
        throw InputError(name + ":" + std::to_string(line) + ": zero-length normal " +
                         format_vector(normal));
      contour.normals.push_back(normal.normalized());
    }
  }
  if (!contour.points.empty() && bounds.sizes().maxCoeff() < kSmallestLength)
    throw InputError(name + ": the contour spans only " + format_vector(bounds.sizes()) + ", less than 1e-100" + kRescale);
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

}  // namespace reachgrasp
