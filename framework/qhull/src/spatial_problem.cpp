#include "reachgrasp/spatial_problem.hpp"

#include <cmath>
#include <stdexcept>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/spatial_icr.hpp"

namespace reachgrasp {

SpatialProblem::SpatialProblem(TriangleMesh mesh, FrictionModel friction, std::string description)
    : mesh_(std::move(mesh)), surface_(mesh_surface(mesh_)), friction_(friction), description_(std::move(description)) {
  if (!(std::isfinite(friction.mu) && friction.mu >= 0.0 && friction.edges >= 3))
    throw std::invalid_argument("SpatialProblem: friction needs a finite mu >= 0 and at least 3 cone edges");
  torque_scale_ = surface_.points().colwise().norm().maxCoeff();
  if (!(torque_scale_ > 0.0)) throw std::invalid_argument("SpatialProblem: every vertex is at the origin");
  const auto m = static_cast<Eigen::Index>(friction_.edges);
  wrenches_.resize(6, m * static_cast<Eigen::Index>(surface_.size()));
  Eigen::MatrixXd one;
  for (std::size_t k = 0; k < surface_.size(); ++k) {
    primitive_wrenches(surface_, k, friction_, torque_scale_, one);
    wrenches_.middleCols(m * static_cast<Eigen::Index>(k), m) = one;
  }
}

void SpatialProblem::grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const {
  const auto m = static_cast<Eigen::Index>(friction_.edges);
  out.resize(6, m * static_cast<Eigen::Index>(grasp.size()));
  for (std::size_t i = 0; i < grasp.size(); ++i)
    out.middleCols(m * static_cast<Eigen::Index>(i), m) = wrenches_.middleCols(m * static_cast<Eigen::Index>(grasp[i]), m);
}

GraspQuality SpatialProblem::quality(const Grasp& grasp) const {
  Eigen::MatrixXd wrenches;
  grasp_wrenches(grasp, wrenches);
  return evaluate_wrench_quality(wrenches);
}

IndependentContactRegions SpatialProblem::regions(const Grasp& seed, double quality_ratio) const {
  return compute_spatial_independent_contact_regions(surface_, friction_, torque_scale_, seed, quality_ratio);
}

}  // namespace reachgrasp
