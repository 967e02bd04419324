#include "reachgrasp/force_closure.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "reachgrasp/planar_hull.hpp"

namespace reachgrasp {

const char* to_string(FcStatus status) {
  switch (status) {
    case FcStatus::force_closure: return "force_closure";
    case FcStatus::not_force_closure: return "not_force_closure";
    case FcStatus::degenerate: return "degenerate";
  }
  return "unknown";
}

GraspQuality hull_quality(bool full_dimensional, double origin_depth, const std::string& message, double tolerance) {
  GraspQuality quality;
  quality.epsilon = origin_depth;
  if (!full_dimensional) {
    quality.status = FcStatus::degenerate;
    quality.message = message;
  } else {
    quality.status = quality.epsilon > tolerance ? FcStatus::force_closure : FcStatus::not_force_closure;
  }
  return quality;
}

GraspQuality hull_quality(const PlanarHull& hull, double tolerance) {
  return hull_quality(hull.full_dimensional(), hull.origin_depth(), hull.message(), tolerance);
}

bool certainly_not_force_closure(const GraspWrenches& w) {
  const Eigen::Index n = w.cols();
  // A line through the origin with every force on one closed side: the force normal to
  // it, away from them, is resisted by none. It can be turned onto one of the forces.
  for (Eigen::Index i = 0; i < n; ++i) {
    bool left = false, right = false;
    for (Eigen::Index j = 0; j < n && !(left && right); ++j) {
      const double side = w(0, i) * w(1, j) - w(1, i) * w(0, j);
      left = left || side > 0.0;
      right = right || side < 0.0;
    }
    if (!(left && right)) return true;
  }
  // Wrenches within rounding of such a plane count as on it: the origin is then at most
  // 1e-12 of the wrenches' size deep in the hull, far below any FC tolerance.
  const double scale = w.colwise().norm().maxCoeff();
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const Eigen::Vector3d normal = w.col(i).cross(w.col(j));
      const double on = 1e-12 * scale * normal.norm();
      if (on == 0.0) continue;
      bool above = false, below = false;
      for (Eigen::Index k = 0; k < n && !(above && below); ++k) {
        const double side = normal.dot(w.col(k));
        above = above || side > on;
        below = below || side < -on;
      }
      if (!(above && below)) return true;
    }
  return false;
}

TwoFingerPairs::TwoFingerPairs(const WrenchModel& wrenches) : object_(&wrenches.object()) {
  constexpr double kPi = std::numbers::pi;
  const Object& object = *object_;
  const std::size_t n = object.size();
  // Every cone is centred on its inward normal, half-angle atan μ (WrenchModel); a pair's
  // partners lie within `reach` of the direction opposite its centre. reach < π.
  const double half = std::atan(std::min(wrenches.friction(), WrenchModel::kMaxFriction));
  const double reach = 2.0 * half + 1e-9;
  cos_ = std::max(std::cos(half) - 1e-9, 0.0);
  std::vector<std::pair<double, std::size_t>> ring(n);
  for (std::size_t k = 0; k < n; ++k) ring[k] = {std::atan2(object.normal(k).y(), object.normal(k).x()), k};
  std::sort(ring.begin(), ring.end());
  sorted_.resize(n);
  for (std::size_t i = 0; i < n; ++i) sorted_[i] = ring[i].second;
  // Centre j of the ring taken twice round, so that a run past π needs no wrap.
  const auto centre = [&](std::size_t j) { return j < n ? ring[j].first : ring[j - n].first + 2 * kPi; };
  first_.resize(n);
  count_.resize(n);
  std::size_t begin = 0, end = 0;  // the run (lo, hi) of contact i; both only move forward
  for (std::size_t i = 0; i < n; ++i) {
    const double lo = ring[i].first + kPi - reach, hi = lo + 2 * reach;  // within [-π, 3π)
    while (begin < 2 * n && centre(begin) <= lo) ++begin;
    end = std::max(end, begin);
    while (end < 2 * n && centre(end) < hi) ++end;
    first_[i] = begin < n ? begin : begin - n;
    count_[i] = std::min(end - begin, n);
    size_ += count_[i];
    most_ = std::max(most_, count_[i]);
  }
}

GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp, double tolerance) {
  GraspWrenches w;
  wrenches.grasp_wrenches(grasp, w);
  return hull_quality(PlanarHull(w), tolerance);
}

std::optional<std::string> flat_wrench_set(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double rank_tolerance) {
  const Eigen::Index dimension = wrenches.rows(), count = wrenches.cols();
  Eigen::MatrixXd affine(dimension + 1, count);
  affine << wrenches, Eigen::RowVectorXd::Ones(count);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(affine);
  lu.setThreshold(rank_tolerance);
  if (lu.rank() == dimension + 1) return std::nullopt;
  return "the wrenches span an affine space of dimension " + std::to_string(lu.rank() - 1) + " < " +
         std::to_string(dimension);
}

}  // namespace reachgrasp
