#include "reachgrasp/mesh_solid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <Eigen/Geometry>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include "distance_grid.hpp"
#include "fcl_shapes.hpp"
#include "triangle_distance.hpp"
#include "reachgrasp/fcl_convex.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {

using Eigen::Vector3d;
constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {

// Winding numbers of a closed, outward-wound mesh: the signed count of faces the ray
// x + s e_x, s > 0, leaves the solid through (+1) or enters it by (-1), 1 inside a part
// and 0 outside, overlapping parts adding up. A face is found by its projection on the
// (y, z) plane, from buckets of a grid over it; a ray through an edge or a vertex counts
// it once, as a rasteriser's fill rule does: each edge's function is evaluated with its
// vertices in index order, so two faces sharing it see exactly opposite values, and a
// point on it belongs to the face on one side only.
class Winding {
 public:
  explicit Winding(const TriangleMesh& mesh) : mesh_(mesh) {
    const Eigen::Vector3d lower = mesh.vertices.rowwise().minCoeff(), upper = mesh.vertices.rowwise().maxCoeff();
    double edges = 0.0;
    for (const auto& f : mesh.faces) edges += (mesh.vertices.col(f[1]) - mesh.vertices.col(f[0])).norm();
    const double extent = std::max(upper.y() - lower.y(), upper.z() - lower.z());
    cell_ = std::max(2.0 * edges / static_cast<double>(mesh.faces.size()), extent / 1024.0);
    if (!(cell_ > 0.0)) cell_ = 1.0;
    y0_ = lower.y(), z0_ = lower.z();
    ny_ = static_cast<int>((upper.y() - lower.y()) / cell_) + 1;
    nz_ = static_cast<int>((upper.z() - lower.z()) / cell_) + 1;
    std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(ny_) * static_cast<std::size_t>(nz_));
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
      Eigen::Vector2d lo(kInf, kInf), hi(-kInf, -kInf);
      for (const std::uint32_t k : mesh.faces[f]) {
        lo = lo.cwiseMin(mesh.vertices.col(k).tail<2>());
        hi = hi.cwiseMax(mesh.vertices.col(k).tail<2>());
      }
      for (int j = bucket(lo.x(), y0_, ny_); j <= bucket(hi.x(), y0_, ny_); ++j)
        for (int k = bucket(lo.y(), z0_, nz_); k <= bucket(hi.y(), z0_, nz_); ++k)
          cells[static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j)].push_back(
              static_cast<std::uint32_t>(f));
    }
    start_.push_back(0);
    for (const auto& list : cells) {
      faces_.insert(faces_.end(), list.begin(), list.end());
      start_.push_back(faces_.size());
    }
  }

  int at(const Eigen::Vector3d& x) const {
    int winding = 0;
    crossings(x.y(), x.z(), [&](double hit, int sign) { winding += hit > x.x() ? sign : 0; });
    return winding;
  }

  // visit(x, sign) for each face the line (·, y, z) crosses: where, and +1 if it leaves the
  // solid there going +x, -1 if it enters it.
  template <class Visit>
  void crossings(double y, double z, const Visit& visit) const {
    const int j = bucket(y, y0_, ny_), k = bucket(z, z0_, nz_);
    if (j < 0 || k < 0 || y > y0_ + ny_ * cell_ || z > z0_ + nz_ * cell_) return;
    const std::size_t c = static_cast<std::size_t>(k) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j);
    for (std::size_t n = start_[c]; n < start_[c + 1]; ++n) crossing(mesh_.faces[faces_[n]], y, z, visit);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  int bucket(double v, double origin, int count) const {
    return std::clamp(static_cast<int>(std::floor((v - origin) / cell_)), -1, count - 1);
  }
  // The function of edge (a, b) at (y, z), evaluated in index order.
  double edge(std::uint32_t a, std::uint32_t b, double y, double z) const {
    if (a > b) return -edge(b, a, y, z);
    const auto pa = mesh_.vertices.col(a), pb = mesh_.vertices.col(b);
    return (pb.y() - pa.y()) * (z - pa.z()) - (pb.z() - pa.z()) * (y - pa.y());
  }
  // visit(x, ±1) if the line (·, y, z) crosses `face`, at x.
  template <class Visit>
  void crossing(const std::array<std::uint32_t, 3>& face, double y, double z, const Visit& visit) const {
    const auto third = mesh_.vertices.col(face[2]);
    const double area = edge(face[0], face[1], third.y(), third.z());
    if (area == 0.0) return;  // edge-on
    const double side = area > 0.0 ? 1.0 : -1.0;
    std::array<double, 3> w;  // w[c]: the edge opposite corner c
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t a = face[static_cast<std::size_t>((c + 1) % 3)], b = face[static_cast<std::size_t>((c + 2) % 3)];
      const double e = side * edge(a, b, y, z);
      if (e < 0.0) return;
      if (e == 0.0) {  // on the edge: a half-open set of its directions (as wound, made counter-clockwise) owns it
        const Eigen::Vector3d d = side * (mesh_.vertices.col(b) - mesh_.vertices.col(a));
        if (!(d.z() < 0.0 || (d.z() == 0.0 && d.y() > 0.0))) return;
      }
      w[static_cast<std::size_t>(c)] = e;
    }
    visit((w[0] * mesh_.vertices(0, face[0]) + w[1] * mesh_.vertices(0, face[1]) + w[2] * mesh_.vertices(0, face[2])) /
              (side * area),
          static_cast<int>(side));
  }

  const TriangleMesh& mesh_;
  double cell_ = 1.0, y0_ = 0.0, z0_ = 0.0;
  int ny_ = 1, nz_ = 1;
  std::vector<std::size_t> start_;    // per bucket (k ny + j), its faces from start_[c] to start_[c + 1]
  std::vector<std::uint32_t> faces_;
};

}  // namespace

// The mesh's exact distances: CGAL's AABB tree for points, signed by the winding number
// (inside where it is positive: a scan whose parts overlap is their union); FCL's
// bounding-volume hierarchy for bodies.
struct MeshSolidData final : ExactDistance {
  using Kernel = CGAL::Simple_cartesian<double>;
  using Triangles = std::vector<Kernel::Triangle_3>;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  TriangleMesh mesh;
  double size = 0.0;  // the bounding box's diagonal
  Triangles triangles;
  Tree tree;
  std::vector<Vector3d> face_normals;   // unit, outward
  Winding winding{mesh};
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;

  explicit MeshSolidData(const TriangleMesh& closed);
  Vector3d corner(std::size_t face, int c) const { return mesh.vertices.col(mesh.faces[face][static_cast<std::size_t>(c)]); }
  // The signed distance of x and its gradient, given its closest surface point on `face`
  // and whether it is inside (the winding number's verdict).
  SurfaceDistance signed_from(const Vector3d& x, const Vector3d& closest, std::size_t face, bool inside) const;
  SurfaceDistance at(const Vector3d& x) const override;
  void crossings(double y, double z, std::vector<std::pair<double, int>>& out) const override;
  // Whether a shape at `pose` crosses the surface (FCL's collision test of the mesh's
  // hierarchy) or lies inside the solid (`inner`, a point of the shape, by the winding number).
  bool meets(const fcl::CollisionGeometryd& shape, const fcl::Transform3d& pose, const Vector3d& inner) const;
};

MeshSolidData::MeshSolidData(const TriangleMesh& closed) : mesh(closed) {
  if (const auto problem = mesh_problem(mesh)) throw std::invalid_argument("MeshSolid: the mesh bounds no solid: " + *problem);
  size = (mesh.vertices.rowwise().maxCoeff() - mesh.vertices.rowwise().minCoeff()).norm();
  const std::size_t faces = mesh.faces.size();
  const auto point = [&](std::size_t f, int c) {
    const Vector3d p = corner(f, c);
    return Kernel::Point_3(p.x(), p.y(), p.z());
  };
  triangles.reserve(faces);
  face_normals.resize(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    triangles.emplace_back(point(f, 0), point(f, 1), point(f, 2));
    face_normals[f] = (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0)).normalized();
  }
  tree.insert(triangles.cbegin(), triangles.cend());
  tree.accelerate_distance_queries();
  tree.build();
  tree.closest_point(Kernel::Point_3(0, 0, 0));  // builds the search tree now, not in a query's thread

  bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(static_cast<std::size_t>(mesh.vertices.cols()));
  for (Eigen::Index k = 0; k < mesh.vertices.cols(); ++k) points[static_cast<std::size_t>(k)] = mesh.vertices.col(k);
  std::vector<fcl::Triangle> indices;
  indices.reserve(faces);
  for (const auto& f : mesh.faces) indices.emplace_back(f[0], f[1], f[2]);
  bvh->beginModel();
  bvh->addSubModel(points, indices);
  bvh->endModel();
}

SurfaceDistance MeshSolidData::signed_from(const Vector3d& x, const Vector3d& closest, std::size_t face,
                                           bool inside) const {
  const Vector3d offset = x - closest;
  const double distance = offset.norm(), sign = inside ? -1.0 : 1.0;
  return {sign * distance, distance > 1e-12 * size ? Vector3d(sign * offset / distance) : face_normals[face]};
}

SurfaceDistance MeshSolidData::at(const Vector3d& x) const {
  const auto found = tree.closest_point_and_primitive(Kernel::Point_3(x.x(), x.y(), x.z()));
  return signed_from(x, Vector3d(found.first.x(), found.first.y(), found.first.z()),
                     static_cast<std::size_t>(found.second - triangles.cbegin()), winding.at(x) > 0);
}

void MeshSolidData::crossings(double y, double z, std::vector<std::pair<double, int>>& out) const {
  winding.crossings(y, z, [&](double x, int sign) { out.emplace_back(x, sign); });
}

bool MeshSolidData::meets(const fcl::CollisionGeometryd& shape, const fcl::Transform3d& pose, const Vector3d& inner) const {
  fcl::CollisionRequestd request;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  fcl::collide(bvh.get(), fcl::Transform3d::Identity(), &shape, pose, request, result);
  return result.isCollision() || winding.at(inner) > 0;
}

MeshSolid::MeshSolid(const TriangleMesh& mesh, Options options) : options_(options) {
  if (!(options.spacing >= 0.0 && std::isfinite(options.spacing) && options.band > 0.0 && std::isfinite(options.band) &&
        options.inner_band > 0.0 && std::isfinite(options.inner_band)))
    throw std::invalid_argument("MeshSolid: the spacing must be finite and >= 0, the bands finite and > 0");
  data_ = std::make_unique<const MeshSolidData>(mesh);
  lower_ = data_->mesh.vertices.rowwise().minCoeff();
  upper_ = data_->mesh.vertices.rowwise().maxCoeff();
  // The default spacing, coarsened (by quarters) until the lattice fits kMaxNodes.
  double spacing = options.spacing > 0.0 ? options.spacing : std::min(2.0, data_->size / 128.0);
  const Vector3d extent = upper_ - lower_;
  const auto nodes = [&](double s) { return ((extent.array() + 2.0 * (options.band + 6.0 * s)) / s + 1.0).prod(); };
  while (options.spacing == 0.0 && nodes(spacing) > 0.9 * DistanceGrid::kMaxNodes) spacing *= 1.25;
  grid_ = std::make_unique<const DistanceGrid>(data_->mesh, spacing, options.band, options.inner_band, *data_);
}

MeshSolid::~MeshSolid() = default;

double MeshSolid::spacing() const { return grid_->spacing(); }

const Solid& MeshSolid::guide() const { return *grid_; }

Solid::Distance MeshSolid::judged(Distance guided, bool meets) const {
  const double least = 1e-6 * data_->size;
  guided.distance = meets ? std::min(guided.distance, -least) : std::max(guided.distance, least);
  return guided;
}

Solid::Distance MeshSolid::point(const Vector3d& x) const {
  const SurfaceDistance exact = data_->at(x);
  return {exact.distance, x, exact.gradient, 1.0};
}

Solid::Distance MeshSolid::segment(const Vector3d& a, const Vector3d& b, double cutoff) const {
  if (!((b - a).norm() > 0.0)) return point(a);
  const bool meets = detail::with_segment(
      a, b, [&](const auto& shape, const fcl::Transform3d& pose) { return data_->meets(shape, pose, a); });
  return judged(grid_->segment(a, b, meets ? kInf : cutoff), meets);
}

Solid::Distance MeshSolid::box(const Vector3d& centre, const Eigen::Matrix3d& rotation, const Vector3d& half_extents,
                               double cutoff) const {
  const bool meets = data_->meets(fcl::Boxd(2.0 * half_extents), detail::fcl_transform(rotation, centre), centre);
  return judged(grid_->box(centre, rotation, half_extents, meets ? kInf : cutoff), meets);
}

Solid::Distance MeshSolid::convex(const ConvexBody& body, const BodyPose& pose, double cutoff) const {
  const auto* hull = dynamic_cast<const FclConvexBody*>(&body);
  if (hull == nullptr) throw std::logic_error("MeshSolid: a convex body must be FCL's (FclConvexBody)");
  const bool meets = data_->meets(hull->shape(), detail::fcl_transform(pose.rotation, pose.a),
                                  pose.a + pose.rotation * body.vertices().front());
  return judged(grid_->convex(body, pose, meets ? kInf : cutoff), meets);
}

}  // namespace reachgrasp
