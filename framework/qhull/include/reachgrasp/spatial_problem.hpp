#pragma once
// The grasp problem of a 3-D object (issue 14): a closed mesh whose vertices are the
// contact candidates, their primitive wrenches in R^6, and the exact quality and ICRS by
// qhull's 6-D hull (spatial_icr.hpp). In reachgrasp_qhull, with that hull.

#include <string>

#include <Eigen/Core>

#include "reachgrasp/mesh.hpp"
#include "reachgrasp/problem.hpp"

namespace reachgrasp {

class SpatialProblem final : public GraspProblem {
 public:
  // mesh: closed and wound outward (mesh_problem accepts it), in object units, its centre
  // of mass at the origin (centre_of_mass); the contacts are its vertices, with
  // mesh_surface's normals and neighbours. friction: μ finite and >= 0, edges >= 3.
  // std::invalid_argument otherwise (a mesh's with mesh_problem's words).
  SpatialProblem(TriangleMesh mesh, FrictionModel friction, std::string description);

  const ContactSurface& surface() const override { return surface_; }
  const FrictionModel& friction() const override { return friction_; }
  double torque_scale() const override { return torque_scale_; }
  const std::string& description() const override { return description_; }
  const TriangleMesh* mesh() const override { return &mesh_; }
  void grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const override;
  // ε by the 6-D hull (qhull, merged: a few milliseconds).
  GraspQuality quality(const Grasp& grasp) const override;
  IndependentContactRegions regions(const Grasp& seed, double quality_ratio) const override;

 private:
  TriangleMesh mesh_;
  ContactSurface surface_;
  FrictionModel friction_;
  double torque_scale_ = 0.0;
  std::string description_;
  Eigen::MatrixXd wrenches_;  // 6 x (N m): contact k's primitive wrenches in columns k m .. k m + m - 1
};

}  // namespace reachgrasp
