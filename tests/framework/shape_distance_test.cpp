// Closest points of segments, points and boxes against brute force and known answers.
#include "reachgrasp/shape_distance.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace reachgrasp {
namespace {

// Minimum over t in [0, 1] of a convex function, by ternary search (an oracle: slow, robust).
template <class Function>
double convex_minimum(const Function& f, double& at) {
  double low = 0.0, high = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = low + (high - low) / 3.0, m2 = high - (high - low) / 3.0;
    if (f(m1) < f(m2)) high = m2;
    else low = m1;
  }
  at = 0.5 * (low + high);
  double best = f(at);
  for (const double end : {0.0, 1.0})
    if (f(end) < best) best = f(end), at = end;
  return best;
}

// The distance between two segments: the distance from a point of the first to the second
// segment is convex along the first (the oracle uses point_segment, tested on its own).
double brute_segment_segment(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, const Eigen::Vector3d& b0,
                             const Eigen::Vector3d& b1) {
  double at = 0.0;
  return convex_minimum([&](double s) { return point_segment(a0 + s * (a1 - a0), b0, b1).distance; }, at);
}

// Signed distance of a point to the box |y_k| <= e_k (box frame).
double box_signed_distance(const Eigen::Vector3d& y, const Eigen::Vector3d& e) {
  const Eigen::Vector3d q = y.cwiseAbs() - e;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

Eigen::Vector3d random_vector(std::mt19937_64& random, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return {u(random), u(random), u(random)};
}

Eigen::Matrix3d random_rotation(std::mt19937_64& random) {
  std::normal_distribution<double> n;
  const Eigen::Vector4d q(n(random), n(random), n(random), n(random));
  return Eigen::Quaterniond(q.normalized()).toRotationMatrix();
}

TEST(ShapeDistance, PointSegmentKnownAnswers) {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0);
  PointSegment r = point_segment({1, 1, 0}, a, b);
  EXPECT_DOUBLE_EQ(r.distance, 1.0);
  EXPECT_DOUBLE_EQ(r.t, 0.5);
  r = point_segment({-3, 4, 0}, a, b);  // beyond the start: the start
  EXPECT_DOUBLE_EQ(r.distance, 5.0);
  EXPECT_DOUBLE_EQ(r.t, 0.0);
  r = point_segment({5, 0, 4}, a, b);
  EXPECT_DOUBLE_EQ(r.distance, 5.0);
  EXPECT_DOUBLE_EQ(r.t, 1.0);
  r = point_segment({1, 2, 2}, a, a);  // a degenerate segment is its point
  EXPECT_DOUBLE_EQ(r.distance, 3.0);
  EXPECT_EQ(r.on_segment, a);
}

TEST(ShapeDistance, SegmentSegmentKnownAnswers) {
  // Skew: x axis and a parallel to y at height 2, crossing above x = 1.
  SegmentPair r = segment_segment({0, 0, 0}, {4, 0, 0}, {1, -1, 2}, {1, 1, 2});
  EXPECT_DOUBLE_EQ(r.distance, 2.0);
  EXPECT_DOUBLE_EQ(r.s, 0.25);
  EXPECT_DOUBLE_EQ(r.t, 0.5);
  EXPECT_TRUE(r.on_first.isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(r.on_second.isApprox(Eigen::Vector3d(1, 0, 2)));
  // Crossing: distance 0.
  EXPECT_NEAR(segment_segment({-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}).distance, 0.0, 1e-15);
  // Parallel and overlapping along x, 3 apart: any pair over the overlap.
  r = segment_segment({0, 0, 0}, {4, 0, 0}, {2, 3, 0}, {6, 3, 0});
  EXPECT_DOUBLE_EQ(r.distance, 3.0);
  EXPECT_NEAR((r.on_first - r.on_second).norm(), 3.0, 1e-15);
  // Parallel and disjoint along x: end to end.
  EXPECT_DOUBLE_EQ(segment_segment({0, 0, 0}, {1, 0, 0}, {4, 4, 0}, {9, 4, 0}).distance, 5.0);
  // Collinear, end to end with a gap of 2, in opposite directions.
  EXPECT_DOUBLE_EQ(segment_segment({0, 0, 0}, {1, 0, 0}, {5, 0, 0}, {3, 0, 0}).distance, 2.0);
  // Two points, a point and a segment.
  EXPECT_DOUBLE_EQ(segment_segment({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}).distance, 5.0);
  EXPECT_DOUBLE_EQ(segment_segment({1, 5, 0}, {1, 5, 0}, {0, 0, 0}, {2, 0, 0}).distance, 5.0);
  EXPECT_DOUBLE_EQ(segment_segment({0, 0, 0}, {2, 0, 0}, {1, 5, 0}, {1, 5, 0}).distance, 5.0);
}

TEST(ShapeDistance, CapsulesAndSpheresAreSegmentsWithRadii) {
  // Spheres of radius 1 and 2 at distance 5: gap 2. Capsules along x at heights 0 and 3,
  // radii 1 and 1.5: gap 0.5; at radii 2 and 2: overlapping by 1.
  EXPECT_DOUBLE_EQ(segment_segment({0, 0, 0}, {0, 0, 0}, {3, 4, 0}, {3, 4, 0}).distance - 1.0 - 2.0, 2.0);
  const double between = segment_segment({0, 0, 0}, {5, 0, 0}, {1, 0, 3}, {7, 0, 3}).distance;
  EXPECT_DOUBLE_EQ(between - 1.0 - 1.5, 0.5);
  EXPECT_DOUBLE_EQ(between - 2.0 - 2.0, -1.0);
}

TEST(ShapeDistance, SegmentSegmentAgreesWithBruteForceOnRandomParallelAndDegeneratePairs) {
  std::mt19937_64 random(11);
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_real_distribution<double> scale(-2.0, 2.0);
  for (int trial = 0; trial < 20000; ++trial) {
    Eigen::Vector3d a0 = random_vector(random, 3), a1 = random_vector(random, 3);
    Eigen::Vector3d b0 = random_vector(random, 3), b1 = random_vector(random, 3);
    switch (kind(random)) {
      case 1: b1 = b0 + scale(random) * (a1 - a0); break;  // parallel (or anti-parallel)
      case 2: b0 = a0 + scale(random) * (a1 - a0), b1 = a0 + scale(random) * (a1 - a0); break;  // collinear
      case 3: a1 = a0; break;                                 // a point and a segment
      case 4: a1 = a0, b1 = b0; break;                        // two points
      case 5: b1 = b0 + (1 + 1e-9 * scale(random)) * (a1 - a0) + 1e-10 * random_vector(random, 1); break;  // nearly
      default: break;
    }
    const SegmentPair r = segment_segment(a0, a1, b0, b1);
    const double expected = brute_segment_segment(a0, a1, b0, b1);
    ASSERT_NEAR(r.distance, expected, 1e-9 * (1.0 + expected)) << "trial " << trial;
    ASSERT_GE(r.s, 0.0);
    ASSERT_LE(r.s, 1.0);
    ASSERT_GE(r.t, 0.0);
    ASSERT_LE(r.t, 1.0);
    ASSERT_LT((r.on_first - (a0 + r.s * (a1 - a0))).norm(), 1e-12);
    ASSERT_LT((r.on_second - (b0 + r.t * (b1 - b0))).norm(), 1e-12);
    ASSERT_NEAR((r.on_first - r.on_second).norm(), r.distance, 1e-12);
    // Symmetric in the two segments.
    ASSERT_NEAR(segment_segment(b0, b1, a0, a1).distance, r.distance, 1e-9 * (1.0 + expected));
  }
}

TEST(ShapeDistance, SegmentBoxKnownAnswers) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d centre(0, 0, 0), half(1, 2, 3);
  // Beside a face, beyond an edge, beyond a corner.
  SegmentBox r = segment_box({3, -1, 0}, {3, 1, 0}, centre, identity, half);
  EXPECT_DOUBLE_EQ(r.distance, 2.0);
  EXPECT_TRUE(r.direction.isApprox(Eigen::Vector3d::UnitX()));
  EXPECT_DOUBLE_EQ(segment_box({2, 3, -1}, {2, 3, 1}, centre, identity, half).distance, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(segment_box({2, 3, 4}, {5, 6, 7}, centre, identity, half).distance, std::sqrt(3.0));
  // A segment through the box along x at y = 1.5: the deepest point is 0.5 from y = 2.
  r = segment_box({-5, 1.5, 0}, {5, 1.5, 0}, centre, identity, half);
  EXPECT_DOUBLE_EQ(r.distance, -0.5);
  EXPECT_TRUE(r.direction.isApprox(Eigen::Vector3d::UnitY()));
  // Through the centre along z: deepest at the centre, 1 from the faces x = ±1.
  EXPECT_DOUBLE_EQ(segment_box({0, 0, -9}, {0, 0, 9}, centre, identity, half).distance, -1.0);
  // Rotated 45° about z: the box's corner at x = sqrt(2), a segment at x = 2.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(segment_box({2, -1, 0}, {2, 1, 0}, centre, turned, {1, 1, 1}).distance, 2.0 - std::sqrt(2.0), 1e-15);
  // A point (zero-length segment) inside a flat box.
  EXPECT_DOUBLE_EQ(segment_box({0.5, 0, 0}, {0.5, 0, 0}, centre, identity, {1, 1, 0}).distance, 0.0);
}

TEST(ShapeDistance, SegmentBoxAgreesWithBruteForceAndItsDerivativeOnRandomCases) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> extent(0.1, 2.0);
  int meeting = 0, smooth = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d centre = random_vector(random, 1), half(extent(random), extent(random), extent(random));
    const Eigen::Matrix3d rotation = random_rotation(random);
    const Eigen::Vector3d a = random_vector(random, 4), b = trial % 7 == 0 ? a : random_vector(random, 4);
    const auto sd = [&](double t) {
      return box_signed_distance(rotation.transpose() * (a + t * (b - a) - centre), half);
    };
    double at = 0.0;
    const double expected = convex_minimum(sd, at);  // the box's signed distance is convex
    const SegmentBox r = segment_box(a, b, centre, rotation, half);
    ASSERT_NEAR(r.distance, expected, 1e-9) << "trial " << trial;
    ASSERT_NEAR(sd(r.t), r.distance, 1e-12) << "the point attains it";
    ASSERT_LT((r.on_segment - (a + r.t * (b - a))).norm(), 1e-12);
    ASSERT_NEAR(r.direction.norm(), 1.0, 1e-12);
    ASSERT_NEAR(std::abs(box_signed_distance(rotation.transpose() * (r.on_box - centre), half)), 0.0, 1e-12)
        << "on the surface or, separated, the nearest box point";
    // The direction is the gradient of the box's signed distance at the point.
    const double step = 1e-7;
    const Eigen::Vector3d p = r.on_segment;
    Eigen::Vector3d gradient;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d dk = step * Eigen::Vector3d::Unit(k);
      gradient(k) = (box_signed_distance(rotation.transpose() * (p + dk - centre), half) -
                     box_signed_distance(rotation.transpose() * (p - dk - centre), half)) / (2 * step);
    }
    if (std::abs(gradient.norm() - 1.0) < 1e-6) {  // away from kinks
      ASSERT_LT((gradient - r.direction).norm(), 1e-5) << "trial " << trial;
    }
    // Translating the segment by v changes the distance by slope · direction·v (Danskin).
    const Eigen::Vector3d v = step * random_vector(random, 1).normalized();
    const double plus = segment_box(a + v, b + v, centre, rotation, half).distance;
    const double minus = segment_box(a - v, b - v, centre, rotation, half).distance;
    if (std::abs((plus - minus) / 2 - (plus - r.distance)) < 1e-4 * step) {  // smooth here
      ASSERT_NEAR((plus - minus) / (2 * step), r.slope * r.direction.dot(v) / step, 1e-6) << "trial " << trial;
      ++smooth;
    }
    meeting += r.distance <= 0.0;
  }
  EXPECT_GT(smooth, 18000);
  EXPECT_GT(meeting, 2000);
  EXPECT_LT(meeting, 18000);
}

// Whether two boxes overlap, by the separating axis theorem (the 15 axes).
bool boxes_overlap(const Eigen::Vector3d& ca, const Eigen::Matrix3d& ra, const Eigen::Vector3d& ea,
                   const Eigen::Vector3d& cb, const Eigen::Matrix3d& rb, const Eigen::Vector3d& eb) {
  std::vector<Eigen::Vector3d> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(ra.col(i));
    axes.push_back(rb.col(i));
    for (int j = 0; j < 3; ++j) axes.push_back(ra.col(i).cross(rb.col(j)));
  }
  for (const Eigen::Vector3d& axis : axes) {
    if (axis.norm() < 1e-9) continue;
    const Eigen::Vector3d n = axis.normalized();
    const double reach = (ra.transpose() * n).cwiseAbs().dot(ea) + (rb.transpose() * n).cwiseAbs().dot(eb);
    if (std::abs(n.dot(cb - ca)) > reach) return false;
  }
  return true;
}

TEST(ShapeDistance, BoxBoxIsCertifiedOptimalWhenApartAndNegativeExactlyWhenTheBoxesMeet) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> extent(0.05, 1.5);
  int apart = 0, meeting = 0, smooth = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const Eigen::Vector3d ca = random_vector(random, 2), cb = random_vector(random, 2);
    const Eigen::Vector3d ea(extent(random), extent(random), extent(random)), eb(extent(random), extent(random), extent(random));
    const Eigen::Matrix3d ra = trial % 5 == 0 ? Eigen::Matrix3d::Identity() : random_rotation(random);
    const Eigen::Matrix3d rb = trial % 5 == 0 ? Eigen::Matrix3d::Identity() : random_rotation(random);  // parallel faces too
    const BoxPair r = box_box(ca, ra, ea, cb, rb, eb);
    const double sd_a = box_signed_distance(ra.transpose() * (r.on_first - ca), ea);
    const double sd_b = box_signed_distance(rb.transpose() * (r.on_second - cb), eb);
    ASSERT_LE(sd_a, 1e-12) << "on the first box";
    ASSERT_LE(sd_b, 1e-12) << "on the second box";
    ASSERT_EQ(r.distance <= 0.0, boxes_overlap(ca, ra, ea, cb, rb, eb)) << "trial " << trial << ": " << r.distance;
    if (r.distance > 0.0) {
      ++apart;
      ASSERT_NEAR((r.on_first - r.on_second).norm(), r.distance, 1e-12);
      // Optimality: along n, the first box's points are all beyond on_first and the second
      // box's all short of on_second (for boxes, min n·x = n·c − Σ |n·axis_j| e_j).
      const Eigen::Vector3d n = (r.on_first - r.on_second) / r.distance;
      const double min_a = n.dot(ca) - (ra.transpose() * n).cwiseAbs().dot(ea);
      const double max_b = n.dot(cb) + (rb.transpose() * n).cwiseAbs().dot(eb);
      ASSERT_NEAR(n.dot(r.on_first), min_a, 1e-9) << "trial " << trial;
      ASSERT_NEAR(n.dot(r.on_second), max_b, 1e-9) << "trial " << trial;
      ASSERT_LT((r.direction - n).norm(), 1e-9);
    } else {
      ++meeting;
      // Corners are edge points: none is deeper in the other box than the reported depth.
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d s((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        ASSERT_GE(box_signed_distance(rb.transpose() * (ca + ra * s.cwiseProduct(ea) - cb), eb), r.distance - 1e-12);
        ASSERT_GE(box_signed_distance(ra.transpose() * (cb + rb * s.cwiseProduct(eb) - ca), ea), r.distance - 1e-12);
      }
    }
    // Turning either box about its centre by ω changes it by slope · direction · (ω × (at − c))
    // (with the opposite sign for the second box), wherever it is smooth.
    const double step = 1e-7;
    ASSERT_TRUE((r.at - r.on_first).norm() < 1e-15 || (r.at - r.on_second).norm() < 1e-15);
    const Eigen::Vector3d omega = random_vector(random, 1).normalized();
    for (int which = 0; which < 2; ++which) {
      const auto turned = [&](double s) {
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(s, omega).toRotationMatrix();
        return which == 0 ? box_box(ca, turn * ra, ea, cb, rb, eb).distance : box_box(ca, ra, ea, cb, turn * rb, eb).distance;
      };
      const double forward = (turned(step) - r.distance) / step, backward = (r.distance - turned(-step)) / step;
      if (std::abs(forward - backward) > 1e-4) continue;  // not smooth here
      const double predicted = (which == 0 ? 1.0 : -1.0) * r.slope *
                               r.direction.dot(omega.cross(r.at - (which == 0 ? ca : cb)));
      ASSERT_NEAR(0.5 * (forward + backward), predicted, 1e-5) << "trial " << trial << ", turning box " << which + 1;
    }
    // Translating the first box by v changes the distance by slope · direction·v.
    const Eigen::Vector3d v = step * random_vector(random, 1).normalized();
    const double plus = box_box(ca + v, ra, ea, cb, rb, eb).distance, minus = box_box(ca - v, ra, ea, cb, rb, eb).distance;
    if (std::abs((plus - minus) / 2 - (plus - r.distance)) < 1e-4 * step) {
      ASSERT_NEAR((plus - minus) / (2 * step), r.slope * r.direction.dot(v) / step, 1e-6) << "trial " << trial;
      ++smooth;
    }
  }
  EXPECT_GT(apart, 2000);
  EXPECT_GT(meeting, 2000);
  EXPECT_GT(smooth, 15000);
}

}  // namespace
}  // namespace reachgrasp
