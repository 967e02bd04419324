// reachgrasp_spatial's convex mesh bodies (fcl_convex.hpp: qhull hull, FCL distances, depths
// by separating axes) against the project's exact box geometry, which shares no code with
// them: a box given as the hull of its 8 corners must have segment_box's, box_box's and
// Prism::box's distances when apart, meet what they meet, and its distances must change
// along the reported direction; meeting, no sampled direction may separate two shapes by
// less than the depth reported.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reachgrasp/fcl_convex.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/prism.hpp"
#include "reachgrasp/shape_distance.hpp"

namespace reachgrasp::urdf_hand {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kTolerance = 1e-5;  // FCL's GJK stops at 1e-6 relative; lengths here are ~1-10

// A five-lobed star of 200 vertices, radius 4.3 to 10, 3 thick: non-convex.
Prism star_prism() {
  std::vector<Eigen::Vector2d> star;
  for (int k = 0; k < 200; ++k) {
    const double phi = 2.0 * M_PI * k / 200.0, r = 6.0 / (1.0 + 0.4 * std::cos(5.0 * phi));
    star.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  return Prism(star, 3.0);
}

// How far the points `second` must move along the unit u to clear the convex hull of
// `first` along u: max first · u − min second · u.
double overlap(const std::vector<Vector3d>& first, const std::vector<Vector3d>& second, const Vector3d& u) {
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (const Vector3d& v : first) top = std::max(top, v.dot(u));
  for (const Vector3d& v : second) bottom = std::min(bottom, v.dot(u));
  return top - bottom;
}

// The penetration depth of two convex hulls that meet (the shortest translation of the
// second that separates them), from above: the smallest overlap over 4000 directions
// spread over the sphere, each of the 40 best then refined by random steps of shrinking
// size. Every direction overlaps at least the depth, so this is never below it.
double sampled_depth(const std::vector<Vector3d>& first, const std::vector<Vector3d>& second) {
  std::vector<std::pair<double, Vector3d>> sampled;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {  // a Fibonacci sphere
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z), phi = k * M_PI * (3.0 - std::sqrt(5.0));
    const Vector3d u(r * std::cos(phi), r * std::sin(phi), z);
    sampled.emplace_back(overlap(first, second, u), u);
  }
  std::partial_sort(sampled.begin(), sampled.begin() + 40, sampled.end(),
                    [](const auto& x, const auto& y) { return x.first < y.first; });
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal;
  double best = std::numeric_limits<double>::infinity();
  for (int start = 0; start < 40; ++start) {
    auto [o, at] = sampled[static_cast<std::size_t>(start)];
    for (double size = 0.05; size > 1e-9; size *= 0.9)
      for (int k = 0; k < 10; ++k) {
        const Vector3d u = (at + size * Vector3d(normal(random), normal(random), normal(random))).normalized();
        if (const double moved = overlap(first, second, u); moved < o) o = moved, at = u;
      }
    best = std::min(best, o);
  }
  return best;
}

struct Box {
  Vector3d centre, half_extents;
  Matrix3d rotation;
};

class BoxHulls : public ::testing::Test {
 protected:
  std::mt19937_64 random{20261215};
  Vector3d uniform(double low, double high) {
    std::uniform_real_distribution<double> u(low, high);
    return {u(random), u(random), u(random)};
  }
  Box random_box(double spread) {
    const Eigen::Quaterniond q(Eigen::Vector4d(uniform(-1, 1).x(), uniform(-1, 1).x(), uniform(-1, 1).x(), 1.0).normalized());
    return {uniform(-spread, spread), uniform(0.3, 2.0), q.toRotationMatrix()};
  }
  // The box as a convex body: its corners (and its centre and face centres, which the hull
  // must drop) in its own frame, placed at its pose.
  static std::shared_ptr<const FclConvexBody> hull(const Box& box, BodyPose& pose) {
    Eigen::Matrix3Xd points(3, 15);
    for (int k = 0; k < 8; ++k)
      points.col(k) = box.half_extents.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
    points.col(8).setZero();
    for (int axis = 0; axis < 3; ++axis) {
      points.col(9 + 2 * axis) = box.half_extents[axis] * Vector3d::Unit(axis);
      points.col(10 + 2 * axis) = -box.half_extents[axis] * Vector3d::Unit(axis);
    }
    pose.a = box.centre;
    pose.rotation = box.rotation;
    return FclConvexBody::hull_of(points);
  }
  static std::vector<Vector3d> corners(const Box& box) {
    std::vector<Vector3d> out;
    for (int k = 0; k < 8; ++k)
      out.push_back(box.centre + box.rotation * box.half_extents.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)));
    return out;
  }
};

TEST_F(BoxHulls, AreTheirCornersAndTwelveEdges) {
  BodyPose pose;
  const auto body = hull(random_box(1.0), pose);
  EXPECT_EQ(body->vertices().size(), 8u);
  EXPECT_EQ(body->edges().size(), 12u);  // qhull merges each face's two triangles
  EXPECT_THROW(FclConvexBody::hull_of(Eigen::Matrix3Xd::Random(3, 3)), std::invalid_argument);
  Eigen::Matrix3Xd flat = Eigen::Matrix3Xd::Random(3, 20);
  flat.row(2).setZero();
  EXPECT_THROW(FclConvexBody::hull_of(flat), std::invalid_argument);
}

TEST_F(BoxHulls, SegmentsGetSegmentBoxDistances) {
  int apart = 0, meeting = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Box box = random_box(0.5);
    BodyPose pose;
    const auto body = hull(box, pose);
    const Vector3d a = uniform(-4, 4), b = trial % 10 == 0 ? a : Vector3d(uniform(-4, 4));
    const SegmentBox exact = segment_box(a, b, box.centre, box.rotation, box.half_extents);
    const SegmentBox fcl = body->segment(pose, a, b);
    if (exact.distance > 1e-3) {
      ++apart;
      ASSERT_NEAR(fcl.distance, exact.distance, kTolerance) << "trial " << trial;
      EXPECT_NEAR((fcl.on_segment - fcl.on_box).norm(), exact.distance, kTolerance);
      EXPECT_GT(fcl.direction.dot(exact.direction), 1.0 - 1e-4) << "trial " << trial;
    } else if (exact.distance < -1e-3) {
      ++meeting;
      ASSERT_LT(fcl.distance, 0.0) << "trial " << trial;
    }
    // Translating the segment along `direction` increases the distance at rate 1.
    if (std::abs(exact.distance) > 1e-2) {
      const double step = 1e-4;
      const Vector3d shift = step * fcl.direction;
      const double moved = body->segment(pose, a + shift, b + shift).distance;
      EXPECT_NEAR((moved - fcl.distance) / step, 1.0, 0.05) << "trial " << trial << ", distance " << fcl.distance;
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(meeting, 100);
}

TEST_F(BoxHulls, BoxesAndHullsGetBoxBoxDistances) {
  int apart = 0, meeting = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Box first = random_box(2.0), second = random_box(2.0);
    BodyPose first_pose, second_pose;
    const auto first_body = hull(first, first_pose), second_body = hull(second, second_pose);
    const BoxPair exact = box_box(first.centre, first.rotation, first.half_extents, second.centre, second.rotation,
                                  second.half_extents);
    const BoxPair with_box = first_body->box(first_pose, second.centre, second.rotation, second.half_extents);
    const BoxPair with_hull = first_body->convex(first_pose, *second_body, second_pose);
    for (const BoxPair* fcl : {&with_box, &with_hull}) {
      if (exact.distance > 1e-3) {
        ASSERT_NEAR(fcl->distance, exact.distance, kTolerance) << "trial " << trial;
        EXPECT_GT(fcl->direction.dot(exact.direction), 1.0 - 1e-4) << "trial " << trial;
      } else if (exact.distance < -1e-3) {
        ASSERT_LT(fcl->distance, 0.0) << "trial " << trial;
      }
    }
    apart += exact.distance > 1e-3, meeting += exact.distance < -1e-3;
    if (std::abs(exact.distance) > 1e-2) {  // moving the first box along `direction`
      const double step = 1e-4;
      BodyPose moved = first_pose;
      moved.a += step * with_hull.direction;
      const double after = first_body->convex(moved, *second_body, second_pose).distance;
      EXPECT_NEAR((after - with_hull.distance) / step, 1.0, 0.05) << "trial " << trial;
    }
  }
  EXPECT_GT(apart, 300);
  EXPECT_GT(meeting, 100);
}

// Around a star-shaped prism (non-convex), the hull of a box gets Prism::box's distance
// when apart, and a depth when the box meets it.
TEST_F(BoxHulls, PrismsGetPrismBoxDistances) {
  const Prism prism = star_prism();
  int apart = 0, meeting = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Box box = random_box(11.0);
    BodyPose pose;
    const auto body = hull(box, pose);
    const Prism::Distance exact = prism.box(box.centre, box.rotation, box.half_extents);
    const Prism::Distance fcl = prism.convex(*body, pose);
    if (exact.distance > 1e-3) {
      ++apart;
      ASSERT_NEAR(fcl.distance, exact.distance, kTolerance) << "trial " << trial;
      EXPECT_GT(fcl.direction.dot(exact.direction), 1.0 - 1e-4) << "trial " << trial;
      EXPECT_NEAR(prism.point(fcl.witness).distance, 0.0, 2.0 * exact.distance + kTolerance);
    } else if (exact.distance < -1e-3) {
      ++meeting;
      ASSERT_LT(fcl.distance, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GT(apart, 300);
  EXPECT_GT(meeting, 100);
}

// Tetrahedra around the star prism, against the prism's distance to a dense sample of
// their surface (an upper bound within the sample spacing of the true distance), and
// their depth changing along the reported direction at the reported slope.
TEST_F(BoxHulls, TetrahedraGetTheDistanceOfTheirSurfaceSample) {
  const Prism prism = star_prism();
  constexpr int kSamples = 60;  // per face edge: spacing <= 4 / 60
  int apart = 0, kinks = 0, meeting = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3Xd corners(3, 4);
    for (int k = 0; k < 4; ++k) corners.col(k) = uniform(-2, 2);
    const Vector3d e1 = corners.col(1) - corners.col(0), e2 = corners.col(2) - corners.col(0),
                   e3 = corners.col(3) - corners.col(0);
    if (std::abs(e1.cross(e2).dot(e3)) < 1.0) continue;  // too flat
    BodyPose pose;
    pose.a = uniform(-10, 10);
    pose.a.z() *= 0.3;
    pose.rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const auto body = FclConvexBody::hull_of(corners);
    ASSERT_EQ(body->vertices().size(), 4u);
    ASSERT_EQ(body->edges().size(), 6u);
    const Prism::Distance fcl = prism.convex(*body, pose);
    double sampled = std::numeric_limits<double>::infinity();
    for (int face = 0; face < 4; ++face) {
      const Vector3d p = corners.col(face), q = corners.col((face + 1) % 4), r = corners.col((face + 2) % 4);
      for (int i = 0; i <= kSamples; ++i)
        for (int j = 0; i + j <= kSamples; ++j) {
          const Vector3d x = p + (q - p) * i / kSamples + (r - p) * j / kSamples;
          sampled = std::min(sampled, prism.point(pose.a + pose.rotation * x).distance);
        }
    }
    if (sampled > 0.2) {
      ++apart;
      EXPECT_LE(fcl.distance, sampled + kTolerance) << "trial " << trial;
      EXPECT_GE(fcl.distance, sampled - 4.0 * std::sqrt(3.0) / kSamples) << "trial " << trial;
    }
    if (fcl.distance < -1e-2) {
      ++meeting;
      const double step = 1e-5;
      BodyPose moved = pose;
      moved.a += step * fcl.direction;
      const double rate = (prism.convex(*body, moved).distance - fcl.distance) / step;
      if (std::abs(rate - fcl.slope) > 0.05) ++kinks;  // a finite step across a kink of the max
    }
  }
  EXPECT_GT(apart, 30);
  EXPECT_GT(meeting, 20);
  EXPECT_LE(kinks, meeting / 20) << "of " << meeting;
}

// Meeting shapes: minus the shortest translation that separates them (segment against hull,
// hull against box, hull against hull), against the sampled depth, which bounds it from
// above to within its sampling; and translating the first shape by the depth along the
// reported direction leaves them just touching.
TEST_F(BoxHulls, MeetingShapesGetTheShortestSeparatingTranslation) {
  int meeting[3] = {0, 0, 0};
  for (int trial = 0; trial < 600; ++trial) {
    const Box first = random_box(1.0), second = random_box(1.0);
    BodyPose first_pose, second_pose;
    const auto first_body = hull(first, first_pose), second_body = hull(second, second_pose);
    const Vector3d a = uniform(-2, 2), b = uniform(-2, 2);
    const int kind = trial % 3;
    double distance = 0.0;
    Vector3d direction;
    std::vector<Vector3d> moving, fixed = corners(first);
    if (kind == 0) {  // the segment moves out of the hull
      const SegmentBox r = first_body->segment(first_pose, a, b);
      distance = r.distance, direction = r.direction, moving = {a, b};
    } else {  // the first hull moves out of the box or the second hull
      const BoxPair r = kind == 1 ? first_body->box(first_pose, second.centre, second.rotation, second.half_extents)
                                  : first_body->convex(first_pose, *second_body, second_pose);
      distance = r.distance, direction = r.direction, moving = corners(first), fixed = corners(second);
    }
    if (distance >= -1e-3) continue;
    ++meeting[kind];
    const double depth = sampled_depth(fixed, moving);
    ASSERT_LE(-distance, depth + 1e-9) << "trial " << trial << ": deeper than a sampled direction shows";
    ASSERT_NEAR(-distance, depth, 1e-4) << "trial " << trial << ": the sampling did not come near";
    EXPECT_NEAR(overlap(fixed, moving, direction), -distance, 1e-9) << "trial " << trial;
  }
  for (const int count : meeting) EXPECT_GT(count, 40);
}

// The pair that made FCL's signed distance abort the process (its EPA asserts
// isOutsidePolytopeFace; Debian's libfcl keeps its asserts): the L-block's hull (as
// experiments/3d/l_block_barrett.ini scales it) against the Barrett's palm box, in the walk
// of that file's seed 4.
TEST_F(BoxHulls, MeetTheirDepthWhereFclsEpaAborted) {
  Eigen::Matrix3Xd block(3, 10);
  const double x0 = -23.333333333333332, x1 = 36.666666666666671, x2 = -3.3333333333333321, y0 = -18.333333333333332,
               y1 = 1.6666666666666679, y2 = 31.666666666666668;
  block << x0, x1, x1, x2, x0, x0, x1, x1, x2, x0,  //
      y0, y1, y0, y2, y2, y0, y0, y1, y2, y2,       //
      -15, -15, -15, -15, -15, 15, 15, 15, 15, 15;
  const FclSolid solid(block);
  Eigen::Matrix3d rotation;
  rotation << 0.95954382392550253, 0.2454145329876638, 0.13801216238024624,  //
      -0.11083185655529527, -0.12137479431298406, 0.98639974598434865,      //
      0.25882803082149158, -0.9617899283647795, -0.089264685946578506;
  const Vector3d centre(-31.345404008506819, 24.256788148523221, -1.851933342432428), half(6, 6, 10);
  const Solid::Distance d = solid.box(centre, rotation, half);
  std::vector<Vector3d> vertices;
  for (Eigen::Index k = 0; k < block.cols(); ++k) vertices.push_back(block.col(k));
  const double depth = sampled_depth(vertices, corners({centre, half, rotation}));
  ASSERT_LT(d.distance, 0.0);
  EXPECT_NEAR(-d.distance, depth, 1e-6 * (1.0 + depth));
}

// A box as the object's solid (FclSolid, the hull of its corners): the answers of the
// closed-form BoxSolid, whose code FCL shares none of, for points in and out and for
// separated segments and boxes.
TEST_F(BoxHulls, AsAnObjectSolidAnswerAsTheClosedFormBox) {
  const Vector3d half(3.0, 2.0, 1.0);
  Eigen::Matrix3Xd corners(3, 8);
  for (int k = 0; k < 8; ++k) corners.col(k) = half.cwiseProduct(Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
  const FclSolid hull(corners);
  const BoxSolid box(2.0 * half);
  EXPECT_LT((hull.lower() + half).norm(), 1e-12);
  EXPECT_LT((hull.upper() - half).norm(), 1e-12);
  for (int trial = 0; trial < 200; ++trial) {
    const Vector3d x = uniform(-6.0, 6.0);
    EXPECT_NEAR(hull.point(x).distance, box.point(x).distance, 1e-6) << x.transpose();
    const Vector3d y = x + uniform(-1.0, 1.0);
    const Solid::Distance exact = box.segment(x, y);
    if (exact.distance > 1e-3) {
      const Solid::Distance fcl = hull.segment(x, y);
      EXPECT_NEAR(fcl.distance, exact.distance, 1e-5);
      EXPECT_LT((fcl.direction - exact.direction).norm(), 1e-3);
    }
    const Box query = random_box(8.0);
    const Solid::Distance exact_box = box.box(query.centre, query.rotation, query.half_extents);
    if (exact_box.distance > 1e-3)
      EXPECT_NEAR(hull.box(query.centre, query.rotation, query.half_extents).distance, exact_box.distance, 1e-5);
  }
}

}  // namespace
}  // namespace reachgrasp::urdf_hand

namespace reachgrasp::urdf_hand {
namespace {

// A dense rounded mesh (5000 points on an ellipsoid of semi-axes 10, 6, 4, and its hull of
// as many vertices) held by a polytope of at most 256 (64) vertices: by the support
// function in 4000 random directions u, the polytope reaches at least as far as every
// point (so it holds them: a convex body holds a point set iff its support function is at
// least theirs in every direction) and at most 5 % (15 %) of the largest semi-axis further.
TEST(HoldingPolytopes, HoldTheirMeshWithFewVerticesAndLittleMore) {
  std::mt19937_64 random(11);
  std::normal_distribution<double> gauss;
  Eigen::Matrix3Xd points(3, 5000);
  for (Eigen::Index k = 0; k < points.cols(); ++k)
    points.col(k) = Vector3d(gauss(random), gauss(random), gauss(random)).normalized().cwiseProduct(Vector3d(10, 6, 4)) +
                    Vector3d(3, -2, 1);
  std::size_t hull_vertices = 0;
  EXPECT_EQ(FclConvexBody::holding_polytope_of(points, 8000, &hull_vertices)->vertices().size(), hull_vertices);
  EXPECT_GT(hull_vertices, 4000u);
  for (const std::size_t max_vertices : {256u, 64u}) {
    const auto body = FclConvexBody::holding_polytope_of(points, max_vertices);
    EXPECT_LE(body->vertices().size(), max_vertices);
    double worst_inside = 0.0, worst_outside = 0.0;
    for (int trial = 0; trial < 4000; ++trial) {
      const Vector3d u = Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
      double body_reach = -std::numeric_limits<double>::infinity();
      for (const Vector3d& v : body->vertices()) body_reach = std::max(body_reach, v.dot(u));
      const double mesh_reach = (u.transpose() * points).maxCoeff();
      worst_inside = std::max(worst_inside, mesh_reach - body_reach);
      worst_outside = std::max(worst_outside, body_reach - mesh_reach);
    }
    EXPECT_LT(worst_inside, 1e-9) << max_vertices << ": a point of the mesh outside the polytope";
    EXPECT_LT(worst_outside, (max_vertices == 256 ? 0.05 : 0.15) * 10.0) << max_vertices << ": far beyond the mesh";
    std::cout << "[ holding polytope ] " << body->vertices().size() << " vertices for a hull of " << hull_vertices
              << ": at most " << worst_outside << " beyond it (semi-axes 10, 6, 4)\n";
  }
  EXPECT_THROW(FclConvexBody::holding_polytope_of(points, 7), std::invalid_argument);
}

}  // namespace
}  // namespace reachgrasp::urdf_hand
