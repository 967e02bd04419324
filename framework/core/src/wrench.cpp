#include "reachgrasp/wrench.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <stdexcept>

namespace reachgrasp {

WrenchModel::WrenchModel(const Object& object, double friction)
    : object_(&object), friction_(friction) {
  if (!std::isfinite(friction) || friction < 0.0)
    throw std::invalid_argument("WrenchModel: friction must be finite and >= 0");
  const FrictionModel model{friction};
  wrenches_.resize(object.size());
  Eigen::MatrixXd w;
  for (std::size_t k = 0; k < object.size(); ++k) {
    reachgrasp::primitive_wrenches(object.surface(), k, model, object.torque_scale(), w);
    wrenches_[k] = w;
  }
}

void primitive_wrenches(const ContactSurface& surface, std::size_t k, const FrictionModel& friction,
                        double torque_scale, Eigen::MatrixXd& out) {
  if (!std::isfinite(friction.mu) || friction.mu < 0.0 || (!surface.is_contour() && friction.edges < 3))
    throw std::invalid_argument("primitive_wrenches: need a finite μ >= 0 and, in 3-D, at least 3 cone edges");
  if (!std::isfinite(friction.torsion) || friction.torsion < 0.0 || (surface.is_contour() && friction.soft()))
    throw std::invalid_argument("primitive_wrenches: need a finite torsion >= 0, and 0 on a contour");
  const double mu = std::min(friction.mu, FrictionModel::kMaxFriction);
  const Eigen::Vector3d p = surface.point(k), n = surface.normal(k), t = surface.tangent(k);
  const std::size_t m = surface.is_contour() ? 2 : friction.edges;
  out.resize(static_cast<Eigen::Index>(friction.dimension(surface)),
             static_cast<Eigen::Index>(friction.wrenches_per_contact(surface)));
  if (friction.soft()) {
    const auto c = static_cast<Eigen::Index>(m);
    out.col(c) << n, (p.cross(n) + friction.torsion * n) / torque_scale;
    out.col(c + 1) << n, (p.cross(n) - friction.torsion * n) / torque_scale;
  }
  for (std::size_t j = 0; j < m; ++j) {
    const auto c = static_cast<Eigen::Index>(j);
    if (surface.is_contour()) {
      const Eigen::Vector3d f = (n + (j == 0 ? mu : -mu) * t).normalized();
      out.col(c) << f.x(), f.y(), (p.x() * f.y() - p.y() * f.x()) / torque_scale;
      continue;
    }
    const double theta = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(m);
    const Eigen::Vector3d f = (n + mu * (std::cos(theta) * t + std::sin(theta) * surface.bitangent(k))).normalized();
    out.col(c) << f, p.cross(f) / torque_scale;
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
  object_->surface().gather(grasp, out.points, out.normals);
  out.friction = friction_;
  out.torque_scale = object_->torque_scale();
  return out;
}

}  // namespace reachgrasp
