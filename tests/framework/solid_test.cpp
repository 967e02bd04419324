// The closed-form 3-D solids (solid.hpp): BallSolid and BoxSolid against signed distance
// functions of this test's own, sampled densely along each query, and their directions
// against finite differences of their own distances.
#include "reachgrasp/solid.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

// The standard signed distance of a point to the box |y_k| <= h_k.
double box_sdf(const Vector3d& x, const Vector3d& h) {
  const Vector3d q = x.cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// The least of f along the segment [a, b], sampled every 1e-3 of its length (a bound on
// the true least within the step times f's slope, 1).
template <class F>
double least_along(const Vector3d& a, const Vector3d& b, const F& f) {
  double least = INFINITY;
  for (int s = 0; s <= 1000; ++s) least = std::min(least, f(a + (b - a) * (s / 1000.0)));
  return least;
}

class Solids : public ::testing::Test {
 protected:
  std::mt19937_64 random{5};
  Vector3d point(double span) {
    std::uniform_real_distribution<double> u(-span, span);
    return {u(random), u(random), u(random)};
  }
};

TEST_F(Solids, BallAndBoxSegmentsAreTheLeastOfTheirSignedDistanceAlongThem) {
  const BallSolid ball(20.0);
  const Vector3d half(15.0, 10.0, 5.0);
  const BoxSolid box(2.0 * half);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d a = point(40.0), b = trial % 5 == 0 ? a : Vector3d(a + point(20.0));
    const double step = (b - a).norm() / 1000.0;
    const double ball_least = least_along(a, b, [](const Vector3d& x) { return x.norm() - 20.0; });
    const double box_least = least_along(a, b, [&](const Vector3d& x) { return box_sdf(x, half); });
    EXPECT_NEAR(ball.segment(a, b).distance, ball_least, step + 1e-9);
    EXPECT_LE(ball.segment(a, b).distance, ball_least + 1e-9);
    EXPECT_NEAR(box.segment(a, b).distance, box_least, step + 1e-9);
    EXPECT_NEAR(ball.point(a).distance, a.norm() - 20.0, 1e-12);
    EXPECT_NEAR(box.point(a).distance, box_sdf(a, half), 1e-9);
  }
}

TEST_F(Solids, ABoxQueryOfTheBallIsItsCentresDistanceLessTheRadiusAndMovesAlongItsDirection) {
  const BallSolid ball(20.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d centre = point(50.0), half = point(8.0).cwiseAbs() + Vector3d::Constant(1.0);
    const Eigen::Matrix3d rotation = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
    const Solid::Distance d = ball.box(centre, rotation, half);
    // The ball's centre (the origin) in the box's frame.
    EXPECT_NEAR(d.distance, box_sdf(rotation.transpose() * -centre, half) - 20.0, 1e-9);
    // Translating the box along the direction increases the distance at rate slope.
    const double h = 1e-6;
    const double moved = ball.box(centre + h * d.direction, rotation, half).distance;
    EXPECT_NEAR((moved - d.distance) / h, d.slope, 1e-3) << trial;
  }
}

TEST_F(Solids, TheirPointDirectionsAreTheGradientsAndTheirBoundsHoldThem) {
  const BallSolid ball(20.0);
  const BoxSolid box(Vector3d(30.0, 20.0, 10.0));
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d x = point(40.0);
    for (const Solid* solid : {static_cast<const Solid*>(&ball), static_cast<const Solid*>(&box)}) {
      const Solid::Distance d = solid->point(x);
      const double h = 1e-6;
      EXPECT_NEAR((solid->point(x + h * d.direction).distance - d.distance) / h, d.slope, 1e-3);
    }
  }
  EXPECT_EQ(ball.lower(), Vector3d::Constant(-20.0));
  EXPECT_EQ(box.upper(), Vector3d(15.0, 10.0, 5.0));
  EXPECT_THROW(BallSolid(0.0), std::invalid_argument);
  EXPECT_THROW(BoxSolid(Vector3d(1.0, -1.0, 1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace reachgrasp
