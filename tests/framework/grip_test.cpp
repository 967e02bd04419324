// Force synthesis (grip.hpp) against closed forms of this test's own: two fingers opposed
// across a box hold a weight W by friction with a least grip W / (μ ρ), ρ the reach of the
// linearised cone's polygon in the load's direction (1 where a cone edge points along it:
// W / (2 μ) a finger); soft fingers resist a torque T about the line through them with a
// grip T / γ; point contacts cannot, frictionless ones hold nothing across their normals.
// Every answer is checked to balance the task and to lie in the friction cones, by the
// test's own sums.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grip.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector3d;

// Two contacts across a 60 mm box: at x = -30 (inward normal +x) and x = +30 (normal -x).
ContactSurface opposed_pair() {
  Eigen::Matrix3Xd points(3, 2), normals(3, 2);
  points << -30, 30, 0, 0, 0, 0;
  normals << 1, -1, 0, 0, 0, 0;
  return ContactSurface(points, normals, {{1}, {0}});
}

// The reach, along the unit tangent u, of the regular m-gon inscribed in the unit circle
// with a vertex along the contact's tangent t: cos(π/m) / cos(φ − π/m), φ the angle of u
// from the nearest vertex before it.
double polygon_reach(const ContactSurface& surface, std::size_t k, const Vector3d& u, int m) {
  const Vector3d t = surface.tangent(k), b = surface.normal(k).cross(t);
  double phi = std::atan2(u.dot(b), u.dot(t));
  const double step = 2 * std::numbers::pi / m;
  phi = std::fmod(std::fmod(phi, step) + step, step);
  return std::cos(std::numbers::pi / m) / std::cos(phi - std::numbers::pi / m);
}

// The forces balance the task and each lies in its exact cone (|f_t| <= μ f_n), with the
// torsion the soft finger's (|τ_n| <= γ f_n); their normal parts sum to the grip.
void expect_balanced_and_in_cones(const ContactSurface& surface, const GripForces& g, const FrictionModel& friction,
                                  const TaskWrench& task) {
  ASSERT_TRUE(g.feasible);
  Vector3d force = task.head<3>(), torque = task.tail<3>();
  double normals = 0.0;
  for (Eigen::Index i = 0; i < g.forces.cols(); ++i) {
    const Vector3d f = g.forces.col(i), n = surface.normal(static_cast<std::size_t>(i)),
                   p = surface.point(static_cast<std::size_t>(i));
    force += f;
    torque += p.cross(f) + g.torsion[i] * n;
    const double fn = f.dot(n);
    normals += fn;
    EXPECT_GE(fn, -1e-9);
    EXPECT_LE((f - fn * n).norm(), friction.mu * fn + 1e-9) << "contact " << i << " outside its cone";
    EXPECT_LE(std::abs(g.torsion[i]), friction.torsion * fn + 1e-9) << "contact " << i << " twists too hard";
  }
  EXPECT_LT(force.norm(), 1e-8);
  EXPECT_LT(torque.norm(), 1e-6);
  EXPECT_NEAR(normals, g.grip, 1e-8);
}

TEST(LeastGrip, TwoOpposedFingersHoldAWeightWithTheGripOfTheirFriction) {
  const ContactSurface pair = opposed_pair();
  const double weight = 0.981;  // 100 g, N
  for (const double mu : {0.3, 0.5, 1.0})
    for (const int m : {4, 8, 16}) {
      const FrictionModel friction{mu, static_cast<std::size_t>(m), 1.0};  // soft: the pair alone is FC
      TaskWrench task;
      task << 0, 0, -weight, 0, 0, 0;
      const GripForces g = least_grip(pair, Grasp{0, 1}, friction, task);
      expect_balanced_and_in_cones(pair, g, friction, task);
      // Each finger carries half the weight by friction: its normal force W / (2 μ ρ).
      const Vector3d up = Vector3d::UnitZ();
      double expected = 0.0;
      for (std::size_t k : {0u, 1u}) expected += 0.5 * weight / (mu * polygon_reach(pair, k, up, m));
      EXPECT_NEAR(g.grip, expected, 1e-9 * expected) << "mu " << mu << ", " << m << " edges";
      EXPECT_GE(g.grip, weight / mu - 1e-12) << "less than the exact cone's W / μ";
    }
}

TEST(LeastGrip, SoftFingersTwistAgainstATorqueAboutTheirLinePointContactsCannot) {
  const ContactSurface pair = opposed_pair();
  TaskWrench task;
  task << 0, 0, 0, 50.0, 0, 0;  // 50 N·mm about x, the line through the contacts
  for (const double gamma : {0.5, 2.0}) {
    const FrictionModel soft{0.5, 8, gamma};
    const GripForces g = least_grip(pair, Grasp{0, 1}, soft, task);
    expect_balanced_and_in_cones(pair, g, soft, task);
    EXPECT_NEAR(g.grip, 50.0 / gamma, 1e-9 * 50.0 / gamma);  // both twist: Σ γ f_n = T
  }
  EXPECT_FALSE(least_grip(pair, Grasp{0, 1}, FrictionModel{0.5, 8}, task).feasible);
  TaskWrench sideways;
  sideways << 0, 1.0, 0, 0, 0, 0;
  EXPECT_FALSE(least_grip(pair, Grasp{0, 1}, FrictionModel{0.0, 8, 1.0}, sideways).feasible) << "frictionless";
}

// The least squeeze (no task, every normal force at least F) of two opposed fingers is F
// each straight along the normals; with a weight as well, both still press with F, which
// carries it by friction where μ F ρ is enough, and more where it is not.
TEST(LeastGrip, TheLeastSqueezePressesEveryFingerWithItsLeastNormalForce) {
  const ContactSurface pair = opposed_pair();
  const FrictionModel friction{0.5, 8, 1.0};
  const GripForces squeeze = least_grip(pair, Grasp{0, 1}, friction, TaskWrench::Zero(), 3.0);
  expect_balanced_and_in_cones(pair, squeeze, friction, TaskWrench::Zero());
  EXPECT_NEAR(squeeze.grip, 6.0, 1e-9);
  EXPECT_LT((squeeze.forces.col(0) - Vector3d(3, 0, 0)).norm(), 1e-9);
  EXPECT_LT((squeeze.forces.col(1) - Vector3d(-3, 0, 0)).norm(), 1e-9);
  TaskWrench task;
  task << 0, 0, -0.981, 0, 0, 0;
  for (const double least : {3.0, 0.2}) {
    const GripForces g = least_grip(pair, Grasp{0, 1}, friction, task, least);
    expect_balanced_and_in_cones(pair, g, friction, task);
    const double free_grip = least_grip(pair, Grasp{0, 1}, friction, task).grip;  // W / (μ ρ) in all
    EXPECT_NEAR(g.grip, std::max(2.0 * least, free_grip), 1e-9) << "least " << least;
    for (Eigen::Index i = 0; i < 2; ++i) EXPECT_GE(g.forces.col(i).dot(pair.normal(static_cast<std::size_t>(i))), least - 1e-9);
  }
}

TEST(LeastGrip, NoTaskNeedsNoGripAndBadInputIsRefused) {
  const ContactSurface pair = opposed_pair();
  const GripForces g = least_grip(pair, Grasp{0, 1}, FrictionModel{0.5, 8}, TaskWrench::Zero());
  ASSERT_TRUE(g.feasible);
  EXPECT_NEAR(g.grip, 0.0, 1e-12);
  EXPECT_THROW(least_grip(pair, Grasp{0, 7}, FrictionModel{0.5, 8}, TaskWrench::Zero()), std::invalid_argument);
  EXPECT_THROW(least_grip(pair, Grasp{0, 1}, FrictionModel{-1.0, 8}, TaskWrench::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace reachgrasp
