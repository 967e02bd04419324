// Objects (DESIGN §1.1): the contact candidates of a contour, checked once.

#include "reachgrasp/object.hpp"

#include <cmath>
#include <utility>

#include "reachgrasp/error.hpp"
#include "reachgrasp/format.hpp"

namespace reachgrasp {

Object::Object(std::vector<Eigen::Vector2d> points, std::vector<Eigen::Vector2d> normals,
               std::string description)
    : points_(std::move(points)),
      normals_(std::move(normals)),
      description_(std::move(description)) {
  const std::string where = "object \"" + description_ + "\": ";
  if (points_.size() != normals_.size())
    throw InputError(where + std::to_string(points_.size()) + " points but " +
                     std::to_string(normals_.size()) + " normals: expected one normal per point");
  if (points_.size() < 3)
    throw InputError(where + std::to_string(points_.size()) + " points: expected at least 3");
  constexpr double unit_tolerance = 1e-6;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    if (!points_[k].allFinite() || !normals_[k].allFinite())
      throw InputError(where + "point " + std::to_string(k) + " " + format_vector(points_[k]) +
                       " or its normal " + format_vector(normals_[k]) + " is not finite");
    const double length = normals_[k].norm();
    if (std::abs(length - 1.0) > unit_tolerance)
      throw InputError(where + "normal " + std::to_string(k) + " " + format_vector(normals_[k]) +
                       " has length " + format_number(length) + ": expected a unit vector");
    normals_[k] /= length;
    torque_scale_ = std::max(torque_scale_, points_[k].norm());
  }
  if (!(torque_scale_ > 0))
    throw InputError(where + "every point is at the origin: expected a contour around it");
  surface_ = ContactSurface::contour(points_, normals_);
}

}  // namespace reachgrasp
