#pragma once
// An object's contact candidates as data of any dimension (DESIGN §1.1): points, inward
// normals and tangent frames as 3 x N columns, and the neighbour graph the ICR grows
// over (DESIGN §1.4).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/grasp.hpp"

namespace reachgrasp {

// Per-finger 3-D points or vectors in the object frame, one column per finger. Fixed
// capacity: no heap allocation. Planar contacts have z = 0.
using FingerPoints = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxFingers>;

class ContactSurface {
 public:
  ContactSurface() = default;  // empty: no point
  // A closed contour: N >= 3 points and unit inward normals, counter-clockwise, in the
  // plane z = 0. Tangent k is the normal rotated by -90° (the friction cone's t of DESIGN
  // §1.2), so the bitangent is -z; the neighbours of k are k-1 and k+1 (a ring).
  static ContactSurface contour(const std::vector<Eigen::Vector2d>& points, const std::vector<Eigen::Vector2d>& normals);

  // Any surface (a mesh's, later): 3 x N points and unit inward normals (N >= 1), and the
  // neighbours of each point: symmetric, each < N, no point its own. The tangents are
  // any orthonormal pair completing each normal. std::invalid_argument otherwise.
  ContactSurface(Eigen::Matrix3Xd points, Eigen::Matrix3Xd normals, const std::vector<std::vector<std::uint32_t>>& neighbours);

  std::size_t size() const { return static_cast<std::size_t>(points_.cols()); }
  const Eigen::Matrix3Xd& points() const { return points_; }
  const Eigen::Matrix3Xd& normals() const { return normals_; }
  // The tangent frame of point k: tangent(k), bitangent(k) = normal × tangent, normal(k).
  const Eigen::Matrix3Xd& tangents() const { return tangents_; }
  auto point(std::size_t k) const { return points_.col(static_cast<Eigen::Index>(k)); }
  auto normal(std::size_t k) const { return normals_.col(static_cast<Eigen::Index>(k)); }
  auto tangent(std::size_t k) const { return tangents_.col(static_cast<Eigen::Index>(k)); }
  Eigen::Vector3d bitangent(std::size_t k) const;
  // The points and normals of a grasp's contacts (each < size()), column i finger i's.
  void gather(const Grasp& grasp, FingerPoints& points, FingerPoints& normals) const;
  std::span<const std::uint32_t> neighbours(std::size_t k) const {
    return {adjacency_.data() + first_[k], adjacency_.data() + first_[k + 1]};
  }
  // The point nearest to x (the lowest index on ties; a linear scan). Requires size() > 0.
  std::size_t nearest(const Eigen::Vector3d& x) const;
  // Whether it was made as a contour: its graph is the ring, its points in z = 0.
  bool is_contour() const { return contour_; }

 private:
  void set_tangents();

  Eigen::Matrix3Xd points_, normals_, tangents_;
  std::vector<std::uint32_t> first_{0};  // neighbours of k: adjacency_[first_[k] .. first_[k + 1])
  std::vector<std::uint32_t> adjacency_;
  bool contour_ = false;
};

}  // namespace reachgrasp
