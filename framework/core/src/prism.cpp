#include "reachgrasp/prism.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reachgrasp/contour.hpp"
#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/shape_distance.hpp"

namespace reachgrasp {
namespace {

constexpr std::uint32_t kLeafEdges = 4;
constexpr int kSearchStack = 64;        // > depth of the tree for any 32-bit edge count
constexpr int kCrossingCapacity = 32;   // crossings held at once; more are read in chunks
constexpr int kIntervalStack = 128;
constexpr int kMaxProbes = 4096;        // per inside interval of a segment
constexpr double kDepthTolerance = 1e-7;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kUnknown = std::numeric_limits<std::uint32_t>::max();  // a Probe not yet searched,
constexpr double kFar = 1e300;                                                  // with this distance

double squared_distance_to_rectangle(const Eigen::Vector2d& u, const Eigen::Vector2d& lower,
                                     const Eigen::Vector2d& upper) {
  return (lower - u).cwiseMax(u - upper).cwiseMax(0.0).squaredNorm();
}

// Narrows [from, to] to the parameters t where |az + t (bz − az)| <= h; false when empty.
bool clip_to_slab(double az, double bz, double h, double& from, double& to) {
  const double dz = bz - az;
  if (dz == 0.0) return std::abs(az) <= h;
  const double t0 = (-h - az) / dz, t1 = (h - az) / dz;
  from = std::max(from, std::min(t0, t1));
  to = std::min(to, std::max(t0, t1));
  return from <= to;
}

// max over τ in [0, 1] of min_i (left_i + τ (right_i − left_i)), and its τ: a concave
// piecewise-linear function, largest at an end or where two lines cross.
double max_of_lower_envelope(const std::array<double, 4>& left, const std::array<double, 4>& right, double& at) {
  double best = -kInfinity;
  const auto consider = [&](double tau) {
    double value = kInfinity;
    for (int i = 0; i < 4; ++i) value = std::min(value, left[i] + tau * (right[i] - left[i]));
    if (value > best) best = value, at = tau;
  };
  consider(0.0), consider(1.0);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if ((left[i] < left[j]) != (right[i] < right[j]))
        consider((left[i] - left[j]) / ((left[i] - left[j]) - (right[i] - right[j])));
  return best;
}

// Danskin's theorem for F(v) = min over t of f(a + t (b − a) + v) at its minimiser t, given
// gradient(t), the unit gradient of f: where f has a kink at t (decreasing along the
// segment just before, increasing just after), the gradient of F is the combination of
// the one-sided gradients that is orthogonal to the segment; elsewhere gradient(t).
template <class Gradient>
void kink_gradient(const Gradient& gradient, const Eigen::Vector3d& along, double t, Prism::Distance& out) {
  constexpr double kStep = 1e-5;  // in t; the minimiser is known to ~1e-7 / |b − a|
  const Eigen::Vector3d before = gradient(std::max(t - kStep, 0.0)), after = gradient(std::min(t + kStep, 1.0));
  const double down = before.dot(along), up = after.dot(along);
  if (!(down < 0.0 && up > 0.0)) return;
  const Eigen::Vector3d combined = (up * before - down * after) / (up - down);
  out.slope = combined.norm();
  if (out.slope > 0.0) out.direction = combined / out.slope;
}

// The ring without the vertices that lie on the segment between their kept neighbours
// (to within 1e-12 of the contour's extent: the rounding of points spaced along a
// straight side): the same solid with fewer edges (a 1000-point rectangle has 4). Linear
// time: each run of vertices that are straight between their neighbours is checked
// once against the chord of the corners around it, and kept whole if it bends.
std::vector<Eigen::Vector2d> drop_collinear_vertices(std::vector<Eigen::Vector2d> ring) {
  const std::size_t n = ring.size();
  double extent = 0.0;
  for (const Eigen::Vector2d& v : ring) extent = std::max(extent, v.cwiseAbs().maxCoeff());
  const double tolerance = 1e-12 * extent;
  const auto on_segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& x) {
    const Eigen::Vector2d d = b - a, w = x - a;
    const double length = d.norm();
    if (length == 0.0) return false;
    const double along = w.dot(d) / length;
    return std::abs(cross(d, w)) / length <= tolerance && along >= 0.0 && along <= length;
  };
  std::vector<bool> straight(n);
  std::size_t corner = n;
  for (std::size_t i = 0; i < n; ++i) {
    straight[i] = on_segment(ring[(i + n - 1) % n], ring[(i + 1) % n], ring[i]);
    if (!straight[i] && corner == n) corner = i;
  }
  if (corner == n) return ring;  // no corner at all: leave it to the area check
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t step = 0, from = corner; step < n;) {
    kept.push_back(ring[from]);
    std::size_t to = (from + 1) % n, run = 0;
    for (; straight[to]; to = (to + 1) % n) ++run;
    bool merge = true;
    for (std::size_t k = 1; k <= run && merge; ++k) merge = on_segment(ring[from], ring[to], ring[(from + k) % n]);
    if (!merge)
      for (std::size_t k = 1; k <= run; ++k) kept.push_back(ring[(from + k) % n]);
    step += run + 1;
    from = to;
  }
  return kept.size() >= 3 ? kept : ring;
}

}  // namespace

struct Prism::Crossings {
  int before = 0;          // crossings at t < from
  int count = 0;           // stored below: the smallest crossings in [from, to], ascending
  bool truncated = false;  // there were more than kCrossingCapacity in [from, to]
  std::array<Probe, kCrossingCapacity> at;  // on the contour: distance 0, the crossed edge
};

Prism::Prism(std::vector<Eigen::Vector2d> contour, double thickness)
    : contour_(std::move(contour)), half_thickness_(0.5 * thickness) {
  if (!std::isfinite(thickness) || thickness <= 0.0)
    throw std::invalid_argument("Prism: the thickness must be finite and > 0");
  std::vector<Eigen::Vector2d> ring;
  for (const Eigen::Vector2d& vertex : contour_) {
    if (!vertex.allFinite()) throw std::invalid_argument("Prism: contour vertices must be finite");
    if (ring.empty() || vertex != ring.back()) ring.push_back(vertex);
  }
  while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
  if (ring.size() < 3) throw std::invalid_argument("Prism: the contour needs at least 3 distinct vertices");
  if (ring.size() >= (std::size_t{1} << 31)) throw std::invalid_argument("Prism: too many contour vertices");
  ring = drop_collinear_vertices(std::move(ring));
  const std::size_t n = ring.size();
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice_area += cross(ring[i], ring[(i + 1) % n]);
  if (!std::isfinite(twice_area) || twice_area == 0.0) throw std::invalid_argument("Prism: the contour has no area");
  edges_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& end = ring[(i + 1) % n];
    const Eigen::Vector2d d = end - ring[i], normal = std::copysign(1.0, twice_area) * Eigen::Vector2d(d.y(), -d.x());
    edges_.push_back({ring[i], end, normal / d.norm(), 1.0 / d.squaredNorm()});
  }
  build(0, static_cast<std::uint32_t>(n));
  lower_ << nodes_[0].lower, -half_thickness_;
  upper_ << nodes_[0].upper, half_thickness_;
}

std::uint32_t Prism::build(std::uint32_t begin, std::uint32_t end) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  Node node{edges_[begin].start, edges_[begin].start, begin, end, 0};
  for (std::uint32_t i = begin; i < end; ++i) {
    node.lower = node.lower.cwiseMin(edges_[i].start).cwiseMin(edges_[i].end);
    node.upper = node.upper.cwiseMax(edges_[i].start).cwiseMax(edges_[i].end);
  }
  nodes_.push_back(node);
  if (end - begin > kLeafEdges) {
    build(begin, begin + (end - begin) / 2);
    const std::uint32_t second = build(begin + (end - begin) / 2, end);
    nodes_[index].second_child = second;
  }
  return index;
}

// Depth-first over the nodes whose bound(node) < limit(), the lower-bound child first;
// leaf(node) on each leaf reached. limit() may shrink as leaves are seen.
template <class Bound, class Limit, class Leaf>
void Prism::search(const Bound& bound, const Limit& limit, const Leaf& leaf) const {
  struct Entry { std::uint32_t node; double key; };
  std::array<Entry, kSearchStack> stack;
  int size = 0;
  stack[size++] = {0, bound(nodes_[0])};
  while (size > 0) {
    const Entry entry = stack[--size];
    if (!(entry.key < limit())) continue;
    const Node& node = nodes_[entry.node];
    if (node.second_child == 0) {
      leaf(node);
      continue;
    }
    Entry near{entry.node + 1, bound(nodes_[entry.node + 1])}, far{node.second_child, bound(nodes_[node.second_child])};
    if (far.key < near.key) std::swap(near, far);
    if (far.key < limit()) stack[size++] = far;
    if (near.key < limit()) stack[size++] = near;
  }
}

Prism::Nearest Prism::nearest(const Eigen::Vector2d& u) const {
  Nearest best{kInfinity, 0, 0.0};  // squared distance during the search
  search([&](const Node& node) { return squared_distance_to_rectangle(u, node.lower, node.upper); },
         [&] { return best.distance; },
         [&](const Node& leaf) {
           for (std::uint32_t i = leaf.begin; i < leaf.end; ++i) {
             const Edge& edge = edges_[i];
             const Eigen::Vector2d d = edge.end - edge.start, w = u - edge.start;
             const double s = std::clamp(w.dot(d) * edge.inverse_squared_length, 0.0, 1.0);
             const double squared = (w - s * d).squaredNorm();
             if (squared < best.distance) best = {squared, i, s};
           }
         });
  best.distance = std::sqrt(best.distance);
  return best;
}

Prism::Distance Prism::point(const Eigen::Vector3d& x) const {
  const Eigen::Vector2d u = x.head<2>();
  const Nearest near = nearest(u);
  const Edge& edge = edges_[near.edge];
  const Eigen::Vector2d away = u - (edge.start + near.parameter * (edge.end - edge.start));
  // The outward normal of the nearest feature: the edge's, or at a vertex the normalised
  // sum of its two edges' (the pseudo-normal, whose side gives inside/outside exactly).
  const auto n = static_cast<std::uint32_t>(edges_.size());
  Eigen::Vector2d normal = edge.outward_normal;
  if (near.parameter == 0.0) normal += edges_[near.edge == 0 ? n - 1 : near.edge - 1].outward_normal;
  if (near.parameter == 1.0) normal += edges_[near.edge + 1 == n ? 0 : near.edge + 1].outward_normal;
  normal = normal.norm() > 0.0 ? Eigen::Vector2d(normal.normalized()) : edge.outward_normal;
  const bool inside = away.dot(normal) <= 0.0;
  // The unit gradient of the 2-D signed distance (outward).
  const Eigen::Vector2d outward =
      near.distance > 0.0 ? Eigen::Vector2d((inside ? -away : away) / near.distance) : normal;
  const double over = std::abs(x.z()) - half_thickness_, up = x.z() < 0.0 ? -1.0 : 1.0;
  if (inside && over >= -near.distance) return {over, x, Eigen::Vector3d(0.0, 0.0, up)};
  if (inside) return {-near.distance, x, Eigen::Vector3d(outward.x(), outward.y(), 0.0)};
  if (over <= 0.0) return {near.distance, x, Eigen::Vector3d(outward.x(), outward.y(), 0.0)};
  const double distance = std::hypot(near.distance, over);
  return {distance, x, Eigen::Vector3d(outward.x() * near.distance, outward.y() * near.distance, up * over) / distance};
}

// Crossings of the line origin + t·direction with the contour. A vertex is on the "left"
// side when cross(direction, vertex − origin) >= 0, and an edge crosses when its ends are
// on different sides: one rule for every vertex, so the parity of the crossings before t
// is exactly whether the line point at t is inside. Node pruning uses the same side
// function at the rectangle's extreme corners (it is monotone in each coordinate, also
// in floating point), so no crossing edge is ever pruned.
void Prism::crossings(const Eigen::Vector2d& origin, const Eigen::Vector2d& direction, double from, double to,
                      Crossings& out) const {
  out.before = out.count = 0;
  out.truncated = false;
  const auto n = static_cast<std::uint32_t>(edges_.size());
  const double squared_length = direction.squaredNorm();
  const auto side = [&](double x, double y) {
    return direction.x() * (y - origin.y()) - direction.y() * (x - origin.x());
  };
  const auto record = [&](double t, std::uint32_t edge) {
    if (t < from) ++out.before;
    if (t < from || t > to) return;
    if (out.count == kCrossingCapacity) {
      out.truncated = true;
      if (t >= out.at[kCrossingCapacity - 1].t) return;
      --out.count;
    }
    int k = out.count++;
    for (; k > 0 && out.at[k - 1].t > t; --k) out.at[k] = out.at[k - 1];
    out.at[k] = {t, 0.0, edge};
  };
  search(
      [&](const Node& node) {
        const bool x_low = direction.y() >= 0.0, y_high = direction.x() >= 0.0;
        const double most = side(x_low ? node.lower.x() : node.upper.x(), y_high ? node.upper.y() : node.lower.y());
        const double least = side(x_low ? node.upper.x() : node.lower.x(), y_high ? node.lower.y() : node.upper.y());
        // Beyond `to` by far more than the rounding of t: nothing there is recorded.
        const double nearest_along = (Eigen::Vector2d(direction.x() >= 0.0 ? node.lower.x() : node.upper.x(),
                                                      direction.y() >= 0.0 ? node.lower.y() : node.upper.y()) -
                                      origin).dot(direction) / squared_length;
        const bool beyond = nearest_along > to + 1e-9 * (1.0 + std::abs(nearest_along));
        return most < 0.0 || least >= 0.0 || beyond ? kInfinity : 0.0;
      },
      [] { return 1.0; },
      [&](const Node& leaf) {
        std::array<double, kLeafEdges + 1> sides;
        for (std::uint32_t k = leaf.begin; k <= leaf.end; ++k) {
          const Eigen::Vector2d& vertex = edges_[k == n ? 0 : k].start;
          sides[k - leaf.begin] = side(vertex.x(), vertex.y());
        }
        for (std::uint32_t i = leaf.begin; i < leaf.end; ++i) {
          const double s0 = sides[i - leaf.begin], s1 = sides[i + 1 - leaf.begin];
          if ((s0 >= 0.0) == (s1 >= 0.0)) continue;
          const double along0 = (edges_[i].start - origin).dot(direction);
          const double along1 = (edges_[i].end - origin).dot(direction);
          record((along0 + s0 / (s0 - s1) * (along1 - along0)) / squared_length, i);
        }
      });
}

bool Prism::deepest_point(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double& depth,
                          double& parameter) const {
  double from = 0.0, to = 1.0;
  if (!clip_to_slab(a.z(), b.z(), half_thickness_, from, to)) return false;
  const Eigen::Vector2d origin = a.head<2>(), direction = (b - a).head<2>();
  const Eigen::Vector2d first = origin + from * direction, last = origin + to * direction;
  if ((first.cwiseMin(last).array() > nodes_[0].upper.array()).any() ||
      (first.cwiseMax(last).array() < nodes_[0].lower.array()).any())
    return false;
  if (direction.norm() <= 1e-12 * (1.0 + origin.cwiseAbs().maxCoeff())) {  // vertical: one 2-D point
    if (point({origin.x(), origin.y(), 0.0}).distance > 0.0) return false;
    deepest_in_interval(a, b, {from, kFar, kUnknown}, {to, kFar, kUnknown}, depth, parameter);
    return true;
  }
  Crossings found;
  crossings(origin, direction, from, to, found);
  bool inside = found.before % 2 == 1;
  if (!inside && found.count == 0) return false;
  Probe start{from, kFar, kUnknown};
  for (;;) {
    int usable = found.count;  // a truncated list ends where unread crossings may tie with it
    if (found.truncated)
      while (usable > 1 && found.at[usable - 1].t == found.at[found.count - 1].t) --usable;
    for (int k = 0; k < usable; ++k) {
      if (inside) deepest_in_interval(a, b, start, found.at[k], depth, parameter);
      inside = !inside;
      start = found.at[k];
    }
    if (!found.truncated) break;
    crossings(origin, direction, found.at[found.count - 1].t, to, found);
  }
  if (inside) deepest_in_interval(a, b, start, {to, kFar, kUnknown}, depth, parameter);
  return true;
}

// Branch and bound for max over t in [from, to] of F(t) = min(m(t), h − |z(t)|), m the
// distance from the segment's 2-D point to the contour (the whole interval is inside P).
// On [l, r], with e_l, e_r the nearest edges at the ends, F <= the distance to e_l and to
// e_r, each convex in t hence below its chord, and F <= both lines of h − |z|: the
// maximum of the lowest of these four lines bounds F there, and is tight when the deepest
// point lies between two edges seen at its ends. An end is a crossing (distance 0, its
// edge) or a slab end (edge kUnknown, searched). Raises depth/parameter to the best F.
void Prism::deepest_in_interval(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Probe from, Probe to,
                                double& depth, double& parameter) const {
  struct Interval { Probe left, right; double bound, peak; };
  const Eigen::Vector2d origin = a.head<2>(), direction = (b - a).head<2>();
  const double h = half_thickness_, az = a.z(), dz = b.z() - a.z();
  const auto seen = [&](const Probe& probe) {
    const double value = std::min(probe.distance, h - std::abs(az + probe.t * dz));
    if (value > depth) depth = value, parameter = probe.t;
    return probe;
  };
  const auto search_at = [&](double t) {
    const Nearest near = nearest(origin + t * direction);
    return seen({t, near.distance, near.edge});
  };
  const auto envelope = [&](const Probe& left, const Probe& right, double distance_left, double distance_right) {
    const double z_left = az + left.t * dz, z_right = az + right.t * dz;
    double tau = 0.0;
    const double bound = max_of_lower_envelope({left.distance, distance_left, h - z_left, h + z_left},
                                               {distance_right, right.distance, h - z_right, h + z_right}, tau);
    return Interval{left, right, bound, left.t + tau * (right.t - left.t)};
  };
  const auto edge_distance = [&](std::uint32_t i, double t) {
    const Eigen::Vector2d d = edges_[i].end - edges_[i].start, w = origin + t * direction - edges_[i].start;
    return (w - std::clamp(w.dot(d) * edges_[i].inverse_squared_length, 0.0, 1.0) * d).norm();
  };
  const auto bounded = [&](const Probe& left, const Probe& right) {
    return envelope(left, right, edge_distance(right.edge, left.t), edge_distance(left.edge, right.t));
  };
  // Before any search: m grows by at most |direction| per unit t from a crossing end.
  const double rise = direction.norm() * (to.t - from.t);
  if (envelope(from, to, to.distance + rise, from.distance + rise).bound <= depth + kDepthTolerance) return;
  std::array<Interval, kIntervalStack> stack;
  int size = 0, probes = 0;
  stack[size++] = bounded(from.edge == kUnknown ? search_at(from.t) : seen(from),
                          to.edge == kUnknown ? search_at(to.t) : seen(to));
  while (size > 0 && ++probes < kMaxProbes) {
    const Interval interval = stack[--size];
    const double width = interval.right.t - interval.left.t;
    if (interval.bound <= depth + kDepthTolerance || width <= 1e-15) continue;
    const Probe middle =
        search_at(std::clamp(interval.peak, interval.left.t + 0.25 * width, interval.right.t - 0.25 * width));
    Interval low = bounded(interval.left, middle), high = bounded(middle, interval.right);
    if (low.bound > high.bound) std::swap(low, high);
    for (const Interval& child : {low, high})
      if (child.bound > depth + kDepthTolerance && size < kIntervalStack) stack[size++] = child;
  }
}

// The segment does not meet the prism: the closest pair has an end of the segment, or a
// prism edge (vertical at a vertex, a contour edge at z = ±h), or both. Only pairs nearer
// than the cutoff are looked for.
Prism::Distance Prism::separated_segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double cutoff) const {
  Distance best = point(a);
  if (const Distance at_b = point(b); at_b.distance < best.distance) best = at_b;
  const bool beyond_ends = best.distance >= cutoff;
  if (beyond_ends) best.distance = cutoff;
  const double h = half_thickness_;
  const Eigen::Vector3d low = a.cwiseMin(b), high = a.cwiseMax(b);
  const double gap_z = std::max({-h - high.z(), low.z() - h, 0.0});
  const Eigen::Vector2d direction = (b - a).head<2>();
  const double length = direction.norm();
  const Eigen::Vector2d across =
      length > 0.0 ? Eigen::Vector2d(Eigen::Vector2d(-direction.y(), direction.x()) / length) : Eigen::Vector2d::Zero();
  const double offset = across.dot(a.head<2>());
  const bool top = high.z() >= 0.0, bottom = low.z() < 0.0;  // the other cap is never nearer
  const auto consider = [&](const Eigen::Vector2d& p, double pz, const Eigen::Vector2d& q, double qz) {
    const SegmentPair pair = segment_segment(a, b, {p.x(), p.y(), pz}, {q.x(), q.y(), qz});
    if (pair.distance < best.distance)
      best = {pair.distance, pair.on_first, (pair.on_first - pair.on_second) / pair.distance};
  };
  search(
      [&](const Node& node) {  // the segment's rectangle and the normal to it in the plane
        const Eigen::Vector2d gap = (node.lower - high.head<2>()).cwiseMax(low.head<2>() - node.upper).cwiseMax(0.0);
        const Eigen::Vector2d centre = 0.5 * (node.lower + node.upper), half = 0.5 * (node.upper - node.lower);
        const double gap_across = std::max(std::abs(across.dot(centre) - offset) - across.cwiseAbs().dot(half), 0.0);
        return std::max(gap.squaredNorm(), gap_across * gap_across) + gap_z * gap_z;
      },
      [&] { return best.distance * best.distance; },
      [&](const Node& leaf) {
        for (std::uint32_t i = leaf.begin; i < leaf.end; ++i) {
          const Edge& edge = edges_[i];
          consider(edge.start, -h, edge.start, h);
          if (top) consider(edge.start, h, edge.end, h);
          if (bottom) consider(edge.start, -h, edge.end, -h);
        }
      });
  if (beyond_ends && best.distance >= cutoff) return {kInfinity, a, Eigen::Vector3d::UnitZ()};
  if (!best.direction.allFinite()) best.direction = point(best.witness).direction;  // touching
  return best;
}

Prism::Distance Prism::segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double cutoff) const {
  if (a == b) {
    const Distance at = point(a);
    return at.distance < cutoff ? at : Distance{kInfinity, a, Eigen::Vector3d::UnitZ()};
  }
  double depth = -kInfinity, parameter = 0.0;
  if (!deepest_point(a, b, depth, parameter)) return separated_segment(a, b, cutoff);
  const Eigen::Vector3d witness = a + parameter * (b - a);
  Distance out{-std::max(depth, 0.0), witness, point(witness).direction};
  kink_gradient([&](double t) { return point(a + t * (b - a)).direction; }, b - a, parameter, out);
  return out;
}

// The state of a box query, or of a convex body's, in the object frame: then centre,
// rotation and half_extents are a box that holds the body, and its own segment query
// stands in for segment_box.
struct Prism::BoxSearch {
  Eigen::Vector3d centre, half_extents;
  Eigen::Matrix3d rotation;
  const ConvexBody* convex = nullptr;
  const BodyPose* pose = nullptr;
  bool meets = false, deepest_on_box_segment = false;  // if so, on the segment [start, end] of the box:
  Eigen::Vector3d start = Eigen::Vector3d::Zero(), end = Eigen::Vector3d::Zero();
  double depth = -kInfinity, separation = kInfinity, parameter = 0.0;
  Distance deepest{0.0, centre, Eigen::Vector3d::UnitZ()}, nearest{kInfinity, centre, Eigen::Vector3d::UnitZ()};
};

// The prism's edges against the box (depth or distance): over the nodes nearer than the
// best separation, or overlapping once met.
void Prism::box_against_prism_edges(BoxSearch& s) const {
  const double h = half_thickness_;
  const Eigen::Matrix3d absolute = s.rotation.cwiseAbs();
  const Eigen::Vector3d reach = absolute * s.half_extents;  // half extents of the box's bounding box
  const Eigen::Vector3d up(0.0, 0.0, 2.0 * h), rise = s.rotation.transpose() * up;
  const auto prism_edge = [&](const Eigen::Vector3d& start, const Eigen::Vector3d& end,
                              const Eigen::Vector3d& start_local, const Eigen::Vector3d& end_local) {
    // First the gap between the box and the edge's bounding box, both in the box frame.
    const double gap = (start_local.cwiseMin(end_local) - s.half_extents)
                           .cwiseMax(-s.half_extents - start_local.cwiseMax(end_local)).cwiseMax(0.0).squaredNorm();
    if (gap > 0.0 && (s.meets || gap >= s.separation * s.separation)) return;
    const SegmentBox r = s.convex ? s.convex->segment(*s.pose, start, end)
                                  : segment_box(start, end, s.centre, s.rotation, s.half_extents);
    if (r.distance <= 0.0) {  // moving the box by v moves the point by −v in the box
      s.meets = true;
      if (-r.distance > s.depth) s.depth = -r.distance, s.deepest = {r.distance, r.on_segment, -r.direction, r.slope};
    } else if (r.distance < s.separation) {
      s.separation = r.distance, s.nearest = {r.distance, r.on_box, -r.direction};
    }
  };
  search(
      [&](const Node& node) {  // separating axes: the world's and the box's
        const Eigen::Vector3d half(0.5 * (node.upper.x() - node.lower.x()), 0.5 * (node.upper.y() - node.lower.y()), h);
        const Eigen::Vector3d offset = s.centre - Eigen::Vector3d(0.5 * (node.upper.x() + node.lower.x()),
                                                                  0.5 * (node.upper.y() + node.lower.y()), 0.0);
        const Eigen::Vector3d world = (offset.cwiseAbs() - reach - half).cwiseMax(0.0);
        const Eigen::Vector3d own =
            ((s.rotation.transpose() * offset).cwiseAbs() - s.half_extents - absolute.transpose() * half).cwiseMax(0.0);
        return std::max(world.squaredNorm(), own.squaredNorm());
      },
      [&] { return s.meets ? std::numeric_limits<double>::min() : s.separation * s.separation; },
      [&](const Node& leaf) {
        const auto low = [&](const Eigen::Vector2d& v) { return Eigen::Vector3d(v.x(), v.y(), -h); };
        Eigen::Vector3d start_local = s.rotation.transpose() * (low(edges_[leaf.begin].start) - s.centre);
        for (std::uint32_t i = leaf.begin; i < leaf.end; ++i) {
          const Edge& edge = edges_[i];
          const Eigen::Vector3d start = low(edge.start), end = low(edge.end);
          const Eigen::Vector3d end_local = s.rotation.transpose() * (end - s.centre);
          prism_edge(start, start + up, start_local, start_local + rise);
          prism_edge(start + up, end + up, start_local + rise, end_local + rise);
          prism_edge(start, end, start_local, end_local);
          start_local = end_local;
        }
      });
}

// The prism's edges against the polytope, then the polytope's segments (`segments` calls
// its visitor with each segment's ends and whether it only deepens a meeting, until the
// visitor says to stop) against the prism, then — separated — its vertices against the
// prism's faces.
template <class Segments, class Vertices>
Prism::Distance Prism::polytope(BoxSearch& s, const Segments& segments, const Vertices& vertices) const {
  const double h = half_thickness_;
  box_against_prism_edges(s);
  segments([&](const Eigen::Vector3d& start, const Eigen::Vector3d& end, bool deepens_only) {
    if (deepens_only && !s.meets) return false;  // the axes only deepen a meeting
    const double previous = s.depth, z0 = start.z(), z1 = end.z();
    const double ceiling = h - ((z0 < 0.0) != (z1 < 0.0) ? 0.0 : std::min(std::abs(z0), std::abs(z1)));
    if (s.meets && ceiling <= s.depth + kDepthTolerance) return true;  // its depth is at most h − min |z|
    double t = 0.0;
    if (!deepest_point(start, end, s.depth, t)) return true;
    s.meets = true;
    if (s.depth > previous) s.deepest_on_box_segment = true, s.start = start, s.end = end, s.parameter = t;
    return true;
  });
  if (s.meets) {
    s.deepest.distance = -std::max(s.depth, 0.0);
    if (s.deepest_on_box_segment) {
      s.deepest.witness = s.start + s.parameter * (s.end - s.start);
      s.deepest.direction = point(s.deepest.witness).direction, s.deepest.slope = 1.0;
      const auto gradient = [&](double t) { return point(s.start + t * (s.end - s.start)).direction; };
      kink_gradient(gradient, s.end - s.start, s.parameter, s.deepest);
    }
    return s.deepest;
  }
  // Separated: the vertices against the prism's faces complete the closest pairs.
  vertices([&](const Eigen::Vector3d& corner) {
    const double over = std::max(std::abs(corner.z()) - h, 0.0);  // with the gap to the contour's rectangle,
    const double squared_gap = squared_distance_to_rectangle(corner.head<2>(), nodes_[0].lower, nodes_[0].upper);
    if (squared_gap + over * over >= s.separation * s.separation) return;  // a bound on its distance
    if (const Distance at = point(corner); at.distance < s.separation) s.separation = at.distance, s.nearest = at;
  });
  return s.nearest;
}

Prism::Distance Prism::box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& half_extents, double) const {
  BoxSearch s{centre, half_extents, rotation};
  std::array<Eigen::Vector3d, 8> corners;
  for (int k = 0; k < 8; ++k)
    corners[k] = centre + rotation * half_extents.cwiseProduct(
                                         Eigen::Vector3d(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0));
  // The box's edges, then its axes through the centre.
  std::array<std::array<Eigen::Vector3d, 2>, 15> segments;
  for (int k = 0, edge = 0; k < 8; ++k)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(k & bit)) segments[edge++] = {corners[k], corners[k | bit]};
  for (int axis = 0; axis < 3; ++axis)
    segments[12 + axis] = {centre - half_extents(axis) * rotation.col(axis),
                           centre + half_extents(axis) * rotation.col(axis)};
  return polytope(
      s,
      [&](const auto& visit) {
        for (std::size_t k = 0; k < segments.size(); ++k)
          if (!visit(segments[k][0], segments[k][1], k >= 12)) return;
      },
      [&](const auto& visit) {
        for (const Eigen::Vector3d& corner : corners) visit(corner);
      });
}

Prism::Distance Prism::convex(const ConvexBody& body, const BodyPose& pose, double) const {
  BoxSearch s{pose.a + pose.rotation * body.box_centre(), body.box_half_extents(), pose.rotation, &body, &pose};
  const auto place = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d { return pose.a + pose.rotation * v; };
  const std::vector<Eigen::Vector3d>& vertices = body.vertices();
  return polytope(
      s,
      [&](const auto& visit) {
        for (const ConvexBody::EdgeIndices& edge : body.edges())
          if (!visit(place(vertices[edge[0]]), place(vertices[edge[1]]), false)) return;
      },
      [&](const auto& visit) {
        for (const Eigen::Vector3d& v : vertices) visit(place(v));
      });
}

}  // namespace reachgrasp
