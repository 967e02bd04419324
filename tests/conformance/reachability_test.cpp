// The reachability criterion (DESIGN §1.5) on the Schunk hand: a configuration that
// executes a grasp passes every check, and configurations built to violate exactly one
// check (a normal 30° off, a fingertip 3 mm inside, a link through the object, two
// intersecting fingertips, crossed fingers, fingertips off their contacts in sum) are
// rejected with that check, and only that one, named.
// Whether a configuration violates a check is decided here with the independent model
// of tests/framework/sah_reference.hpp, never by asking the plugin or the framework.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/prism.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/search.hpp"
#include "reachgrasp/shape_distance.hpp"
#include "reachgrasp/support_plane.hpp"
#include "conformance.hpp"
#include "sah_reference.hpp"
#include "urdf_hands.hpp"

namespace reachgrasp {
namespace {

namespace ref = testing::sah;
using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kDegree = std::numbers::pi / 180.0;

// What the independent model says of a configuration against targets and a solid.
struct Verdict {
  bool distance = true, normal = true, penetration = true, fingertip_collision = true, hand_object = true,
       hand_self = true;
};

ref::Configuration reference_of(const Eigen::VectorXd& q) {
  ref::Configuration c;
  c.wrist.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(q[3], Vector3d::UnitZ()) * Eigen::AngleAxisd(q[4], Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(q[5], Vector3d::UnitX()))
                                      .toRotationMatrix();
  c.wrist.topRightCorner<3, 1>() = q.head<3>();
  for (int j = 0; j < 13; ++j) c.joints[static_cast<std::size_t>(j)] = q[6 + j];
  for (int t = 0; t < 8; ++t) c.tips[static_cast<std::size_t>(t)] = q[19 + t];
  return c;
}

// Margins (mm) by which the independent verdict must be clear of each tolerance, so
// that rounding cannot decide it.
constexpr double kMargin = 0.05;

Verdict verdict(const ref::Configuration& c, const ContactTargets& targets, const ref::Solid* solid,
                const ReachCriterion& criterion) {
  std::array<Vector3d, 4> points, normals;
  for (std::size_t i = 0; i < 4; ++i) {
    points[i] = targets.points.col(static_cast<Eigen::Index>(i));
    normals[i] = targets.normals.col(static_cast<Eigen::Index>(i));
  }
  const ref::Measures m = ref::measure(c, points, normals, solid);
  Verdict v;
  v.distance = m.worst_distance <= criterion.finger_tolerance - kMargin && m.cost <= criterion.reach_tolerance - kMargin;
  v.normal = m.worst_angle_deg <= criterion.normal_tolerance_deg - kMargin &&
             m.worst_centre <= criterion.finger_tolerance - kMargin;
  v.penetration = m.deepest_tip <= criterion.penetration_tolerance - kMargin;
  v.fingertip_collision = m.tip_gap >= kMargin;
  v.hand_object = m.link_clearance >= kMargin && m.palm_clearance >= kMargin;
  v.hand_self = m.finger_clearance >= kMargin;
  return v;
}

// The failed checks the independent verdict finds, in ReachReport::failures() form.
std::string failures(const Verdict& v) {
  std::string names;
  const std::pair<const char*, bool> checks[] = {{"distance", v.distance},       {"normal", v.normal},
                                                 {"penetration", v.penetration}, {"fingertip_collision", v.fingertip_collision},
                                                 {"hand_object", v.hand_object}, {"hand_self", v.hand_self}};
  for (const auto& [name, ok] : checks)
    if (!ok) names += (names.empty() ? "" : ", ") + std::string(name);
  return names;
}

class SahReachability : public ::testing::Test {
 protected:
  void SetUp() override {
    hand_ = loader_.load<Hand>("sah");
    ik_ = loader_.load<IkSolver>("ceres");
    criterion_.reach_tolerance = 6.0;
    criterion_.finger_tolerance = 1.5;
    // A 100 x 50 mm rectangle, 20 mm thick; thumb on the bottom face, index, middle and
    // ring on the top face (indices of a 400-point rectangle counted from the
    // bottom-left corner: the bottom face is 0..133, the top face 200..333).
    ObjectSpec spec;
    spec.shape = "rectangle";
    spec.width = 100;
    spec.height = 50;
    spec.points = 400;
    object_.emplace(make_object(spec));
    solid_.emplace(object_->points(), 20.0);
    reference_solid_.contour = object_->points();
    reference_solid_.half_thickness = 10.0;
    targets_ = contact_targets(object_->surface(), Grasp{67, 300, 267, 233});
    if (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()).starts_with("Residual")) {
      q_ = hand_->starting_postures(targets_)[3];
      return;
    }
    const Reachability reachability(*hand_, &*solid_, criterion_);
    const IkResult ik = ik_->solve(*hand_, {targets_, nullptr, &reachability});
    ASSERT_EQ(ik.status, IkStatus::solved) << ik.message << "; failed: " << ik.reach.failures();
    q_ = ik.variables;
  }

  ReachReport evaluate(const Eigen::VectorXd& q, const ContactTargets& targets, const Prism* solid) const {
    return Reachability(*hand_, solid, criterion_).evaluate(targets, q);
  }

  const PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
  PluginPtr<Hand> hand_;
  PluginPtr<IkSolver> ik_;
  ReachCriterion criterion_;
  std::optional<Object> object_;
  std::optional<Prism> solid_;
  ref::Solid reference_solid_;
  ContactTargets targets_;
  Eigen::VectorXd q_;
};

TEST_F(SahReachability, TheIkSolutionPassesEveryCheckOfTheIndependentModel) {
  const Verdict v = verdict(reference_of(q_), targets_, &reference_solid_, criterion_);
  EXPECT_EQ(failures(v), "");
  const ReachReport report = evaluate(q_, targets_, &*solid_);
  EXPECT_TRUE(report.reachable()) << report.failures();
  for (CheckStatus check : {report.distance, report.normal, report.penetration, report.fingertip_collision,
                            report.hand_object, report.hand_self})
    EXPECT_EQ(check, CheckStatus::pass);
  EXPECT_EQ(report.violation, 0.0);
}

// evaluate measures a pair of bodies only where their bounding spheres could lower a
// reported minimum: its clearances must be the minima over every body and every pair,
// measured here one by one, at configurations around the grasp where links, fingertips
// and the object come close, touch and meet.
TEST_F(SahReachability, ReportedClearancesAreTheMinimaOverEveryBodyAndPair) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> joint(-0.35, 0.35), shift(-8.0, 8.0);
  const std::vector<CollisionBody> bodies = hand_->collision_bodies();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lower, upper;
  hand_->variable_bounds(lower, upper);
  int meeting = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd q = q_;
    for (Eigen::Index k = 0; k < 3; ++k) q[k] += shift(random);
    for (Eigen::Index k = 6; k < q.size(); ++k) q[k] += joint(random);
    q = q.cwiseMax(lower).cwiseMin(upper);
    const ReachReport report = evaluate(q, targets_, &*solid_);
    BodyPoses poses;
    hand_->body_poses(q, poses, false);
    std::array<double, 4> object{inf, inf, inf, inf}, fingers{inf, inf, inf, inf}, depth{};
    double palm = inf, self = inf;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const BodyPose& p = poses.poses[k];
      const CollisionBody& body = bodies[k];
      if (body.fingertip) {
        depth[static_cast<std::size_t>(body.finger)] = body.radius - solid_->point(p.a).distance;
      } else if (body.finger < 0) {
        palm = std::min(palm, solid_->box(p.a, p.rotation, body.half_extents).distance);
      } else {
        double& m = object[static_cast<std::size_t>(body.finger)];
        m = std::min(m, solid_->segment(p.a, p.b).distance - body.radius);
      }
      for (std::size_t l = k + 1; l < bodies.size(); ++l) {
        const CollisionBody& other = bodies[l];
        if (body.finger < 0 || other.finger < 0 || body.finger == other.finger) continue;
        const BodyPose& o = poses.poses[l];
        const double clearance = segment_segment(p.a, p.b, o.a, o.b).distance - body.radius - other.radius;
        for (const int finger : {body.finger, other.finger})
          fingers[static_cast<std::size_t>(finger)] = std::min(fingers[static_cast<std::size_t>(finger)], clearance);
        self = std::min(self, clearance);
      }
    }
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(report.fingers[i].object_clearance, object[i]) << "trial " << trial << ", finger " << i;
      EXPECT_EQ(report.fingers[i].finger_clearance, fingers[i]) << "trial " << trial << ", finger " << i;
      EXPECT_EQ(report.fingers[i].penetration, depth[i]) << "trial " << trial << ", finger " << i;
    }
    EXPECT_EQ(report.palm_clearance, palm) << "trial " << trial;
    EXPECT_EQ(report.hand_object_clearance, std::min({palm, object[0], object[1], object[2], object[3]}))
        << "trial " << trial;
    EXPECT_EQ(report.hand_self_clearance, self) << "trial " << trial;
    if (std::min({self, object[0], object[1], object[2], object[3]}) < 0.0) ++meeting;
  }
  EXPECT_GT(meeting, 30) << "too few configurations where bodies meet to test the minima there";
}

TEST_F(SahReachability, ANormal30DegreesOffIsRejectedAsNormal) {
  ContactTargets turned = targets_;
  turned.normals.col(1) = Eigen::AngleAxisd(30 * kDegree, Vector3d::UnitZ()) * turned.normals.col(1);
  ASSERT_EQ(failures(verdict(reference_of(q_), turned, &reference_solid_, criterion_)), "normal");
  const ReachReport report = evaluate(q_, turned, &*solid_);
  EXPECT_EQ(report.failures(), "normal");
  EXPECT_GT(report.fingers[1].normal_angle_deg, 30.0 - criterion_.normal_tolerance_deg);
  EXPECT_GT(report.violation, 0.0);
}

TEST_F(SahReachability, AFingertip3mmInsideIsRejectedAsPenetration) {
  // The bottom face, where only the thumb touches, moved 3 mm out: the thumb's sphere is
  // 3 mm inside the object; the targets stay where they were.
  std::vector<Vector2d> contour = object_->points();
  for (Vector2d& p : contour)
    if (p.y() < -24.999) p.y() -= 3.0;
  const Prism solid(contour, 20.0);
  ref::Solid reference{contour, 10.0};
  ASSERT_EQ(failures(verdict(reference_of(q_), targets_, &reference, criterion_)), "penetration");
  const ReachReport report = evaluate(q_, targets_, &solid);
  EXPECT_EQ(report.failures(), "penetration");
  EXPECT_NEAR(report.fingers[0].penetration, 3.0, 0.1);
}

// A solid whose guide (Solid::guide) is another: its own queries are `exact`'s.
class GuidedSolid final : public Solid {
 public:
  GuidedSolid(const Solid& exact, const Solid& guide) : exact_(exact), guide_(guide) {
    lower_ = exact.lower().cwiseMin(guide.lower());
    upper_ = exact.upper().cwiseMax(guide.upper());
  }
  Distance point(const Vector3d& x) const override { return exact_.point(x); }
  Distance segment(const Vector3d& a, const Vector3d& b, double cutoff) const override { return exact_.segment(a, b, cutoff); }
  Distance box(const Vector3d& c, const Eigen::Matrix3d& r, const Vector3d& h, double cutoff) const override {
    return exact_.box(c, r, h, cutoff);
  }
  Distance convex(const ConvexBody& body, const BodyPose& pose, double cutoff) const override {
    return exact_.convex(body, pose, cutoff);
  }
  const Solid& guide() const override { return guide_; }

 private:
  const Solid &exact_, &guide_;
};

// The guide judges, the solid confirms: a configuration the guide finds executable is
// judged again by the solid itself (here the thumb is 3 mm inside the solid but not its
// guide), while one the guide rejects keeps the guide's measures, and the IK's residuals
// are the guide's.
TEST_F(SahReachability, WhatTheGuideFindsExecutableTheSolidJudgesAgain) {
  std::vector<Vector2d> contour = object_->points();
  for (Vector2d& p : contour)
    if (p.y() < -24.999) p.y() -= 3.0;
  const Prism moved(contour, 20.0);
  const GuidedSolid lenient(moved, *solid_), strict(*solid_, moved);
  const Reachability confirmed(*hand_, &lenient, criterion_), guided(*hand_, &strict, criterion_);
  const ReachReport by_solid = confirmed.evaluate(targets_, q_);
  EXPECT_EQ(by_solid.failures(), "penetration");
  EXPECT_NEAR(by_solid.fingers[0].penetration, 3.0, 0.1);
  const ReachReport by_guide = guided.evaluate(targets_, q_);
  EXPECT_EQ(by_guide.failures(), "penetration");
  EXPECT_NEAR(by_guide.fingers[0].penetration, 3.0, 0.1);
  ReachWorkspace workspace;
  Eigen::VectorXd lenient_residuals(confirmed.residual_count()), strict_residuals(guided.residual_count());
  confirmed.residuals(targets_, q_, lenient_residuals, nullptr, workspace);
  guided.residuals(targets_, q_, strict_residuals, nullptr, workspace);
  const auto hinges = [&](const Eigen::VectorXd& r) { return r.tail(r.size() - confirmed.objective_count()).norm(); };
  EXPECT_EQ(hinges(lenient_residuals), 0.0) << "the lenient guide sees no penetration";
  EXPECT_GT(hinges(strict_residuals), 10.0) << "the strict guide's thumb hinge, 10 x (3 - 0.5)";
}

TEST_F(SahReachability, ALinkThroughTheObjectIsRejectedAsHandObject) {
  // The rectangle with a thin spike grown from its boundary to just past the middle of one
  // phalanx (seen from above), as a prism thick enough to reach it: that link goes
  // through the object, the fingertips still touch their targets.
  const auto fingers = ref::fingers(reference_of(q_));
  const std::vector<Vector2d>& outline = object_->points();
  for (const ref::Finger& f : fingers)
    for (const auto& [a, b] : {std::pair{f.second, f.third}, std::pair{f.base, f.second}}) {
      const Vector3d middle = 0.5 * (a + b);
      std::size_t nearest = 0;
      for (std::size_t k = 0; k < outline.size(); ++k)
        if ((outline[k] - middle.head<2>()).norm() < (outline[nearest] - middle.head<2>()).norm()) nearest = k;
      const Vector2d foot = outline[nearest];
      const Vector2d along = (middle.head<2>() - foot).normalized();
      const Vector2d across(-along.y(), along.x());
      std::vector<Vector2d> contour(outline.begin(), outline.begin() + static_cast<std::ptrdiff_t>(nearest));
      contour.push_back(foot - 2.0 * across);
      contour.push_back(middle.head<2>() + 2.0 * along);
      contour.push_back(foot + 2.0 * across);
      contour.insert(contour.end(), outline.begin() + static_cast<std::ptrdiff_t>(nearest) + 1, outline.end());
      const double thickness = 2.0 * (std::abs(middle.z()) + 10.0);
      ref::Solid reference{contour, thickness / 2};
      if (failures(verdict(reference_of(q_), targets_, &reference, criterion_)) != "hand_object") continue;
      const Prism solid(contour, thickness);
      const ReachReport report = evaluate(q_, targets_, &solid);
      EXPECT_EQ(report.failures(), "hand_object");
      EXPECT_LT(report.hand_object_clearance, 0.0);
      return;
    }
  FAIL() << "no spike under a phalanx meets only the links";
}

// Joints drawn at random (seeded) from q_ until the independent model finds exactly the
// `wanted` failure, the targets being the fingertips where they are (no object).
std::optional<Eigen::VectorXd> draw_configuration(const Hand& hand, const Eigen::VectorXd& from,
                                                  const ReachCriterion& criterion, const std::string& wanted) {
  std::mt19937_64 random(53);
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  for (int draw = 0; draw < 20000; ++draw) {
    Eigen::VectorXd q = from;
    for (Eigen::Index k = 6; k < 19; ++k) q[k] = std::uniform_real_distribution<double>(lower[k], upper[k])(random);
    FingertipKinematics tips;
    hand.forward_kinematics(q, tips, false);
    if (failures(verdict(reference_of(q), {tips.positions, tips.normals}, nullptr, criterion)) == wanted) return q;
  }
  return std::nullopt;
}

// A drawn configuration that the independent model finds violating exactly `check`
// (targets: its own fingertips, no object) is rejected by the framework with that check
// alone named, and a negative clearance between fingers.
void expect_draw_rejected_as(const Hand& hand, const Eigen::VectorXd& from, const ReachCriterion& criterion,
                             const std::string& check) {
  const auto q = draw_configuration(hand, from, criterion, check);
  ASSERT_TRUE(q) << "no joint draw violates only " << check;
  FingertipKinematics tips;
  hand.forward_kinematics(*q, tips, false);
  const ReachReport report = Reachability(hand, nullptr, criterion).evaluate({tips.positions, tips.normals}, *q);
  EXPECT_EQ(report.failures(), check);
  EXPECT_LT(report.hand_self_clearance, 0.0);
}

TEST_F(SahReachability, TwoIntersectingFingertipsAreRejectedAsFingertipCollision) {
  expect_draw_rejected_as(*hand_, q_, criterion_, "fingertip_collision");
}

TEST_F(SahReachability, CrossedFingersAreRejectedAsHandSelf) {
  expect_draw_rejected_as(*hand_, q_, criterion_, "hand_self");
}

TEST_F(SahReachability, FingertipsOffTheirContactsInSumAreRejectedAsDistance) {
  // The fingertips where they are as targets, each moved 1.4 mm along x (the faces):
  // each fingertip (and sphere centre) within finger_tolerance = 1.5 mm of its target,
  // but R = 5.6 mm above a reach_tolerance of 4 mm.
  ReachCriterion tight = criterion_;
  tight.reach_tolerance = 4.0;
  FingertipKinematics tips;
  hand_->forward_kinematics(q_, tips, false);
  ContactTargets moved{tips.positions, tips.normals};
  for (Eigen::Index i = 0; i < 4; ++i) moved.points.col(i) += 1.4 * Vector3d::UnitX();
  ASSERT_EQ(failures(verdict(reference_of(q_), moved, &reference_solid_, tight)), "distance");
  const ReachReport report = Reachability(*hand_, &*solid_, tight).evaluate(moved, q_);
  EXPECT_EQ(report.failures(), "distance");
  EXPECT_GT(report.cost, 4.0);
  EXPECT_EQ(report.violation, 0.0);  // checks 2-6 hold
}

}  // namespace
}  // namespace reachgrasp

namespace reachgrasp {
namespace {

// Contacts the fingertips cannot touch at once: the SAH's 10 mm spheres tangent at two
// contacts of one face 15 mm apart intersect (25 mm apart they do not); the two-finger
// hand's point tips only need distinct points.
TEST_F(SahReachability, ContactsCloserThanTheFingertipsAllowAreIncompatible) {
  const Reachability sah(*hand_, &*solid_, criterion_);
  std::string why;
  EXPECT_TRUE(sah.contacts_compatible(targets_, &why)) << why;
  ContactTargets close = targets_;
  close.points.col(2) = close.points.col(1) + Vector3d(15.0, 0.0, 0.0);  // middle 15 mm from index, same face
  EXPECT_FALSE(sah.contacts_compatible(close, &why));
  EXPECT_NE(why.find("fingers 1 and 2"), std::string::npos) << why;
  close.points.col(2) = close.points.col(1) + Vector3d(25.0, 0.0, 0.0);
  EXPECT_TRUE(sah.contacts_compatible(close, &why)) << why;

  const PluginPtr<Hand> pinch = loader_.load<Hand>("two_finger_opening");
  const Reachability points(*pinch, &*solid_, criterion_);
  ContactTargets two = contact_targets(object_->surface(), Grasp{67, 300});
  EXPECT_TRUE(points.contacts_compatible(two, &why)) << why;
  two = contact_targets(object_->surface(), Grasp{67, 67});
  EXPECT_FALSE(points.contacts_compatible(two, &why));
  EXPECT_NE(why.find("share a contact point"), std::string::npos) << why;
}

// On a support plane: the reported environment clearance is the least height of any body
// above it by the independent model, at configurations around the grasp and planes through
// the hand; the check fails exactly where that height is negative, and the violation grows
// by the depth of each body below the plane.
TEST_F(SahReachability, ABodyBelowTheSupportPlaneIsRejectedAsEnvironment) {
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> joint(-0.3, 0.3), offset(-20.0, 60.0);
  int below = 0, above = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q = q_;
    for (Eigen::Index k = 6; k < q.size(); ++k) q[k] += joint(random);
    const Vector3d up = Vector3d(joint(random), joint(random), 1.0).normalized();
    const SupportPlane plane(up, offset(random), 0.0);
    const ReachReport without = evaluate(q, targets_, &*solid_);
    const ReachReport report = Reachability(*hand_, &*solid_, criterion_, &plane).evaluate(targets_, q);
    const std::vector<double> heights = ref::body_heights(reference_of(q), up, plane.offset());
    const double lowest = *std::min_element(heights.begin(), heights.end());
    double depths = 0.0;
    for (double height : heights) depths += std::max(0.0, -height);
    EXPECT_NEAR(report.environment_clearance, lowest, 1e-6) << trial;
    EXPECT_EQ(report.environment, lowest < 0.0 ? CheckStatus::fail : CheckStatus::pass) << trial;
    EXPECT_NEAR(report.violation, without.violation + depths, 1e-6) << trial;  // each body's depth
    EXPECT_EQ(without.environment, CheckStatus::not_applicable);
    (lowest < 0.0 ? below : above) += 1;
  }
  EXPECT_GT(below, 20);
  EXPECT_GT(above, 20);
}

// With a support plane, a contact is touchable only where the fingertip sphere tangent at
// it (centre p − r n) is at least the clearance above the plane.
TEST_F(SahReachability, ContactsWhoseFingertipWouldBeTooNearThePlaneAreIncompatible) {
  std::string why;
  // The rectangle's contacts lie in z = 0 with normals in it: their tip spheres reach
  // 10 mm below. A plane 12 mm below with clearance 1 leaves room; 10.5 mm below does not.
  const SupportPlane room(Vector3d::UnitZ(), 12.0, 1.0), tight(Vector3d::UnitZ(), 10.5, 1.0);
  EXPECT_TRUE(Reachability(*hand_, &*solid_, criterion_, &room).contacts_compatible(targets_, &why)) << why;
  EXPECT_FALSE(Reachability(*hand_, &*solid_, criterion_, &tight).contacts_compatible(targets_, &why));
  EXPECT_NE(why.find("finger 0"), std::string::npos) << why;
  EXPECT_NEAR(Reachability(*hand_, &*solid_, criterion_, &tight)
                  .support_margin(0, targets_.points.col(0), targets_.normals.col(0)),
              -0.5, 1e-9);
  // Tilted so that finger 2's contact is higher than the others: only finger 2 may touch.
  const Vector3d up = Vector3d(0.0, 1.0, 1.0).normalized();
  const SupportPlane tilted(up, 0.0, 0.0);
  const Reachability on_tilted(*hand_, &*solid_, criterion_, &tilted);
  for (Eigen::Index i = 0; i < 4; ++i) {
    const double r = ref::kTipRadius;
    const Vector3d p = targets_.points.col(i), n = targets_.normals.col(i);
    EXPECT_NEAR(on_tilted.support_margin(static_cast<std::size_t>(i), p, n), up.dot(p - r * n) - r, 1e-9) << i;
  }
}

// The residuals' Jacobian (positions, normal hinges, depths, clearances, heights above a
// support plane through the hand) against central differences, on configurations near a
// grasp of the rectangle where hinges are active.
TEST_F(SahReachability, ResidualJacobianMatchesFiniteDifferences) {
  ReachCriterion strict = criterion_;
  strict.normal_tolerance_deg = 0.5;  // make the normal hinges active
  strict.penetration_tolerance = 0.2;
  const SupportPlane plane(Vector3d(0.2, 0.1, 1.0).normalized(), 0.0, 0.0);
  const Reachability reachability(*hand_, &*solid_, strict, &plane);
  std::mt19937_64 random(41);
  std::normal_distribution<double> noise(0.0, 1.0);
  ReachWorkspace workspace;
  const Eigen::Index rows = reachability.residual_count();
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q = q_;
    for (Eigen::Index k = 0; k < q.size(); ++k) q[k] += (k < 3 ? 4.0 : 0.08) * noise(random);
    Eigen::VectorXd r(rows), plus(rows), minus(rows);
    Eigen::MatrixXd jacobian;
    reachability.residuals(targets_, q, r, &jacobian, workspace);
    Eigen::MatrixXd numeric(rows, q.size());
    const double h = 1e-6;
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      Eigen::VectorXd step = q;
      step[k] += h;
      reachability.residuals(targets_, step, plus, nullptr, workspace);
      step[k] -= 2 * h;
      reachability.residuals(targets_, step, minus, nullptr, workspace);
      numeric.col(k) = (plus - minus) / (2 * h);
    }
    for (Eigen::Index row = 0; row < rows; ++row) {
      // Skip rows at a hinge's kink (one side zero, the other not).
      bool kink = false;
      for (Eigen::Index k = 0; k < q.size() && !kink; ++k) {
        Eigen::VectorXd step = q;
        step[k] += h;
        reachability.residuals(targets_, step, plus, nullptr, workspace);
        kink = (plus[row] == 0.0) != (r[row] == 0.0);
      }
      if (kink) continue;
      ++compared;
      const double scale = std::max(1.0, numeric.row(row).norm());
      EXPECT_LT((jacobian.row(row) - numeric.row(row)).norm(), 1e-3 * scale)
          << "trial " << trial << ", residual " << row << "\nanalytic " << jacobian.row(row) << "\nnumeric  "
          << numeric.row(row);
    }
  }
  EXPECT_GT(compared, 40 * 20);
}

// The Allegro (hands/allegro, boxes on every finger link): the residual Jacobian, box
// against box between fingers included, is that of the residuals (central differences),
// near postures where fingers and object come close.
TEST(UrdfReachability, AllegroResidualJacobianMatchesFiniteDifferences) {
  if (!conformance::plugin_built("hand", "urdf")) GTEST_SKIP() << "hand plugin 'urdf' is not built";
  const PluginLoader loader{{REACHGRASP_PLUGIN_DIR}};
  const PluginPtr<Hand> hand = testing::load_urdf_hand(loader, "allegro");
  ObjectSpec spec;
  spec.shape = "rectangle";
  spec.width = 80;
  spec.height = 60;
  spec.points = 400;
  const Object object = make_object(spec);
  const Prism solid(object.points(), 20.0);
  ReachCriterion criterion;
  criterion.normal_tolerance_deg = 0.5;
  criterion.penetration_tolerance = 0.2;
  const SupportPlane plane(Vector3d(-0.1, 0.2, 1.0).normalized(), 5.0, 0.0);  // through the hand
  const Reachability reachability(*hand, &solid, criterion, &plane);
  const ContactTargets targets = contact_targets(object.surface(), Grasp{395, 29, 183, 213});
  const auto environment_rows = static_cast<Eigen::Index>(hand->collision_bodies().size());  // the last rows
  const std::vector<Eigen::VectorXd> postures = hand->starting_postures(targets);
  std::mt19937_64 random(43);
  std::normal_distribution<double> noise(0.0, 1.0);
  ReachWorkspace workspace;
  const Eigen::Index rows = reachability.residual_count();
  int compared = 0, active_hinges = 0, active_environment = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::VectorXd q = postures[static_cast<std::size_t>(trial) % postures.size()];
    for (Eigen::Index k = 0; k < q.size(); ++k) q[k] += (k < 3 ? 4.0 : 0.15) * noise(random);
    Eigen::VectorXd lower, upper;
    hand->variable_bounds(lower, upper);
    q = q.cwiseMax(lower).cwiseMin(upper);
    Eigen::VectorXd r(rows), plus(rows), minus(rows);
    Eigen::MatrixXd jacobian;
    reachability.residuals(targets, q, r, &jacobian, workspace);
    const double h = 1e-6;
    Eigen::MatrixXd numeric(rows, q.size());
    // Rows where a residual is not smooth at q (a hinge's kink, or a box distance where the
    // nearest features switch: the one-sided differences disagree) are not compared.
    std::vector<bool> kink(static_cast<std::size_t>(rows), false);
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      if (q[k] - h < lower[k] || q[k] + h > upper[k]) continue;
      Eigen::VectorXd step = q;
      step[k] = q[k] + h;
      reachability.residuals(targets, step, plus, nullptr, workspace);
      step[k] = q[k] - h;
      reachability.residuals(targets, step, minus, nullptr, workspace);
      numeric.col(k) = (plus - minus) / (2 * h);
      for (Eigen::Index row = 0; row < rows; ++row) {
        const double forward = (plus[row] - r[row]) / h, backward = (r[row] - minus[row]) / h;
        kink[static_cast<std::size_t>(row)] = kink[static_cast<std::size_t>(row)] ||
                                              (plus[row] == 0.0) != (r[row] == 0.0) ||
                                              (minus[row] == 0.0) != (r[row] == 0.0) ||
                                              std::abs(forward - backward) > 1e-4 * std::max(1.0, std::abs(forward));
      }
    }
    for (Eigen::Index k = 0; k < q.size(); ++k)
      if (q[k] - h < lower[k] || q[k] + h > upper[k]) numeric.col(k) = jacobian.col(k);  // at a bound: not compared
    for (Eigen::Index row = 0; row < rows; ++row) {
      if (kink[static_cast<std::size_t>(row)]) continue;
      ++compared;
      if (row >= reachability.objective_count() && r[row] != 0.0) ++active_hinges;
      if (row >= rows - environment_rows && r[row] != 0.0) ++active_environment;
      const double scale = std::max(1.0, numeric.row(row).norm());
      EXPECT_LT((jacobian.row(row) - numeric.row(row)).norm(), 1e-3 * scale)
          << "trial " << trial << ", residual " << row << "\nanalytic " << jacobian.row(row) << "\nnumeric  "
          << numeric.row(row);
    }
  }
  EXPECT_GT(compared, 40 * 20);
  EXPECT_GT(active_hinges, 40) << "the constraints were hardly ever active";
  EXPECT_GT(active_environment, 40) << "no body was below the support plane";
}

}  // namespace
}  // namespace reachgrasp
