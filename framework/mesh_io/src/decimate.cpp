// decimate_mesh (mesh_file.hpp) by CGAL's edge-collapse simplification.

// CGAL's default random generator (CGAL/Random.h, reached from the simplification) is
// thread_local unless this is set: this library, loaded with dlopen, would then carry a
// TLS segment, which LeakSanitizer's tracer crashes on at exit (scripts/sanitize.sh, every
// test that loads the urdf hand plugin). Decimation runs on the calling thread alone.
#define CGAL_HAS_NO_THREADS
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include "reachgrasp/mesh_file.hpp"

namespace reachgrasp {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace sms = CGAL::Surface_mesh_simplification;

// Collapses an edge onto its kept end, unmoved: every vertex left is one of the input's.
struct KeepEnd {
  template <class Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const {
    return profile.p1();
  }
};

}  // namespace

DecimatedMesh decimate_mesh(const TriangleMesh& mesh, std::size_t vertices) {
  const auto count = static_cast<std::size_t>(mesh.vertices.cols());
  DecimatedMesh out;
  if (count <= vertices) {
    out.mesh = mesh;
    return out;
  }
  if (vertices < 4) throw std::invalid_argument("decimate_mesh: at least 4 vertices are kept");
  Surface surface;
  std::vector<Surface::Vertex_index> index(count);
  for (std::size_t k = 0; k < count; ++k) {
    const auto v = mesh.vertices.col(static_cast<Eigen::Index>(k));
    index[k] = surface.add_vertex(Point(v.x(), v.y(), v.z()));
  }
  for (const auto& face : mesh.faces)
    if (surface.add_face(index[face[0]], index[face[1]], index[face[2]]) == Surface::null_face())
      throw std::invalid_argument("decimate_mesh: the mesh is not a manifold CGAL accepts");
  // Input vertex of each position (the lowest number where positions repeat).
  std::map<std::array<double, 3>, std::uint32_t> numbers;
  for (std::size_t k = count; k-- > 0;) {
    const auto v = mesh.vertices.col(static_cast<Eigen::Index>(k));
    numbers[{v.x(), v.y(), v.z()}] = static_cast<std::uint32_t>(k);
  }
  // A closed triangle mesh loses one vertex and three edges with each collapse.
  const std::size_t edges = surface.number_of_edges();
  const sms::Count_stop_predicate<Surface> stop(edges - 3 * (count - vertices) + 1);
  sms::edge_collapse(surface, stop,
                     CGAL::parameters::get_cost(sms::Edge_length_cost<Surface>())
                         .get_placement(KeepEnd())
                         .filter(sms::Bounded_normal_change_filter<>()));
  surface.collect_garbage();
  out.mesh.vertices.resize(3, static_cast<Eigen::Index>(surface.number_of_vertices()));
  out.kept.reserve(surface.number_of_vertices());
  for (const Surface::Vertex_index v : surface.vertices()) {
    const Point& p = surface.point(v);
    out.mesh.vertices.col(static_cast<Eigen::Index>(out.kept.size())) << p.x(), p.y(), p.z();
    out.kept.push_back(numbers.at({p.x(), p.y(), p.z()}));
  }
  for (const Surface::Face_index f : surface.faces()) {
    std::array<std::uint32_t, 3> face{};
    int c = 0;
    for (const Surface::Vertex_index v : CGAL::vertices_around_face(surface.halfedge(f), surface)) face[c++] = v.idx();
    out.mesh.faces.push_back(face);
  }
  return out;
}

}  // namespace reachgrasp
