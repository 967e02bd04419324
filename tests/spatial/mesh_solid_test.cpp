// The mesh itself as the solid (mesh_solid.hpp), against geometry of this test's own: the
// distance to every face by projection onto its plane or its edges, the sign by a ray's
// parity, on non-convex meshes (the L-block, the torus, a scanned YCB bottle) and on two
// boxes that overlap. The guide (the distance grid) is held to what it promises near the
// surface: close to the exact distances, continuous, and measuring bodies as the exact
// solid does.
#include "reachgrasp/mesh_solid.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reachgrasp/mesh_file.hpp"
#include "reachgrasp/shape_distance.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

TriangleMesh project_mesh(const std::string& name, double scale) {
  TriangleMesh mesh = read_closed_mesh_file(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/objects/" + name, scale).mesh;
  mesh.vertices.colwise() -= centre_of_mass(mesh);
  return mesh;
}

// The test's own distance to a triangle: to its plane where the foot falls inside it (by
// the signs of the three edge normals' sides), else to its nearest edge.
double triangle_distance(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a).normalized();
  const Vector3d foot = p - n.dot(p - a) * n;
  const auto inside = [&](const Vector3d& u, const Vector3d& v) { return n.dot((v - u).cross(foot - u)) >= 0.0; };
  if (inside(a, b) && inside(b, c) && inside(c, a)) return std::abs(n.dot(p - a));
  return std::min({point_segment(p, a, b).distance, point_segment(p, b, c).distance, point_segment(p, c, a).distance});
}

// Inside by the parity of a ray's crossings (a skew direction: no edge is hit).
bool inside_by_parity(const TriangleMesh& mesh, const Vector3d& p) {
  const Vector3d d = Vector3d(0.5377, 0.8034, 0.2551).normalized();
  int crossings = 0;
  for (const auto& f : mesh.faces) {
    const Vector3d a = mesh.vertices.col(f[0]), e1 = mesh.vertices.col(f[1]) - a, e2 = mesh.vertices.col(f[2]) - a;
    const Vector3d h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Vector3d s = p - a;
    const double u = s.dot(h) / det, v = d.dot(s.cross(e1)) / det;
    if (u < 0.0 || v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(s.cross(e1)) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

double brute_signed_distance(const TriangleMesh& mesh, const Vector3d& p) {
  double least = INFINITY;
  for (const auto& f : mesh.faces)
    least = std::min(least, triangle_distance(p, mesh.vertices.col(f[0]), mesh.vertices.col(f[1]), mesh.vertices.col(f[2])));
  return inside_by_parity(mesh, p) ? -least : least;
}

// Points near the surface: a vertex moved by up to `off` along a random direction.
std::vector<Vector3d> near_points(const TriangleMesh& mesh, double off, int count, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<Eigen::Index> vertex(0, mesh.vertices.cols() - 1);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> length(0.0, off);
  std::vector<Vector3d> points;
  for (int k = 0; k < count; ++k)
    points.push_back(mesh.vertices.col(vertex(random)) +
                     length(random) * Vector3d(normal(random), normal(random), normal(random)).normalized());
  return points;
}

TEST(MeshSolid, PointsAreTheExactSignedDistanceOfANonConvexMesh) {
  for (const auto& [name, scale] : {std::pair{"l_block.obj", 1.0}, {"torus.obj", 1.0}}) {
    SCOPED_TRACE(name);
    const TriangleMesh mesh = project_mesh(name, scale);
    const MeshSolid solid(mesh, {});
    int inside = 0;
    for (const Vector3d& p : near_points(mesh, 15.0, 400, 3)) {
      const Solid::Distance d = solid.point(p);
      const double expected = brute_signed_distance(mesh, p);
      ASSERT_NEAR(d.distance, expected, 1e-9) << p.transpose();
      inside += expected < 0.0;
      // The gradient: stepping along it changes the distance at unit rate.
      EXPECT_NEAR(solid.point(p + 1e-4 * d.direction).distance - d.distance, 1e-4, 2e-6) << p.transpose();
    }
    EXPECT_GT(inside, 40) << "points inside the solid were tested";
    // The torus's hole and the L-block's inner corner (x, y > 20 in the file) are outside
    // it: its hull would hold them.
    const TriangleMesh file = read_closed_mesh_file(std::string(REACHGRASP_SOURCE_DIR) + "/experiments/3d/objects/" + name).mesh;
    const Vector3d hollow = (name == std::string("torus.obj") ? Vector3d::Zero() : Vector3d(40, 35, 15)) - centre_of_mass(file);
    EXPECT_NEAR(solid.point(hollow).distance, brute_signed_distance(mesh, hollow), 1e-9);
    EXPECT_GT(solid.point(hollow).distance, 10.0) << hollow.transpose();
  }
}

// Two boxes that overlap, as one mesh of two parts (a scan's pieces often do): the solid
// is their union, so a point in the overlap near a face of one box that lies inside the
// other is inside, where the face's own side would say out.
TEST(MeshSolid, OverlappingPartsAreTheirUnion) {
  TriangleMesh mesh = box_mesh(Vector3d(40, 20, 20), 4);
  const TriangleMesh other = box_mesh(Vector3d(20, 40, 20), 4);
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.cols());
  mesh.vertices.conservativeResize(3, offset + other.vertices.cols());
  mesh.vertices.rightCols(other.vertices.cols()) = other.vertices;
  for (auto face : other.faces) {
    for (auto& k : face) k += offset;
    mesh.faces.push_back(face);
  }
  const MeshSolid solid(mesh, {});
  // Just beyond the first box's side (y = 10), inside the second box: inside, though that
  // side, 0.5 away, is the nearest face and faces the point.
  EXPECT_NEAR(solid.point(Vector3d(0, 10.5, 0)).distance, -0.5, 1e-9);
  EXPECT_LT(solid.point(Vector3d(0, 15, 5)).distance, 0.0);   // in the second box only
  EXPECT_LT(solid.point(Vector3d(15, 0, 5)).distance, 0.0);   // in the first only
  EXPECT_NEAR(solid.point(Vector3d(15, 15, 0)).distance, 5.0, 1e-9);  // out, in the notch
  EXPECT_LT(solid.guide().point(Vector3d(0, 10.5, 0)).distance, 0.0);
}

// Whether a body meets the solid is decided exactly: one apart from it by less than the
// guide's error still is apart, one crossing the surface or wholly inside meets it; how far
// or how deep is the guide's measure.
TEST(MeshSolid, WhetherABodyMeetsTheSolidIsExactAndHowFarIsTheGuides) {
  const TriangleMesh mesh = project_mesh("torus.obj", 1.0);  // R 30, r 12: the hole is 18 round the axis
  const MeshSolid solid(mesh, {});
  // A segment along the axis through the hole: apart, by 18 less the faceting (beyond the
  // guide's 16 mm band: its measure is the coarse grid's).
  const Solid::Distance axis = solid.segment(Vector3d(0, 0, -20), Vector3d(0, 0, 20));
  EXPECT_GT(axis.distance, 10.0);
  EXPECT_NEAR((axis.witness - Vector3d(0, 0, axis.witness.z())).norm(), 0.0, 1e-9) << "the witness is on the segment";
  // Across the tube (through its core at radius 30) and wholly inside it.
  EXPECT_LT(solid.segment(Vector3d(20, 0, 0), Vector3d(40, 0, 0)).distance, 0.0);
  EXPECT_LT(solid.segment(Vector3d(28, 0, 0), Vector3d(32, 0, 0)).distance, 0.0);
  EXPECT_LT(solid.box(Vector3d(30, 0, 0), Eigen::Matrix3d::Identity(), Vector3d(2, 2, 2)).distance, 0.0);
  // A box in the hole, apart; one over the top, apart; one through the ring, meeting.
  const Solid::Distance in_hole = solid.box(Vector3d::Zero(), Eigen::Matrix3d::Identity(), Vector3d(5, 5, 5));
  EXPECT_GT(in_hole.distance, 0.0);
  EXPECT_NEAR(in_hole.distance, solid.point(in_hole.witness).distance, 0.3) << "the witness is the box's nearest point";
  EXPECT_GT(solid.box(Vector3d(0, 0, 20), Eigen::Matrix3d::Identity(), Vector3d(40, 40, 2)).distance, 5.0);
  EXPECT_LT(solid.box(Vector3d(0, 0, 0), Eigen::Matrix3d::Identity(), Vector3d(40, 2, 2)).distance, 0.0);
  // Grazing: a segment 0.05 above the tube's top (the vertex (30, 0, 12), the surface
  // below it either way) is apart, one 0.05 below meets it, whatever the guide says.
  const double top = 12.0;
  ASSERT_NEAR(brute_signed_distance(mesh, Vector3d(30, 0, top)), 0.0, 1e-9);
  const Vector3d along(0, 1, 0);
  EXPECT_GT(solid.segment(Vector3d(30, 0, top + 0.05) - 3 * along, Vector3d(30, 0, top + 0.05) + 3 * along).distance, 0.0);
  EXPECT_LT(solid.segment(Vector3d(30, 0, top - 0.05) - 3 * along, Vector3d(30, 0, top - 0.05) + 3 * along).distance, 0.0);
}

// The guide near the surface of a scan: within the band, close to the exact distance
// (this grid's own error: p99 0.08 mm, worst 0.28 on the mustard bottle at 1.7 mm
// spacing), continuous, and its bound below the exact value where its nodes are exact.
TEST(MeshSolid, TheGuideIsCloseToTheExactDistanceNearAScan) {
  const TriangleMesh mesh = project_mesh("ycb/YcbMustardBottle.obj", 1000.0);
  const MeshSolid solid(mesh, {});
  const Solid& guide = solid.guide();
  ASSERT_NE(&guide, &solid);
  std::vector<double> errors;
  int above_bound = 0;
  for (const Vector3d& p : near_points(mesh, 14.0, 4000, 11)) {
    const double exact = solid.point(p).distance;
    if (exact < -solid.inner_band() || exact > solid.band()) continue;
    errors.push_back(std::abs(guide.point(p).distance - exact));
    above_bound += guide.point_bound(p) > exact + 1e-6;
  }
  ASSERT_GT(errors.size(), 2000u);
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors[errors.size() * 99 / 100], 0.15);
  EXPECT_LT(errors.back(), 0.5);
  EXPECT_LT(above_bound, static_cast<int>(errors.size()) / 200) << "the bound holds but at a few medial points";
  // Continuous: a small step changes the value by about as much.
  for (const Vector3d& p : near_points(mesh, 10.0, 500, 12)) {
    const Vector3d step(1e-3, -2e-3, 1.5e-3);
    EXPECT_LT(std::abs(guide.point(p + step).distance - guide.point(p).distance), 2.0 * step.norm()) << p.transpose();
  }
}

// The guide measures bodies near the surface as the exact distances of their points do
// (the least over dense samples of the body: from above, within the samples' spacing), and
// the solid's verdict agrees with those samples wherever they are clear of 0.3 mm.
TEST(MeshSolid, TheGuideMeasuresBodiesAsTheirPointsExactDistancesDo) {
  const TriangleMesh mesh = project_mesh("ycb/YcbMustardBottle.obj", 1000.0);
  const MeshSolid solid(mesh, {});
  const Solid& guide = solid.guide();
  std::mt19937 random(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto least_of = [&](const std::vector<Vector3d>& samples) {
    double least = INFINITY;
    for (const Vector3d& x : samples) least = std::min(least, solid.point(x).distance);
    return least;
  };
  int measured = 0;
  for (const Vector3d& p : near_points(mesh, 12.0, 60, 5)) {
    const Vector3d u = Vector3d(normal(random), normal(random), normal(random)).normalized();
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(normal(random), u).toRotationMatrix();
    const Vector3d half(4, 6, 9);
    std::vector<Vector3d> segment_samples, box_samples;
    for (int s = 0; s <= 300; ++s) segment_samples.push_back(p + 30.0 * u * s / 300.0);
    for (int axis = 0; axis < 3; ++axis)
      for (const double side : {-1.0, 1.0})
        for (int a = 0; a <= 12; ++a)
          for (int b = 0; b <= 12; ++b) {
            Vector3d y;
            y[axis] = side * half[axis];
            y[(axis + 1) % 3] = half[(axis + 1) % 3] * (2.0 * a / 12 - 1.0);
            y[(axis + 2) % 3] = half[(axis + 2) % 3] * (2.0 * b / 12 - 1.0);
            box_samples.push_back(p + rotation * y);
          }
    const double segment_least = least_of(segment_samples), box_least = least_of(box_samples);
    const double segment = solid.segment(p, p + 30.0 * u).distance, box = solid.box(p, rotation, half).distance;
    if (segment_least > 0.3) EXPECT_GT(segment, 0.0) << p.transpose();
    if (segment_least < -0.3) EXPECT_LT(segment, 0.0) << p.transpose();
    if (box_least > 0.3) EXPECT_GT(box, 0.0) << p.transpose();
    if (box_least < -0.3) EXPECT_LT(box, 0.0) << p.transpose();
    if (segment_least > 0.0 && segment_least < solid.band()) {
      EXPECT_NEAR(guide.segment(p, p + 30.0 * u).distance, segment_least, 0.3) << p.transpose();
      ++measured;
    }
    if (box_least > 0.0 && box_least < solid.band())
      EXPECT_NEAR(guide.box(p, rotation, half).distance, box_least, 0.5) << p.transpose();
  }
  EXPECT_GT(measured, 10);
}

}  // namespace
}  // namespace reachgrasp
