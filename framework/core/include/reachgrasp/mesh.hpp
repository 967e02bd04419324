#pragma once
// Closed triangle meshes as the surfaces of 3-D objects (issue 14, first slice): the
// checks a mesh must pass, the contact surface it gives (DESIGN §1.1: points, inward
// normals, the neighbour graph the ICR grows over), and generated primitives. Files are
// read elsewhere (assimp, on demand); everything here is Eigen alone.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/contact_surface.hpp"

namespace reachgrasp {

// Vertices (one column each) and triangles (three vertex indices, counter-clockwise seen
// from outside the solid they bound).
struct TriangleMesh {
  Eigen::Matrix3Xd vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;
};

// What keeps a mesh from bounding a solid, in words that name the vertex, face or edge
// (indices from 0), or nullopt when it bounds one. In order: no face; a vertex not finite;
// a face index out of range; a degenerate face (a repeated index, or an area below 1e-12
// of the mesh's squared size); an edge of one face (the mesh is open) or of more than two
// (not manifold); two faces that wind the same way along their common edge (inconsistent
// orientation); a vertex that no face uses; faces wound inward (negative enclosed volume).
std::optional<std::string> mesh_problem(const TriangleMesh& mesh);

// What repair_mesh may change in a scanned mesh as published.
struct MeshRepair {
  // Close boundary loops (holes) at most this long, as a fraction of the diagonal of the
  // mesh's bounding box (0: none; a hole a fifth of the diagonal round is ~6 % of it across).
  double max_hole = 0.2;
};

// Makes a mesh as published bound the solid it means, where that is unambiguous, and says
// what it did, one sentence each (none: the mesh is unchanged):
// 1. Orientation: within each connected part (faces joined by edges of two faces), faces
//    are re-wound to agree with the part's first face, breadth-first; a part that cannot be
//    (a Möbius band) is left as it is.
// 2. Holes: every boundary loop (edges of one face, traced round) no longer than
//    max_hole is closed by a fan of faces round a new vertex at its centroid. New vertices
//    are numbered after the others, so every vertex keeps its number.
// 3. Winding: each part whose enclosed volume (once closed) is negative is reversed; a
//    part is taken as solid, never as a cavity of another.
// Anything else (an edge of three faces, a hole too large, degenerate faces) is left for
// mesh_problem to name.
std::vector<std::string> repair_mesh(TriangleMesh& mesh, const MeshRepair& options = {});

// The contact surface of a mesh that mesh_problem accepts (std::invalid_argument
// otherwise, with its words): the vertices as points, each with the unit inward normal
// (the negated sum of its faces' area-weighted outward normals), its neighbours the
// vertices it shares an edge with.
ContactSurface mesh_surface(const TriangleMesh& mesh);

// The centre of mass of the solid a closed mesh bounds (uniform density: the volume
// centroid, by signed tetrahedra from the origin).
Eigen::Vector3d centre_of_mass(const TriangleMesh& mesh);

// The mesh with every triangle split into four at its edges' midpoints (shared between
// neighbouring faces), repeated until it has at least `vertices` vertices: the same
// surface, piecewise flat as before, with more contact candidates. Unchanged when it has
// as many already (or no face).
TriangleMesh subdivide_mesh(TriangleMesh mesh, std::size_t vertices);

// Generated primitives, centred on the origin, closed and wound outward; `around` and
// `along` count the segments round the z axis and along it (>= 3 and >= 2).
//
// The superquadric (|x/a|^(2/e2) + |y/b|^(2/e2))^(e2/e1) + |z/c|^(2/e1) = 1 of semi-axes
// `radii` = (a, b, c) and exponents e1 (along z) and e2 (round it), both in (0, 2]: from
// its parametrisation x = a cos^e1(η) cos^e2(ω), y = b cos^e1(η) sin^e2(ω), z = c sin^e1(η)
// (signed powers), η over `along` rings between the poles, ω over `around` meridians.
// e1 = e2 = 1 is the ellipsoid, with equal radii the sphere.
TriangleMesh superquadric_mesh(const Eigen::Vector3d& radii, double e1, double e2, std::size_t around,
                               std::size_t along);
TriangleMesh sphere_mesh(double radius, std::size_t around, std::size_t along);
// A cylinder of the z axis: radius, height, `around` segments round it and `along`
// (>= 1) along its side, each cap a fan round its centre.
TriangleMesh cylinder_mesh(double radius, double height, std::size_t around, std::size_t along);
// A box of edge lengths `size`, each face a grid of `per_edge` x `per_edge` squares split
// into triangles (>= 1); the faces share their edges' vertices.
TriangleMesh box_mesh(const Eigen::Vector3d& size, std::size_t per_edge);

}  // namespace reachgrasp
