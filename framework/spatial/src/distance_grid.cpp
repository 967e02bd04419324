#include "distance_grid.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

#include <Eigen/Geometry>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/hand.hpp"
#include "triangle_distance.hpp"

namespace reachgrasp {
namespace {

using detail::closest_on_triangle;

using Eigen::Vector3d;
using Eigen::Vector3i;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Runs work(item) for every item in [0, count) on every core.
template <class Work>
void parallel_for(std::size_t count, const Work& work) {
  const std::size_t threads = std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 8);
  std::atomic<std::size_t> next{0};
  const auto run = [&] {
    for (std::size_t item = next++; item < count; item = next++) work(item);
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(run);
  run();
  for (std::thread& thread : pool) thread.join();
}

Vector3d corner_offset(int c) { return Vector3d(c & 1, (c >> 1) & 1, (c >> 2) & 1); }

}  // namespace

DistanceGrid::DistanceGrid(const TriangleMesh& mesh, double spacing, double band, double inner_band,
                           const ExactDistance& exact)
    : spacing_(spacing) {
  if (!(std::isfinite(spacing) && spacing > 0.0 && std::isfinite(band) && band > 0.0 && std::isfinite(inner_band) &&
        inner_band > 0.0))
    throw std::invalid_argument("DistanceGrid: spacing and bands must be finite and > 0");
  lower_ = mesh.vertices.rowwise().minCoeff();
  upper_ = mesh.vertices.rowwise().maxCoeff();
  if (!(lower_.allFinite() && upper_.allFinite())) throw std::invalid_argument("DistanceGrid: a vertex is not finite");
  const double coarse = 4.0 * spacing, margin = band + coarse + spacing;
  origin_ = lower_.array() - margin;
  const Vector3d extent = (upper_ - lower_).array() + 2.0 * margin;
  coarse_lattice_.step = coarse;
  coarse_lattice_.counts = ((extent / coarse).array().ceil() + 1.0).cast<int>();
  fine_lattice_.step = spacing;
  fine_lattice_.counts = 4 * (coarse_lattice_.counts - Vector3i::Ones()) + Vector3i::Ones();
  if (fine_lattice_.counts.cast<double>().prod() > kMaxNodes)
    throw std::invalid_argument("DistanceGrid: spacing " + std::to_string(spacing) + " is too fine for an object this large");
  far_corner_ = origin_ + coarse * (coarse_lattice_.counts - Vector3i::Ones()).cast<double>();

  coarse_.assign(coarse_lattice_.size(), 0.0f);
  const Vector3i& n = coarse_lattice_.counts;
  parallel_for(coarse_.size(), [&](std::size_t node) {
    const auto i = static_cast<int>(node % static_cast<std::size_t>(n[0]));
    const auto j = static_cast<int>(node / static_cast<std::size_t>(n[0]) % static_cast<std::size_t>(n[1]));
    const auto k = static_cast<int>(node / (static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1])));
    coarse_[node] = static_cast<float>(exact.at(origin_ + coarse * Vector3d(i, j, k)).distance);
  });
  build_fine(mesh, band, inner_band, exact);
}

void DistanceGrid::build_fine(const TriangleMesh& mesh, double band, double inner_band, const ExactDistance& exact) {
  const Lattice& lattice = fine_lattice_;
  const Vector3i& n = lattice.counts;
  const std::size_t nodes = lattice.size();
  const auto position = [&](int i, int j, int k) { return Vector3d(origin_ + spacing_ * Vector3d(i, j, k)); };
  const auto corner = [&](std::size_t face, int c) {
    return Vector3d(mesh.vertices.col(mesh.faces[face][static_cast<std::size_t>(c)]));
  };
  const auto distance_to = [&](const Vector3d& x, std::size_t face) {
    return (x - closest_on_triangle(x, corner(face, 0), corner(face, 1), corner(face, 2))).norm();
  };
  std::vector<float> distance(nodes, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> closest(nodes, -1);
  // Nodes to pass their face on, by distance (Dial's buckets, half a spacing wide): each is
  // mostly settled when its turn comes.
  const double width = 0.5 * spacing_;
  std::vector<std::vector<std::uint32_t>> buckets(static_cast<std::size_t>((band + 2.0 * spacing_) / width) + 2);
  std::size_t current = 0;
  const auto offer = [&](std::size_t node, const Vector3d& x, std::size_t face) {
    if (closest[node] == static_cast<std::int32_t>(face)) return;
    const auto d = static_cast<float>(distance_to(x, face));
    if (!(d < distance[node])) return;
    distance[node] = d;
    closest[node] = static_cast<std::int32_t>(face);
    const auto bucket = std::clamp(static_cast<std::size_t>(d / width), current, buckets.size() - 1);
    buckets[bucket].push_back(static_cast<std::uint32_t>(node));
  };
  // The sign of every node by rows: the winding number of the crossings ahead of it.
  std::vector<char> inside(nodes, 0);
  std::vector<std::pair<double, int>> row;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j) {
      const Vector3d start = position(0, j, k);
      row.clear();
      exact.crossings(start.y(), start.z(), row);
      std::sort(row.begin(), row.end());
      int winding = 0;
      for (const auto& crossing : row) winding += crossing.second;
      std::size_t passed = 0;
      for (int i = 0; i < n[0]; ++i) {
        for (; passed < row.size() && row[passed].first <= origin_.x() + spacing_ * i; ++passed) winding -= row[passed].second;
        inside[lattice.index(i, j, k)] = winding > 0;
      }
    }
  // 1. Each face's nodes near it.
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    Vector3d lo = corner(f, 0), hi = lo;
    for (int c = 1; c < 3; ++c) lo = lo.cwiseMin(corner(f, c)), hi = hi.cwiseMax(corner(f, c));
    const Vector3i first = ((lo - origin_) / spacing_ - Vector3d::Constant(1.5)).array().ceil().cast<int>().max(0);
    const Vector3i last = ((hi - origin_) / spacing_ + Vector3d::Constant(1.5)).array().floor().cast<int>().min((n - Vector3i::Ones()).array());
    for (int k = first.z(); k <= last.z(); ++k)
      for (int j = first.y(); j <= last.y(); ++j)
        for (int i = first.x(); i <= last.x(); ++i) offer(lattice.index(i, j, k), position(i, j, k), f);
  }
  // 2. The wavefront: a node whose face changed offers it to its neighbours, within the band.
  const double outer = band + spacing_ * std::sqrt(3.0), inner = inner_band + spacing_ * std::sqrt(3.0);
  const auto within = [&](std::size_t node) { return distance[node] <= (inside[node] ? inner : outer); };
  std::vector<float> passed_on(nodes, -1.0f);  // the distance at which a node last passed its face on
  for (current = 0; current < buckets.size(); ++current)
    for (std::size_t next = 0; next < buckets[current].size(); ++next) {
      const std::size_t node = buckets[current][next];
      if (passed_on[node] == distance[node] || !within(node)) continue;
      passed_on[node] = distance[node];
      const auto i = static_cast<int>(node % static_cast<std::size_t>(n[0]));
      const auto j = static_cast<int>(node / static_cast<std::size_t>(n[0]) % static_cast<std::size_t>(n[1]));
      const auto k = static_cast<int>(node / (static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1])));
      const auto face = static_cast<std::size_t>(closest[node]);
      for (int axis = 0; axis < 3; ++axis)
        for (const int step : {-1, 1}) {
          Vector3i m(i, j, k);
          m[axis] += step;
          if (m[axis] < 0 || m[axis] >= n[axis]) continue;
          offer(lattice.index(m.x(), m.y(), m.z()), position(m.x(), m.y(), m.z()), face);
        }
    }
  // 3. Values and gradients from the closest points.
  fine_.assign(nodes, {kNaN, kNaN, kNaN, kNaN});
  for (std::size_t node = 0; node < nodes; ++node) {
    if (closest[node] < 0 || !within(node)) continue;
    const auto i = static_cast<int>(node % static_cast<std::size_t>(n[0]));
    const auto j = static_cast<int>(node / static_cast<std::size_t>(n[0]) % static_cast<std::size_t>(n[1]));
    const auto k = static_cast<int>(node / (static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1])));
    const Vector3d x = position(i, j, k);
    const auto face = static_cast<std::size_t>(closest[node]);
    const Vector3d offset = x - closest_on_triangle(x, corner(face, 0), corner(face, 1), corner(face, 2));
    const double sign = inside[node] ? -1.0 : 1.0, d = offset.norm();
    const Vector3d gradient = d > 0.0 ? Vector3d(sign * offset / d)
                                      : (corner(face, 1) - corner(face, 0)).cross(corner(face, 2) - corner(face, 0)).normalized();
    fine_[node] = {static_cast<float>(sign * d), static_cast<float>(gradient.x()), static_cast<float>(gradient.y()),
                   static_cast<float>(gradient.z())};
  }
}

namespace {

// Trilinear interpolation of 8 corner values (corner c at offset (c & 1, c >> 1 & 1,
// c >> 2 & 1)) at t in [0, 1]^3.
double trilinear(const std::array<double, 8>& v, const Vector3d& t) {
  const auto lerp = [](double a, double b, double s) { return a + s * (b - a); };
  const double x00 = lerp(v[0], v[1], t.x()), x10 = lerp(v[2], v[3], t.x());
  const double x01 = lerp(v[4], v[5], t.x()), x11 = lerp(v[6], v[7], t.x());
  return lerp(lerp(x00, x10, t.y()), lerp(x01, x11, t.y()), t.z());
}
// Its derivative in t: along each axis, the corners' differences interpolated over the
// other two axes.
Vector3d trilinear_derivative(const std::array<double, 8>& v, const Vector3d& t) {
  const auto lerp = [](double a, double b, double s) { return a + s * (b - a); };
  const auto along = [&](int axis) {
    std::array<double, 4> d;
    const int step = 1 << axis;
    for (int k = 0, c = 0; c < 8; ++c)
      if (!(c & step)) d[static_cast<std::size_t>(k++)] = v[static_cast<std::size_t>(c + step)] - v[static_cast<std::size_t>(c)];
    const double first = t[axis == 0 ? 1 : 0], second = t[axis == 2 ? 1 : 2];
    return lerp(lerp(d[0], d[1], first), lerp(d[2], d[3], first), second);
  };
  return {along(0), along(1), along(2)};
}

}  // namespace

bool DistanceGrid::locate(const Lattice& lattice, const Vector3d& x, Vector3i& cell, Vector3d& local) const {
  for (int d = 0; d < 3; ++d) {
    const double p = (x[d] - origin_[d]) / lattice.step;
    if (!(p >= 0.0 && p <= lattice.counts[d] - 1)) return false;
    cell[d] = std::min(static_cast<int>(p), lattice.counts[d] - 2);
    local[d] = p - cell[d];
  }
  return true;
}

template <bool kGradient>
DistanceGrid::Value DistanceGrid::sample(const Vector3d& x) const {
  Vector3i cell;
  Vector3d t;
  if (!locate(fine_lattice_, x, cell, t)) {  // beyond the grid: the value where it leaves it, plus the way out
    const Vector3d inside = x.cwiseMax(origin_).cwiseMin(far_corner_);
    const Vector3d out = x - inside;
    return {sample<false>(inside).value + out.norm(), kGradient ? out.normalized() : Vector3d::Zero()};
  }
  // Each corner's first-order expansion, halved: s + ½ g · (x − n).
  std::array<double, 8> v, gx, gy, gz;
  const double half = 0.5 * spacing_;
  const std::size_t base = fine_lattice_.index(cell.x(), cell.y(), cell.z());
  const auto dy = static_cast<std::size_t>(fine_lattice_.counts[0]);
  const std::size_t dz = dy * static_cast<std::size_t>(fine_lattice_.counts[1]);
  for (int c = 0; c < 8; ++c) {
    const auto& node = fine_[base + static_cast<std::size_t>(c & 1) + static_cast<std::size_t>((c >> 1) & 1) * dy +
                             static_cast<std::size_t>((c >> 2) & 1) * dz];
    const auto k = static_cast<std::size_t>(c);
    gx[k] = node[1], gy[k] = node[2], gz[k] = node[3];
    v[k] = node[0] + half * (gx[k] * (t.x() - (c & 1)) + gy[k] * (t.y() - ((c >> 1) & 1)) + gz[k] * (t.z() - ((c >> 2) & 1)));
  }
  const double value = trilinear(v, t);
  if (std::isnan(value)) {  // a corner beyond the band: the coarse trilinear value
    locate(coarse_lattice_, x, cell, t);
    for (int c = 0; c < 8; ++c)
      v[static_cast<std::size_t>(c)] =
          coarse_[coarse_lattice_.index(cell.x() + (c & 1), cell.y() + ((c >> 1) & 1), cell.z() + ((c >> 2) & 1))];
    return {trilinear(v, t), kGradient ? Vector3d(trilinear_derivative(v, t) / coarse_lattice_.step) : Vector3d::Zero()};
  }
  if (!kGradient) return {value, Vector3d::Zero()};
  return {value, Vector3d(trilinear(gx, t), trilinear(gy, t), trilinear(gz, t))};
}

DistanceGrid::Value DistanceGrid::value(const Vector3d& x) const { return sample<true>(x); }
double DistanceGrid::level(const Vector3d& x) const { return sample<false>(x).value; }

double DistanceGrid::point_bound(const Vector3d& x) const {
  Vector3i cell;
  Vector3d t;
  if (!locate(fine_lattice_, x, cell, t))  // the surface is within its own box
    return (x - upper_).cwiseMax(lower_ - x).cwiseMax(0.0).norm();
  double bound = -kInf;
  for (int c = 0; c < 8; ++c) {
    const double s = fine_[fine_lattice_.index(cell.x() + (c & 1), cell.y() + ((c >> 1) & 1), cell.z() + ((c >> 2) & 1))][0];
    bound = std::max(bound, s - spacing_ * (t - corner_offset(c)).norm());  // a NaN node is never the max
  }
  if (bound > -kInf) return bound;
  locate(coarse_lattice_, x, cell, t);
  for (int c = 0; c < 8; ++c) {
    const double s = coarse_[coarse_lattice_.index(cell.x() + (c & 1), cell.y() + ((c >> 1) & 1), cell.z() + ((c >> 2) & 1))];
    bound = std::max(bound, s - coarse_lattice_.step * (t - corner_offset(c)).norm());
  }
  return bound;
}

Solid::Distance DistanceGrid::as_distance(const Vector3d& x, const Value& v) const {
  const double norm = v.gradient.norm();
  Distance out{v.value, x, norm > 0.0 ? Vector3d(v.gradient / norm) : Vector3d::UnitX(), std::min(1.0, norm)};
  return out;
}

Solid::Distance DistanceGrid::point(const Vector3d& x) const { return as_distance(x, value(x)); }

Solid::Distance DistanceGrid::far(const Vector3d& at) { return {kInf, at, Vector3d::UnitX(), 1.0}; }

Solid::Distance DistanceGrid::segment(const Vector3d& a, const Vector3d& b, double cutoff) const {
  const double length = (b - a).norm();
  if (point_bound(0.5 * (a + b)) - 0.5 * length >= cutoff) return far(0.5 * (a + b));
  const auto at = [&](double t) { return Vector3d(a + t * (b - a)); };
  // Samples at most a spacing apart, striding over what cannot come below the least so far
  // (or the cutoff): sd is 1-Lipschitz.
  double best_t = 1.0, best = level(b);
  for (double t = 0.0; t < 1.0;) {
    const double v = level(at(t));
    if (v < best) best = v, best_t = t;
    t += std::max(spacing_, v - std::min(best, cutoff)) / std::max(length, spacing_);
  }
  if (best >= cutoff) return far(at(best_t));
  // Golden-section search round the least sample, a spacing either way.
  const double reach = spacing_ / std::max(length, spacing_);
  double lo = std::max(0.0, best_t - reach), hi = std::min(1.0, best_t + reach);
  constexpr double kRatio = 0.6180339887498949;
  double t1 = hi - kRatio * (hi - lo), t2 = lo + kRatio * (hi - lo);
  double v1 = level(at(t1)), v2 = level(at(t2));
  for (int step = 0; step < 6; ++step) {
    if (v1 < v2) {
      hi = t2, t2 = t1, v2 = v1;
      t1 = hi - kRatio * (hi - lo), v1 = level(at(t1));
    } else {
      lo = t1, t1 = t2, v1 = v2;
      t2 = lo + kRatio * (hi - lo), v2 = level(at(t2));
    }
  }
  if (std::min(v1, v2) < best) best_t = v1 < v2 ? t1 : t2;
  return point(at(best_t));
}

Solid::Distance DistanceGrid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation,
                                  const Vector3d& half_extents, double cutoff) const {
  if (point_bound(centre) - half_extents.norm() >= cutoff) return far(centre);
  struct Patch {
    Vector3d centre, u, v;  // half-axes
  };
  std::vector<Patch> stack;
  for (int axis = 0; axis < 3; ++axis) {
    const int p = (axis + 1) % 3, q = (axis + 2) % 3;
    for (const double side : {-1.0, 1.0})
      stack.push_back({centre + side * half_extents[axis] * rotation.col(axis), half_extents[p] * rotation.col(p),
                       half_extents[q] * rotation.col(q)});
  }
  double best = kInf;
  Vector3d best_point = centre;
  const auto consider = [&](const Vector3d& x, double v) {
    if (v < best) best = v, best_point = x;
  };
  while (!stack.empty()) {
    const Patch patch = stack.back();
    stack.pop_back();
    const double radius = std::sqrt(patch.u.squaredNorm() + patch.v.squaredNorm());
    if (radius <= 2.0 * spacing_) {  // a leaf: its centre and the corner its gradient points down to
      const Value v = value(patch.centre);
      consider(patch.centre, v.value);
      const Vector3d corner = patch.centre - std::copysign(1.0, v.gradient.dot(patch.u)) * patch.u -
                              std::copysign(1.0, v.gradient.dot(patch.v)) * patch.v;
      consider(corner, level(corner));
      continue;
    }
    const double v = level(patch.centre);
    consider(patch.centre, v);
    if (v - radius >= std::min(best, cutoff)) continue;
    for (const double su : {-0.5, 0.5})
      for (const double sv : {-0.5, 0.5})
        stack.push_back({patch.centre + su * patch.u + sv * patch.v, 0.5 * patch.u, 0.5 * patch.v});
  }
  return best >= cutoff ? far(best_point) : point(best_point);
}

Solid::Distance DistanceGrid::convex(const ConvexBody& body, const BodyPose& pose, double cutoff) const {
  if (point_bound(pose.a) - body.radius() >= cutoff) return far(pose.a);
  double best = kInf;
  Vector3d best_point = pose.a;
  const auto consider = [&](const Vector3d& x) {
    const double v = level(x);
    if (v < best) best = v, best_point = x;
  };
  for (const Vector3d& v : body.vertices()) consider(pose.a + pose.rotation * v);
  // Each edge's inner points, striding as a segment's samples do.
  for (const auto& [from, to] : body.edges()) {
    const Vector3d a = pose.a + pose.rotation * body.vertices()[from], b = pose.a + pose.rotation * body.vertices()[to];
    const double length = (b - a).norm();
    for (double along = spacing_; along < length;) {
      const Vector3d x = a + (along / length) * (b - a);
      const double v = level(x);
      if (v < best) best = v, best_point = x;
      along += std::max(spacing_, v - std::min(best, cutoff));
    }
  }
  return best >= cutoff ? far(best_point) : point(best_point);
}

}  // namespace reachgrasp
