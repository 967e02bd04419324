// Planar contours: area, centroid and arc-length resampling (contour.hpp).

#include "reachgrasp/contour.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <utility>

namespace reachgrasp {

using Eigen::Vector2d;

double signed_area(const std::vector<Vector2d>& v) {
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) twice_area += cross(v[i] - v[0], v[i + 1] - v[0]);
  return 0.5 * twice_area;
}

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

Object resample_polygon(const std::vector<Vector2d>& vertices, std::size_t n, std::string description) {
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

}  // namespace reachgrasp
