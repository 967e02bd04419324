#include "reachgrasp/spatial_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/fcl_convex.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/mesh_solid.hpp"
#include "reachgrasp/spatial_icr.hpp"

namespace reachgrasp {

namespace {

// Whether a closed mesh is convex: every edge is, the far corner of each of its two faces on
// or below the other's plane (to 1e-9 of the mesh's size). Linear in the faces.
bool convex_mesh(const TriangleMesh& mesh) {
  const double size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  const auto corner = [&](std::uint32_t k) { return Eigen::Vector3d(mesh.vertices.col(k)); };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> faces_of;  // edge -> faces
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
    for (int e = 0; e < 3; ++e)
      faces_of[std::minmax(mesh.faces[f][e], mesh.faces[f][(e + 1) % 3])].push_back(f);
  for (const auto& [edge, faces] : faces_of) {
    if (faces.size() != 2) return false;
    for (int side = 0; side < 2; ++side) {
      const auto& face = mesh.faces[faces[side]];
      const auto& other = mesh.faces[faces[1 - side]];
      const Eigen::Vector3d normal =
          (corner(face[1]) - corner(face[0])).cross(corner(face[2]) - corner(face[0])).normalized();
      for (const std::uint32_t k : other)
        if (normal.dot(corner(k) - corner(face[0])) > 1e-9 * size) return false;
    }
  }
  return true;
}

}  // namespace

SpatialProblem::SpatialProblem(TriangleMesh mesh, FrictionModel friction, std::string description,
                               std::shared_ptr<const Solid> solid, SolidKind kind, std::optional<SupportPlane> support)
    : mesh_(std::move(mesh)), surface_(mesh_surface(mesh_)), friction_(friction), description_(std::move(description)),
      solid_(std::move(solid)), support_(std::move(support)) {
  if (!solid_ && kind == SolidKind::mesh) {
    const auto itself = std::make_shared<const MeshSolid>(mesh_, MeshSolid::Options{});
    description_ += "; its solid is the mesh itself (IK guided by a distance grid of spacing " +
                    format_number(itself->spacing()) + " within " + format_number(itself->band()) + " of it)";
    solid_ = itself;
  } else if (!solid_) {
    solid_ = std::make_shared<const FclSolid>(mesh_.vertices);
    if (!convex_mesh(mesh_))
      description_ += "; not convex: its solid is its convex hull, and contacts in its hollows are out of reach";
  }
  if (!(std::isfinite(friction.mu) && friction.mu >= 0.0 && friction.edges >= 3 && std::isfinite(friction.torsion) &&
        friction.torsion >= 0.0))
    throw std::invalid_argument(
        "SpatialProblem: friction needs a finite mu >= 0, at least 3 cone edges and a finite torsion >= 0");
  torque_scale_ = surface_.points().colwise().norm().maxCoeff();
  if (!(torque_scale_ > 0.0)) throw std::invalid_argument("SpatialProblem: every vertex is at the origin");
  const auto m = static_cast<Eigen::Index>(wrenches_per_contact());
  wrenches_.resize(6, m * static_cast<Eigen::Index>(surface_.size()));
  Eigen::MatrixXd one;
  for (std::size_t k = 0; k < surface_.size(); ++k) {
    primitive_wrenches(surface_, k, friction_, torque_scale_, one);
    wrenches_.middleCols(m * static_cast<Eigen::Index>(k), m) = one;
  }
}

void SpatialProblem::grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const {
  const auto m = static_cast<Eigen::Index>(wrenches_per_contact());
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

extern "C" __attribute__((visibility("default"))) const reachgrasp::SpatialProblemFactory reachgrasp_make_spatial_problem =
    [](reachgrasp::TriangleMesh mesh, reachgrasp::FrictionModel friction, std::string description,
       std::shared_ptr<const reachgrasp::Solid> solid,
       reachgrasp::SpatialProblem::SolidKind kind,
       std::optional<reachgrasp::SupportPlane> support) -> std::shared_ptr<const reachgrasp::GraspProblem> {
  return std::make_shared<const reachgrasp::SpatialProblem>(std::move(mesh), friction, std::move(description),
                                                            std::move(solid), kind, std::move(support));
};
