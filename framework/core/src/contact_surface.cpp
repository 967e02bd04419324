// Contact surfaces (contact_surface.hpp).

#include "reachgrasp/contact_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <stdexcept>

#include <Eigen/Geometry>

namespace reachgrasp {

ContactSurface ContactSurface::contour(const std::vector<Eigen::Vector2d>& points,
                                       const std::vector<Eigen::Vector2d>& normals) {
  const std::size_t n = points.size();
  if (n < 3 || normals.size() != n)
    throw std::invalid_argument("ContactSurface::contour: need N >= 3 points and as many normals");
  ContactSurface surface;
  surface.contour_ = true;
  surface.first_.clear();
  surface.points_.setZero(3, static_cast<Eigen::Index>(n));
  surface.normals_.setZero(3, static_cast<Eigen::Index>(n));
  surface.tangents_.setZero(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    surface.points_.col(c).head<2>() = points[k];
    surface.normals_.col(c).head<2>() = normals[k];
    surface.tangents_.col(c) << normals[k].y(), -normals[k].x(), 0.0;
    surface.first_.push_back(static_cast<std::uint32_t>(2 * k));
    surface.adjacency_.push_back(static_cast<std::uint32_t>(k == 0 ? n - 1 : k - 1));
    surface.adjacency_.push_back(static_cast<std::uint32_t>(k + 1 == n ? 0 : k + 1));
  }
  surface.first_.push_back(static_cast<std::uint32_t>(2 * n));
  return surface;
}

ContactSurface::ContactSurface(Eigen::Matrix3Xd points, Eigen::Matrix3Xd normals,
                               const std::vector<std::vector<std::uint32_t>>& neighbours)
    : points_(std::move(points)), normals_(std::move(normals)) {
  const std::size_t n = size();
  if (n == 0 || n > std::numeric_limits<std::uint32_t>::max() || normals_.cols() != points_.cols() ||
      neighbours.size() != n || !points_.allFinite() || !normals_.allFinite() ||
      ((normals_.colwise().norm().array() - 1.0).abs() > 1e-6).any())
    throw std::invalid_argument("ContactSurface: need N >= 1 finite points, as many unit normals and neighbour lists");
  std::size_t entries = 0;
  for (const auto& list : neighbours) entries += list.size();
  if (entries > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("ContactSurface: more than 2^32 neighbour entries");
  first_.clear();
  for (std::size_t k = 0; k < n; ++k) {
    first_.push_back(static_cast<std::uint32_t>(adjacency_.size()));
    for (const std::uint32_t j : neighbours[k]) {
      if (j >= n || j == k || std::count(neighbours[j].begin(), neighbours[j].end(), k) == 0)
        throw std::invalid_argument("ContactSurface: neighbour " + std::to_string(j) + " of point " + std::to_string(k) +
                                    " is out of range, the point itself, or does not list it back");
      adjacency_.push_back(j);
    }
  }
  first_.push_back(static_cast<std::uint32_t>(adjacency_.size()));
  set_tangents();
}

void ContactSurface::gather(const Grasp& grasp, FingerPoints& points, FingerPoints& normals) const {
  const auto n = static_cast<Eigen::Index>(grasp.size());
  points.resize(3, n);
  normals.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    points.col(i) = point(grasp[static_cast<std::size_t>(i)]);
    normals.col(i) = normal(grasp[static_cast<std::size_t>(i)]);
  }
}

Eigen::Vector3d ContactSurface::bitangent(std::size_t k) const { return normal(k).cross(tangent(k)); }

void ContactSurface::set_tangents() {
  tangents_.resize(3, points_.cols());
  for (Eigen::Index k = 0; k < points_.cols(); ++k) {
    const Eigen::Vector3d n = normals_.col(k);
    // Across the axis least aligned with the normal: never near parallel to it.
    Eigen::Index axis = 0;
    n.cwiseAbs().minCoeff(&axis);
    tangents_.col(k) = n.cross(Eigen::Vector3d::Unit(axis)).normalized();
  }
}

std::size_t ContactSurface::nearest(const Eigen::Vector3d& x) const {
  Eigen::Index best = 0;
  (points_.colwise() - x).colwise().squaredNorm().minCoeff(&best);
  return static_cast<std::size_t>(best);
}

}  // namespace reachgrasp
