// Closed triangle meshes (mesh.hpp): the generated primitives bound what they should (the
// implicit surface, the volume, Euler's V - E + F = 2, inward normals), and each thing
// that keeps a mesh from bounding a solid is named.
#include "reachgrasp/mesh.hpp"
#include "mesh_volume.hpp"

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

using testing::enclosed_volume;

long euler_characteristic(const TriangleMesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const auto& f : mesh.faces)
    for (int e = 0; e < 3; ++e) edges.insert(std::minmax(f[e], f[(e + 1) % 3]));
  return static_cast<long>(mesh.vertices.cols()) - static_cast<long>(edges.size()) + static_cast<long>(mesh.faces.size());
}

// A tetrahedron wound outward.
TriangleMesh tetrahedron() {
  TriangleMesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << 0, 1, 0, 0,  //
      0, 0, 1, 0,               //
      0, 0, 0, 1;
  mesh.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

void expect_bounds_a_solid(const TriangleMesh& mesh, double expected_volume, double tolerance) {
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  EXPECT_EQ(euler_characteristic(mesh), 2);
  EXPECT_NEAR(enclosed_volume(mesh), expected_volume, tolerance * expected_volume);
  const ContactSurface surface = mesh_surface(mesh);
  ASSERT_EQ(surface.size(), static_cast<std::size_t>(mesh.vertices.cols()));
  // Convex and centred on the origin: every inward normal points to the inner side of the
  // point's own tangent plane, towards the origin.
  for (std::size_t k = 0; k < surface.size(); ++k) EXPECT_GT(-surface.normal(k).dot(surface.point(k)), 0.0) << k;
}

TEST(MeshPrimitives, BoundTheSolidsTheyName) {
  constexpr double kPi = std::numbers::pi;
  expect_bounds_a_solid(sphere_mesh(2.0, 64, 32), 4.0 / 3.0 * kPi * 8.0, 0.01);
  expect_bounds_a_solid(box_mesh(Vector3d(2, 3, 4), 5), 24.0, 1e-12);
  // A cylinder of n segments is the prism over the inscribed n-gon.
  expect_bounds_a_solid(cylinder_mesh(1.5, 4.0, 48, 3), 24 * 1.5 * 1.5 * std::sin(2 * kPi / 48) * 4.0, 1e-12);
  expect_bounds_a_solid(superquadric_mesh(Vector3d(1, 2, 3), 1.0, 1.0, 40, 20), 4.0 / 3.0 * kPi * 6.0, 0.02);
  // Boxy superquadrics (e -> 0) approach the box 2a x 2b x 2c, from inside.
  const TriangleMesh boxy = superquadric_mesh(Vector3d(1, 2, 3), 0.2, 0.2, 64, 32);
  expect_bounds_a_solid(boxy, 48.0, 0.1);
  EXPECT_LT(enclosed_volume(boxy), 48.0);
}

TEST(MeshPrimitives, SuperquadricVerticesLieOnTheImplicitSurface) {
  for (const auto& [e1, e2] : {std::pair{1.0, 1.0}, std::pair{0.5, 1.5}, std::pair{2.0, 0.3}}) {
    const Vector3d r(1.5, 0.7, 2.0);
    const TriangleMesh mesh = superquadric_mesh(r, e1, e2, 24, 12);
    for (Eigen::Index k = 0; k < mesh.vertices.cols(); ++k) {
      const Vector3d p = mesh.vertices.col(k).cwiseQuotient(r).cwiseAbs();
      const double f = std::pow(std::pow(p.x(), 2 / e2) + std::pow(p.y(), 2 / e2), e2 / e1) + std::pow(p.z(), 2 / e1);
      EXPECT_NEAR(f, 1.0, 1e-9) << "e1 = " << e1 << ", e2 = " << e2 << ", vertex " << k;
    }
  }
}

TEST(MeshSurface, GivesInwardNormalsAndEdgeNeighbours) {
  const ContactSurface surface = mesh_surface(tetrahedron());
  ASSERT_EQ(surface.size(), 4u);
  const Vector3d centroid(0.25, 0.25, 0.25);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(surface.neighbours(k).size(), 3u);  // every vertex of a tetrahedron shares an edge with the others
    EXPECT_GT(surface.normal(k).dot(centroid - surface.point(k)), 0.0) << k;
  }
  // The corner at the origin: its three faces have equal areas, so its normal is the diagonal.
  EXPECT_NEAR((surface.normal(0) - Vector3d::Constant(1.0 / std::sqrt(3.0))).norm(), 0.0, 1e-12);
  // Faces of a box's face share one inward normal at the face's inner vertices.
  const ContactSurface box = mesh_surface(box_mesh(Vector3d(2, 2, 2), 4));
  int inner = 0;
  for (std::size_t k = 0; k < box.size(); ++k)
    if (std::abs(box.point(k).z() - 1.0) < 1e-12 && box.point(k).head<2>().cwiseAbs().maxCoeff() < 0.9) {
      ++inner;
      EXPECT_NEAR((box.normal(k) - Vector3d(0, 0, -1)).norm(), 0.0, 1e-12) << k;
    }
  EXPECT_EQ(inner, 9);
}

TEST(MeshProblem, NamesWhatKeepsAMeshFromBoundingASolid) {
  const auto problem = [](const TriangleMesh& mesh) { return mesh_problem(mesh).value_or("(none)"); };
  TriangleMesh empty;
  EXPECT_EQ(problem(empty), "no face");

  TriangleMesh nan = tetrahedron();
  nan.vertices(1, 2) = std::nan("");
  EXPECT_EQ(problem(nan), "vertex 2 is not finite");

  TriangleMesh range = tetrahedron();
  range.faces[3][2] = 7;
  EXPECT_EQ(problem(range), "face 3: vertex 7 out of range (4 vertices)");

  TriangleMesh repeated = tetrahedron();
  repeated.faces[1] = {0, 1, 1};
  EXPECT_NE(problem(repeated).find("face 1 (0, 1, 1) is degenerate"), std::string::npos) << problem(repeated);

  TriangleMesh flat = tetrahedron();
  flat.vertices.col(3) = Vector3d(0.5, 0.5, 0.0);  // face (1, 2, 3) on a line
  EXPECT_NE(problem(flat).find("is degenerate"), std::string::npos) << problem(flat);

  TriangleMesh open = tetrahedron();
  open.faces.pop_back();
  EXPECT_EQ(problem(open), "open: edge (1, 2) has one face");

  TriangleMesh fin = tetrahedron();  // a fourth vertex's fin on edge (0, 1)
  fin.vertices.conservativeResize(3, 5);
  fin.vertices.col(4) = Vector3d(0.5, -1.0, -1.0);
  fin.faces.push_back({0, 1, 4});
  EXPECT_EQ(problem(fin), "not manifold: edge (0, 1) has 3 faces");

  TriangleMesh flipped = tetrahedron();
  std::swap(flipped.faces[2][1], flipped.faces[2][2]);
  EXPECT_NE(problem(flipped).find("inconsistent orientation"), std::string::npos) << problem(flipped);

  TriangleMesh stray = tetrahedron();
  stray.vertices.conservativeResize(3, 5);
  stray.vertices.col(4) = Vector3d(5, 5, 5);
  EXPECT_EQ(problem(stray), "vertex 4 is in no face");

  TriangleMesh inward = tetrahedron();
  for (auto& f : inward.faces) std::swap(f[1], f[2]);
  EXPECT_EQ(problem(inward), "faces wound inward (the enclosed volume is not positive): reverse them");
  EXPECT_THROW(mesh_surface(inward), std::invalid_argument);
}

TEST(MeshPrimitives, RefuseSizesAndCountsOutOfRange) {
  EXPECT_THROW(sphere_mesh(0.0, 8, 4), std::invalid_argument);
  EXPECT_THROW(sphere_mesh(1.0, 2, 4), std::invalid_argument);
  EXPECT_THROW(superquadric_mesh(Vector3d(1, 1, 1), 2.5, 1.0, 8, 4), std::invalid_argument);
  EXPECT_THROW(cylinder_mesh(1.0, -1.0, 8, 1), std::invalid_argument);
  EXPECT_THROW(box_mesh(Vector3d(1, 0, 1), 2), std::invalid_argument);
}

// Scans as published (repair_mesh): a consistently inward mesh, faces wound against their
// neighbours and small holes are made into the closed outward solid they mean, every
// vertex keeping its number; a hole longer than max_hole, or nothing wrong, is left alone.
class MeshRepairs : public ::testing::Test {
 protected:
  const TriangleMesh box = box_mesh(Vector3d(4, 3, 2), 3);  // 9 squares a face, 108 faces
  const double volume = 24.0;
  static void reverse(std::array<std::uint32_t, 3>& face) { std::swap(face[1], face[2]); }
  // The vertices repair_mesh kept must be the ones it was given, in order.
  void expect_numbers_kept(const TriangleMesh& repaired) const {
    ASSERT_GE(repaired.vertices.cols(), box.vertices.cols());
    EXPECT_EQ(repaired.vertices.leftCols(box.vertices.cols()), box.vertices);
  }
};

TEST_F(MeshRepairs, ASoundMeshIsLeftAsItIs) {
  TriangleMesh mesh = box;
  EXPECT_TRUE(repair_mesh(mesh).empty());
  EXPECT_EQ(mesh.faces, box.faces);
}

TEST_F(MeshRepairs, AMeshWoundInwardIsReversed) {
  TriangleMesh mesh = box;
  for (auto& face : mesh.faces) reverse(face);
  ASSERT_NE(mesh_problem(mesh), std::nullopt);
  const std::vector<std::string> notes = repair_mesh(mesh);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("wound inward"), std::string::npos) << notes[0];
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  EXPECT_NEAR(enclosed_volume(mesh), volume, 1e-12);
  expect_numbers_kept(mesh);
}

TEST_F(MeshRepairs, FacesWoundAgainstTheirNeighboursAreReWound) {
  TriangleMesh mesh = box;
  for (std::size_t f = 0; f < mesh.faces.size(); f += 7) reverse(mesh.faces[f]);  // 16 of 108, scattered
  ASSERT_NE(mesh_problem(mesh), std::nullopt);
  const std::vector<std::string> notes = repair_mesh(mesh);
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  EXPECT_NEAR(enclosed_volume(mesh), volume, 1e-12);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("re-wound"), std::string::npos) << notes[0];
  // Face 0 was among the reversed, so the breadth-first pass re-winds the other 92 to agree
  // with it, and the whole is then reversed: the outcome is the box's own winding.
  EXPECT_EQ(mesh.faces, box.faces);
}

TEST_F(MeshRepairs, ASmallHoleIsClosedByAFanRoundANewVertex) {
  // Two triangles of one square of a face of a finer box: a hole of 4 edges in a plane,
  // 2 (0.25 + 0.1875) = 0.875 round, 0.16 of the diagonal sqrt(29).
  const TriangleMesh fine = box_mesh(Vector3d(4, 3, 2), 16);
  TriangleMesh mesh = fine;
  mesh.faces.erase(mesh.faces.begin() + 4, mesh.faces.begin() + 6);
  ASSERT_NE(mesh_problem(mesh).value_or("").find("open"), std::string::npos);
  const std::vector<std::string> notes = repair_mesh(mesh);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("closed 1 hole (4 edges)"), std::string::npos) << notes[0];
  EXPECT_NE(notes[0].find("new vertices " + std::to_string(fine.vertices.cols())), std::string::npos) << notes[0];
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  ASSERT_EQ(mesh.vertices.cols(), fine.vertices.cols() + 1);
  EXPECT_EQ(mesh.vertices.leftCols(fine.vertices.cols()), fine.vertices) << "every vertex keeps its number";
  EXPECT_NEAR(enclosed_volume(mesh), volume, 1e-12) << "a planar hole's fan restores the volume";
  EXPECT_EQ(mesh.faces.size(), fine.faces.size() + 2);
}

TEST_F(MeshRepairs, AHoleLongerThanMaxHoleStaysOpenAndTheWindingOfAnOpenMeshIsLeft) {
  // One square of a face (its two triangles share their longest edge); the rest wound
  // inward.
  TriangleMesh mesh = box;
  double round = 0.0, diagonal = 0.0;
  for (const std::size_t f : {4, 5})
    for (int e = 0; e < 3; ++e) {
      const double length = (mesh.vertices.col(mesh.faces[f][e]) - mesh.vertices.col(mesh.faces[f][(e + 1) % 3])).norm();
      round += length;
      diagonal = std::max(diagonal, length);
    }
  const double fraction = (round - 2.0 * diagonal) / std::sqrt(29.0);  // of the box's diagonal
  mesh.faces.erase(mesh.faces.begin() + 4, mesh.faces.begin() + 6);
  for (auto& face : mesh.faces) reverse(face);
  TriangleMesh kept = mesh;
  EXPECT_TRUE(repair_mesh(kept, MeshRepair{0.99 * fraction}).empty());
  EXPECT_NE(mesh_problem(kept).value_or("").find("open"), std::string::npos);
  EXPECT_EQ(kept.faces, mesh.faces) << "an open part's volume says nothing of its winding";
  const std::vector<std::string> notes = repair_mesh(mesh, MeshRepair{1.01 * fraction});
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("closed 1 hole (4 edges)"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("wound inward"), std::string::npos) << notes[1];
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  EXPECT_NEAR(enclosed_volume(mesh), volume, 1e-12);
  expect_numbers_kept(mesh);
}

TEST_F(MeshRepairs, EachPartIsWoundOutwardOnItsOwn) {
  TriangleMesh mesh = box;
  const TriangleMesh far = tetrahedron();
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.cols());
  mesh.vertices.conservativeResize(3, offset + 4);
  mesh.vertices.rightCols(4) = far.vertices.colwise() + Vector3d(10, 0, 0);
  for (auto face : far.faces) {
    for (auto& k : face) k += offset;
    reverse(face);
    mesh.faces.push_back(face);
  }
  const std::vector<std::string> notes = repair_mesh(mesh);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("reversed 1 of its 2 parts"), std::string::npos) << notes[0];
  EXPECT_EQ(mesh_problem(mesh), std::nullopt);
  EXPECT_NEAR(enclosed_volume(mesh), volume + 1.0 / 6.0, 1e-9);
}

}  // namespace
}  // namespace reachgrasp
