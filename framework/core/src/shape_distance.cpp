#include "reachgrasp/shape_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace reachgrasp {

SegmentPair segment_segment(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                            const Eigen::Vector3d& b0, const Eigen::Vector3d& b1) {
  const Eigen::Vector3d d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a == 0.0) {
    if (e > 0.0) t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e == 0.0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denominator = a * e - b * b;
      s = denominator > 0.0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Eigen::Vector3d on_first = a0 + s * d1, on_second = b0 + t * d2;
  return {(on_first - on_second).norm(), s, t, on_first, on_second};
}

PointSegment point_segment(const Eigen::Vector3d& point, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double length_squared = d.squaredNorm();
  const double t = length_squared > 0.0 ? std::clamp((point - a).dot(d) / length_squared, 0.0, 1.0) : 0.0;
  const Eigen::Vector3d on_segment = a + t * d;
  return {(point - on_segment).norm(), t, on_segment};
}

namespace {

// Half the derivative in t of the squared distance from p + t d to the box |y_k| <= e_k.
double half_slope(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& e, double t) {
  double slope = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double x = p(k) + t * d(k);
    if (x > e(k)) slope += (x - e(k)) * d(k);
    else if (x < -e(k)) slope += (x + e(k)) * d(k);
  }
  return slope;
}

// argmin over [0, 1] of the squared distance from p + t d to the box: a convex C¹ function,
// quadratic between the (<= 6) parameters where a coordinate crosses a face plane, so its
// derivative is linear there and its zero is found exactly.
double closest_parameter(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& e) {
  std::array<double, 7> breaks{};
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    if (d(k) == 0.0) continue;
    for (const double plane : {e(k), -e(k)}) {
      const double t = (plane - p(k)) / d(k);
      if (!(t > 0.0 && t < 1.0)) continue;
      int slot = count++;  // insertion: at most six
      for (; slot > 0 && breaks[slot - 1] > t; --slot) breaks[slot] = breaks[slot - 1];
      breaks[slot] = t;
    }
  }
  breaks[count++] = 1.0;
  double previous_t = 0.0, previous_slope = half_slope(p, d, e, 0.0);
  if (previous_slope >= 0.0) return 0.0;
  for (int i = 0; i < count; ++i) {
    const double slope = half_slope(p, d, e, breaks[i]);
    if (slope >= 0.0)
      return previous_t + (breaks[i] - previous_t) * (-previous_slope / (slope - previous_slope));
    previous_t = breaks[i];
    previous_slope = slope;
  }
  return 1.0;
}

}  // namespace

SegmentBox segment_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& centre,
                       const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half_extents) {
  const Eigen::Vector3d p = rotation.transpose() * (a - centre), d = rotation.transpose() * (b - a);
  const Eigen::Vector3d& e = half_extents;
  const double t_near = closest_parameter(p, d, e);
  const Eigen::Vector3d x = p + t_near * d, nearest = x.cwiseMax(-e).cwiseMin(e);
  const double separation = (x - nearest).norm();
  // Meeting: the minimum of max_k (|y_k| − e_k) along the segment, a convex function of six
  // lines ±(p_k + t d_k) − e_k, is at an end or where two lines cross. Also decides when
  // rounding leaves a meeting segment a hair outside.
  std::array<double, 6> slope{}, offset{};
  for (int k = 0; k < 3; ++k) {
    slope[2 * k] = d(k), offset[2 * k] = p(k) - e(k);
    slope[2 * k + 1] = -d(k), offset[2 * k + 1] = -p(k) - e(k);
  }
  const auto highest = [&](double t) {
    int line = 0;
    for (int i = 1; i < 6; ++i)
      if (offset[i] + slope[i] * t > offset[line] + slope[line] * t) line = i;
    return line;
  };
  const auto value = [&](double t) { const int i = highest(t); return offset[i] + slope[i] * t; };
  double t = 0.0, depth = value(0.0);
  const double rounding = 1e-12 * (p.cwiseAbs().maxCoeff() + d.cwiseAbs().maxCoeff() + e.maxCoeff());
  if (separation <= rounding) {
    const auto consider = [&](double candidate) {
      if (value(candidate) < depth) depth = value(candidate), t = candidate;
    };
    consider(1.0);
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j) {
        if (slope[i] == slope[j]) continue;
        const double crossing = (offset[j] - offset[i]) / (slope[i] - slope[j]);
        if (crossing > 0.0 && crossing < 1.0) consider(crossing);
      }
  }
  if (separation > rounding || (depth > 0.0 && separation > 0.0))
    return {separation, t_near, a + t_near * (b - a), centre + rotation * nearest,
            rotation * ((x - nearest) / separation), 1.0};
  // The face attaining it, and at a kink (one face's line rising through t, another's
  // falling) the combination of their normals orthogonal to the segment (Danskin).
  const auto normal = [&](int line) { return Eigen::Vector3d((line % 2 == 0 ? 1.0 : -1.0) * rotation.col(line / 2)); };
  const int face = highest(t);
  int rising = -1, falling = -1;
  for (int i = 0; i < 6; ++i) {
    if (offset[i] + slope[i] * t < depth - rounding) continue;
    if (slope[i] > 0.0 && (rising < 0 || slope[i] > slope[rising])) rising = i;
    if (slope[i] < 0.0 && (falling < 0 || slope[i] < slope[falling])) falling = i;
  }
  SegmentBox out{std::min(depth, 0.0), t, a + t * (b - a), Eigen::Vector3d::Zero(), normal(face), 1.0};
  Eigen::Vector3d y = p + t * d;
  y(face / 2) = (face % 2 == 0 ? 1.0 : -1.0) * e(face / 2);
  out.on_box = centre + rotation * y;
  if (rising >= 0 && falling >= 0 && t > 0.0 && t < 1.0) {
    const Eigen::Vector3d combined =
        (slope[rising] * normal(falling) - slope[falling] * normal(rising)) / (slope[rising] - slope[falling]);
    out.slope = combined.norm();
    if (out.slope > 0.0) out.direction = combined / out.slope;
  }
  return out;
}

BoxPair box_box(const Eigen::Vector3d& first_centre, const Eigen::Matrix3d& first_rotation,
                const Eigen::Vector3d& first_half_extents, const Eigen::Vector3d& second_centre,
                const Eigen::Matrix3d& second_rotation, const Eigen::Vector3d& second_half_extents) {
  BoxPair best{std::numeric_limits<double>::infinity(), first_centre, second_centre, first_centre,
               Eigen::Vector3d::UnitX(), 0.0};
  // The 12 edges of a box: along each axis j, the 4 with the other two coordinates at ±.
  const auto edges_against = [&](const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation,
                                 const Eigen::Vector3d& half, const Eigen::Vector3d& other_centre,
                                 const Eigen::Matrix3d& other_rotation, const Eigen::Vector3d& other_half,
                                 bool edges_of_first) {
    for (int j = 0; j < 3; ++j)
      for (int corner = 0; corner < 4; ++corner) {
        Eigen::Vector3d y = Eigen::Vector3d::Zero();
        y[(j + 1) % 3] = (corner & 1 ? 1.0 : -1.0) * half[(j + 1) % 3];
        y[(j + 2) % 3] = (corner & 2 ? 1.0 : -1.0) * half[(j + 2) % 3];
        y[j] = -half[j];
        const Eigen::Vector3d a = centre + rotation * y;
        y[j] = half[j];
        const Eigen::Vector3d b = centre + rotation * y;
        const SegmentBox edge = segment_box(a, b, other_centre, other_rotation, other_half);
        if (!(edge.distance < best.distance)) continue;
        best.distance = edge.distance;
        best.slope = edge.slope;
        best.at = edge.on_segment;
        if (edges_of_first) {
          best.on_first = edge.on_segment, best.on_second = edge.on_box, best.direction = edge.direction;
        } else {
          best.on_first = edge.on_box, best.on_second = edge.on_segment, best.direction = -edge.direction;
        }
      }
  };
  edges_against(first_centre, first_rotation, first_half_extents, second_centre, second_rotation,
                second_half_extents, true);
  edges_against(second_centre, second_rotation, second_half_extents, first_centre, first_rotation,
                first_half_extents, false);
  return best;
}

}  // namespace reachgrasp
