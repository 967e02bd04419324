#pragma once
// The environment an object stands in (DESIGN §1.1): a support plane, the table under it.
// As a Solid it is the closed half-space below the plane, so the hand's bodies are checked
// against it as they are against the object (Reachability's check 7).

#include <limits>

#include <Eigen/Core>

#include "reachgrasp/solid.hpp"

namespace reachgrasp {

// The plane {x : normal·x + offset = 0}, the object on the side normal points to. A query's
// distance is the height of its lowest point above the plane, exact (Euclidean distance to
// the half-space when > 0, minus the depth of its deepest point when <= 0); the witness is
// that point, the direction the normal.
class SupportPlane final : public Solid {
 public:
  // normal: unit; offset finite; clearance: finite, >= 0 (std::invalid_argument else).
  SupportPlane(const Eigen::Vector3d& normal, double offset, double clearance);
  // The plane under `points` (3 x N, N >= 1): normal `up` (nonzero, finite; normalised),
  // `gap` (finite, >= 0) below the lowest of them. gap 0: they stand on it.
  static SupportPlane under(const Eigen::Matrix3Xd& points, const Eigen::Vector3d& up, double gap, double clearance);

  const Eigen::Vector3d& normal() const { return normal_; }
  double offset() const { return offset_; }
  // The least height above the plane of a fingertip touching a contact (object units): a
  // contact where no fingertip of the hand can touch so high is excluded
  // (Reachability::contacts_compatible).
  double clearance() const { return clearance_; }
  double height(const Eigen::Vector3d& x) const { return normal_.dot(x) + offset_; }

  Distance point(const Eigen::Vector3d& x) const override;
  Distance segment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance box(const Eigen::Vector3d& centre, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half_extents,
               double cutoff = std::numeric_limits<double>::infinity()) const override;
  Distance convex(const ConvexBody& body, const BodyPose& pose,
                  double cutoff = std::numeric_limits<double>::infinity()) const override;

 private:
  Eigen::Vector3d normal_;
  double offset_, clearance_;
};

}  // namespace reachgrasp
