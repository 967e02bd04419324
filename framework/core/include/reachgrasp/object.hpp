#pragma once
// A planar object discretised into contact candidates (DESIGN §1.1). Contours are
// resampled into objects by contour.hpp; experiment files describe them (object_spec.hpp).

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/contact_surface.hpp"

namespace reachgrasp {

// An immutable planar object: N boundary points ordered counter-clockwise around a
// closed contour, each with the unit normal pointing INTO the object. Positions are in
// the object frame, whose origin is the centre of mass (area centroid of the contour).
// Indices are circular: N-1 is next to 0.
class Object {
 public:
  // Takes the points and normals as the object (no resampling). Requires N >= 3 equal
  // sizes, finite values and unit normals; centres nothing: callers pass centred data.
  Object(std::vector<Eigen::Vector2d> points, std::vector<Eigen::Vector2d> normals,
         std::string description);

  std::size_t size() const { return points_.size(); }
  const Eigen::Vector2d& point(std::size_t k) const { return points_[k]; }
  const Eigen::Vector2d& normal(std::size_t k) const { return normals_[k]; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  const std::vector<Eigen::Vector2d>& normals() const { return normals_; }
  std::size_t next(std::size_t k) const { return k + 1 == size() ? 0 : k + 1; }
  std::size_t previous(std::size_t k) const { return k == 0 ? size() - 1 : k - 1; }
  // Largest distance from the centre of mass to a boundary point (the torque scale ρ
  // of DESIGN §1.2), > 0.
  double torque_scale() const { return torque_scale_; }
  // Human-readable origin, e.g. "rectangle 12 x 6, 200 points".
  const std::string& description() const { return description_; }
  // The same points and normals as a contact surface (3-D columns, z = 0; the ring of
  // neighbours): what the ICR grows over and the FC test receives.
  const ContactSurface& surface() const { return surface_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<Eigen::Vector2d> normals_;
  double torque_scale_ = 0.0;
  std::string description_;
  ContactSurface surface_;
};

}  // namespace reachgrasp
