// The support plane (support_plane.hpp) as a solid: each query's distance is the least
// height above the plane of points of the query this test enumerates itself (a box's
// corners, a convex body's vertices, points sampled inside them), attained at the witness;
// and the plane under a point set, and the axes experiment files name it by.
#include "reachgrasp/support_plane.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reachgrasp/axis_text.hpp"
#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

// A convex body of which SupportPlane reads only the vertices (a tetrahedron here).
class Tetrahedron final : public ConvexBody {
 public:
  explicit Tetrahedron(std::vector<Vector3d> vertices)
      : ConvexBody(std::move(vertices), {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}) {}
  SegmentBox segment(const BodyPose&, const Vector3d&, const Vector3d&) const override { return {}; }
  BoxPair box(const BodyPose&, const Vector3d&, const Eigen::Matrix3d&, const Vector3d&) const override { return {}; }
  BoxPair convex(const BodyPose&, const ConvexBody&, const BodyPose&) const override { return {}; }
};

class SupportPlanes : public ::testing::Test {
 protected:
  std::mt19937_64 random{17};
  Vector3d point(double span) {
    std::uniform_real_distribution<double> u(-span, span);
    return {u(random), u(random), u(random)};
  }
  double unit() { return std::uniform_real_distribution<double>(-1.0, 1.0)(random); }
};

TEST_F(SupportPlanes, EachQueryIsTheHeightOfItsLowestPointAttainedAtTheWitness) {
  const Vector3d normal = Vector3d(0.3, -0.4, 1.0).normalized();
  const SupportPlane plane(normal, 7.0, 1.0);
  const auto height = [&](const Vector3d& x) { return normal.dot(x) + 7.0; };
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d a = point(40.0), b = point(40.0);
    EXPECT_NEAR(plane.point(a).distance, height(a), 1e-12);
    EXPECT_NEAR(plane.segment(a, b).distance, std::min(height(a), height(b)), 1e-12);
    for (int s = 0; s <= 20; ++s) EXPECT_LE(plane.segment(a, b).distance, height(a + (b - a) * (s / 20.0)) + 1e-12);

    const Eigen::Matrix3d rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Vector3d half = point(10.0).cwiseAbs() + Vector3d::Constant(0.5);
    double lowest_corner = INFINITY;
    for (int bits = 0; bits < 8; ++bits) {
      const Vector3d y((bits & 1 ? 1 : -1) * half.x(), (bits & 2 ? 1 : -1) * half.y(), (bits & 4 ? 1 : -1) * half.z());
      lowest_corner = std::min(lowest_corner, height(a + rotation * y));
    }
    const Solid::Distance box = plane.box(a, rotation, half);
    EXPECT_NEAR(box.distance, lowest_corner, 1e-9);
    EXPECT_NEAR(height(box.witness), box.distance, 1e-9);
    EXPECT_EQ(box.direction, normal);
    for (int s = 0; s < 20; ++s)
      EXPECT_LE(box.distance, height(a + rotation * half.cwiseProduct(Vector3d(unit(), unit(), unit()))) + 1e-9);

    const Tetrahedron body({point(5.0), point(5.0), point(5.0), point(5.0)});
    BodyPose pose;
    pose.a = b;
    pose.rotation = rotation;
    double lowest_vertex = INFINITY;
    for (const Vector3d& v : body.vertices()) lowest_vertex = std::min(lowest_vertex, height(b + rotation * v));
    const Solid::Distance convex = plane.convex(body, pose);
    EXPECT_NEAR(convex.distance, lowest_vertex, 1e-9);
    EXPECT_NEAR(height(convex.witness), convex.distance, 1e-9);
  }
  // The half-space's box: below the plane along an axis normal, unbounded otherwise.
  const SupportPlane table(Vector3d::UnitZ(), 5.0, 0.0);
  EXPECT_EQ(table.upper().z(), -5.0);
  EXPECT_TRUE(std::isinf(table.lower().z()) && std::isinf(plane.upper().z()));
  EXPECT_THROW(SupportPlane(Vector3d(0, 0, 2), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SupportPlane(Vector3d::UnitZ(), 0.0, -1.0), std::invalid_argument);
}

TEST_F(SupportPlanes, ThePlaneUnderPointsIsGapBelowTheLowestOfThem) {
  Eigen::Matrix3Xd points(3, 50);
  for (Eigen::Index k = 0; k < points.cols(); ++k) points.col(k) = point(30.0);
  const SupportPlane plane = SupportPlane::under(points, Vector3d(0.0, 0.0, 1e200), 2.5, 1.0);
  EXPECT_EQ(plane.normal(), Vector3d::UnitZ());
  double lowest = INFINITY;
  for (Eigen::Index k = 0; k < points.cols(); ++k) lowest = std::min(lowest, plane.height(points.col(k)));
  EXPECT_NEAR(lowest, 2.5, 1e-12);
  EXPECT_EQ(plane.clearance(), 1.0);
  EXPECT_THROW(SupportPlane::under(points, Vector3d::Zero(), 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(SupportPlane::under(points, Vector3d::UnitZ(), -1.0, 0.0), std::invalid_argument);
}

TEST(AxisText, NamesAndTripletsAreUnitVectorsAndAnythingElseIsNone) {
  EXPECT_EQ(parse_axis("z"), Vector3d::UnitZ());
  EXPECT_EQ(parse_axis(" -y "), -Vector3d::UnitY());
  EXPECT_EQ(parse_axis("0 0 3"), Vector3d::UnitZ());
  const std::optional<Vector3d> diagonal = parse_axis("1e200 1e200 0");  // overflows a plain norm
  ASSERT_TRUE(diagonal);
  EXPECT_NEAR((*diagonal - Vector3d(1, 1, 0).normalized()).norm(), 0.0, 1e-15);
  for (const char* bad : {"", "w", "--x", "0 0 0", "1 2", "1 2 3 4", "1 inf 0", "1 nan 0", "1 2 3x", "1e999 0 0"})
    EXPECT_FALSE(parse_axis(bad)) << bad;
}

}  // namespace
}  // namespace reachgrasp
