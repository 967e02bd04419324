#pragma once
// Test oracles that decide force closure WITHOUT the framework's hull or ICR code:
// a brute-force supporting-plane enumeration, and Nguyen's two-finger closed form.

#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace reachgrasp::testing {

// Ferrari–Canny ε of planar wrenches (3 x m) by enumerating every plane through three
// of them that has all the others on one side (a supporting plane). The origin depth
// is the smallest signed distance of the origin inside those planes. Returns -inf for
// a set that does not span R^3 (no supporting plane through three affinely independent
// points bounds a full-dimensional hull).
inline double brute_force_epsilon(const Eigen::Matrix3Xd& w) {
  const Eigen::Index m = w.cols();
  double depth = std::numeric_limits<double>::infinity();
  bool full_dimensional = false;
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = i + 1; j < m; ++j)
      for (Eigen::Index k = j + 1; k < m; ++k) {
        Eigen::Vector3d normal = (w.col(j) - w.col(i)).cross(w.col(k) - w.col(i));
        if (normal.norm() < 1e-12) continue;
        normal.normalize();
        double offset = normal.dot(w.col(i));
        double low = 0.0, high = 0.0;
        for (Eigen::Index l = 0; l < m; ++l) {
          const double s = normal.dot(w.col(l)) - offset;
          low = std::min(low, s);
          high = std::max(high, s);
        }
        if (low < -1e-12 && high > 1e-12) continue;  // points on both sides: not supporting
        if (high - low > 1e-12) full_dimensional = true;
        if (high > 1e-12) {  // make the normal outward
          normal = -normal;
          offset = -offset;
        }
        depth = std::min(depth, offset);
      }
  return full_dimensional ? depth : -std::numeric_limits<double>::infinity();
}

// The same in R^6 (6 x m): every hyperplane through six of the wrenches (its normal the
// kernel of their differences) that has all the others on one side. C(m, 6) of them: for
// small sets (m = 16: 8008).
inline double brute_force_epsilon_6d(const Eigen::Matrix<double, 6, Eigen::Dynamic>& w) {
  const int m = static_cast<int>(w.cols());
  double depth = std::numeric_limits<double>::infinity();
  bool full_dimensional = false;
  int pick[6];
  const auto visit = [&] {
    Eigen::Matrix<double, 5, 6> differences;
    for (int r = 0; r < 5; ++r) differences.row(r) = (w.col(pick[r + 1]) - w.col(pick[0])).transpose();
    const Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>> lu(differences);
    if (lu.rank() != 5) return;
    Eigen::Matrix<double, 6, 1> normal = lu.kernel().col(0).normalized();
    double offset = normal.dot(w.col(pick[0]));
    double low = 0.0, high = 0.0;
    for (int l = 0; l < m; ++l) {
      const double s = normal.dot(w.col(l)) - offset;
      low = std::min(low, s);
      high = std::max(high, s);
    }
    if (low < -1e-10 && high > 1e-10) return;  // points on both sides: not supporting
    if (high - low > 1e-10) full_dimensional = true;
    if (high > 1e-10) normal = -normal, offset = -offset;  // outward
    depth = std::min(depth, offset);
  };
  // Every 6-subset, in lexicographic order.
  for (int k = 0; k < 6; ++k) pick[k] = k;
  while (m >= 6) {
    visit();
    int k = 5;
    while (k >= 0 && pick[k] == m - 6 + k) --k;
    if (k < 0) break;
    ++pick[k];
    for (int j = k + 1; j < 6; ++j) pick[j] = pick[j - 1] + 1;
  }
  return full_dimensional ? depth : -std::numeric_limits<double>::infinity();
}

// Nguyen (1988): two planar frictional contacts are FC iff the segment joining them
// lies strictly inside both friction cones (half-angle atan μ about the inward normal).
inline bool nguyen_two_finger_fc(const Eigen::Vector2d& p1, const Eigen::Vector2d& n1, const Eigen::Vector2d& p2,
                                 const Eigen::Vector2d& n2, double friction) {
  const Eigen::Vector2d d = p2 - p1;
  if (d.norm() == 0.0) return false;
  const double half_angle = std::atan(friction);
  const auto angle = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
  };
  return angle(d, n1) < half_angle && angle(-d, n2) < half_angle;
}

}  // namespace reachgrasp::testing
