#include "reachgrasp/wrench.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace reachgrasp {

WrenchModel::WrenchModel(const Object& object, double friction)
    : object_(&object), friction_(friction) {
  if (!std::isfinite(friction) || friction < 0.0)
    throw std::invalid_argument("WrenchModel: friction must be finite and >= 0");
  // Beyond kMaxFriction the cone is within 0.006° of a half-plane, and its edges' normal
  // parts (1 / sqrt(1 + μ²)) would fall below what the FC tests can tell from zero: such a
  // μ acts as kMaxFriction, so that a huge μ gives the verdicts of a large one.
  const double mu = std::min(friction, kMaxFriction);
  const double rho = object.torque_scale();
  wrenches_.resize(object.size());
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Eigen::Vector2d& p = object.point(k);
    const Eigen::Vector2d& n = object.normal(k);
    const Eigen::Vector2d t(n.y(), -n.x());
    for (int edge = 0; edge < 2; ++edge) {
      const Eigen::Vector2d f = (n + (edge == 0 ? mu : -mu) * t).normalized();
      wrenches_[k].col(edge) << f.x(), f.y(), (p.x() * f.y() - p.y() * f.x()) / rho;
    }
  }
}

void WrenchModel::grasp_wrenches(const Grasp& grasp, GraspWrenches& out) const {
  out.resize(kPlanarWrenchDimension, kPlanarWrenchesPerContact * static_cast<Eigen::Index>(grasp.size()));
  for (std::size_t i = 0; i < grasp.size(); ++i)
    out.middleCols<2>(2 * static_cast<Eigen::Index>(i)) = wrenches_.at(grasp[i]);
}

GraspWrenches WrenchModel::grasp_wrenches(const Grasp& grasp) const {
  GraspWrenches out;
  grasp_wrenches(grasp, out);
  return out;
}

GraspContacts WrenchModel::grasp_contacts(const Grasp& grasp) const {
  GraspContacts out;
  const ContactSurface& surface = object_->surface();
  const auto n = static_cast<Eigen::Index>(grasp.size());
  out.points.resize(3, n);
  out.normals.resize(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    out.points.col(i) = surface.point(grasp[static_cast<std::size_t>(i)]);
    out.normals.col(i) = surface.normal(grasp[static_cast<std::size_t>(i)]);
  }
  out.friction = friction_;
  out.torque_scale = object_->torque_scale();
  return out;
}

}  // namespace reachgrasp
