#pragma once
// The grasp problem of a 3-D object (issue 14): a closed mesh whose vertices are the
// contact candidates, their primitive wrenches in R^6, the exact quality and ICRS by
// qhull's 6-D hull (spatial_icr.hpp), and the solid the hand must not enter, with FCL's
// distances (fcl_convex.hpp). In reachgrasp_spatial.

#include <memory>
#include <optional>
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
  //
  // solid: the object's exact solid (a primitive's), or null for the one `kind` names:
  // MeshSolid, the mesh itself (mesh_solid.hpp), or FclSolid, the convex hull of the
  // vertices: the mesh itself when it is convex (every face on the hull's boundary, to
  // 1e-9 of its size); otherwise a conservative stand-in, which its hollows are part of (a
  // fingertip there penetrates it: such contacts are out of reach), and the description
  // says so. support: the plane the object stands on, in the object frame, if any.
  enum class SolidKind { mesh, hull };
  SpatialProblem(TriangleMesh mesh, FrictionModel friction, std::string description,
                 std::shared_ptr<const Solid> solid = nullptr, SolidKind kind = SolidKind::hull,
                 std::optional<SupportPlane> support = std::nullopt);

  const ContactSurface& surface() const override { return surface_; }
  const FrictionModel& friction() const override { return friction_; }
  double torque_scale() const override { return torque_scale_; }
  const std::string& description() const override { return description_; }
  const TriangleMesh* mesh() const override { return &mesh_; }
  const Solid* solid() const override { return solid_.get(); }
  const SupportPlane* support() const override { return support_ ? &*support_ : nullptr; }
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
  std::shared_ptr<const Solid> solid_;
  std::optional<SupportPlane> support_;
};

// SpatialProblem's constructor as a function, exported under the C name
// reachgrasp_make_spatial_problem: for a program that loads this library only when it meets
// a 3-D object (the experiment reader).
using SpatialProblemFactory = std::shared_ptr<const GraspProblem> (*)(TriangleMesh mesh, FrictionModel friction,
                                                                      std::string description,
                                                                      std::shared_ptr<const Solid> solid,
                                                                      SpatialProblem::SolidKind kind,
                                                                      std::optional<SupportPlane> support);

}  // namespace reachgrasp
