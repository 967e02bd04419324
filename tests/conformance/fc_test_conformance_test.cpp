// Conformance of every force-closure test plugin (DESIGN §1.3): known-answer grasps
// written once, and agreement of all plugins with each other on random grasps of the
// paper's objects. A new FC plugin joins by adding its name to kFcPlugins.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/wrench.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp {
namespace {

const std::vector<std::string> kFcPlugins = {"qhull", "lp", "two_finger_antipodal", "facet_enumeration", "simplex"};
// Plugins whose margin is the Ferrari–Canny ε itself (checked against the oracle).
const std::set<std::string> kEpsilonMargin = {"qhull", "facet_enumeration"};

PluginPtr<ForceClosureTest> load(const std::string& name) {
  return PluginLoader({REACHGRASP_PLUGIN_DIR}).load<ForceClosureTest>(name);
}

ObjectSpec shape(const std::string& name) {
  ObjectSpec spec;
  spec.shape = name;
  if (name == "rectangle") spec.width = 12, spec.height = 6;        // the paper's Example 1
  if (name == "trapezium") spec.bottom = 10, spec.top = 4, spec.height = 8;  // Example 2
  return spec;
}

bool supports(const ForceClosureTest& test, std::size_t fingers) {
  return test.supports(fingers, kPlanarWrenchesPerContact, kPlanarWrenchDimension).supported;
}

// --- Known answers ----------------------------------------------------------------
// Rectangle 12 x 6, 200 points, counter-clockwise from the bottom-left corner:
// 0..66 bottom (x = -6 + 0.18 (k + 0.5)), 67..99 right, 100..166 top, 167..199 left.
// Trapezium 10/4/8: 0..63 bottom, 64..118 right leg, 119..144 top, 145..199 left leg.
struct KnownAnswer {
  const char* name;
  const char* object;
  double friction;
  Grasp grasp;
  FcStatus expected;
};

void PrintTo(const KnownAnswer& c, std::ostream* os) { *os << c.name; }

const KnownAnswer kKnownAnswers[] = {
    {"pinch_straight_across", "rectangle", 0.5, {33, 133}, FcStatus::force_closure},
    {"pinch_offset_enough_friction", "rectangle", 0.5, {33, 125}, FcStatus::force_closure},  // 1.38/6 < 0.5
    {"pinch_offset_too_little_friction", "rectangle", 0.2, {33, 125}, FcStatus::not_force_closure},  // > 0.2
    {"pinch_across_the_long_way", "rectangle", 0.3, {83, 183}, FcStatus::force_closure},
    {"pinch_frictionless", "rectangle", 0.0, {33, 133}, FcStatus::degenerate},
    {"coincident_contacts", "rectangle", 0.5, {33, 33}, FcStatus::degenerate},
    {"two_on_one_face", "rectangle", 0.5, {10, 11}, FcStatus::degenerate},
    {"bottom_and_side", "rectangle", 0.5, {10, 80}, FcStatus::not_force_closure},
    {"three_fingers_left_right_top", "rectangle", 0.5, {183, 83, 133}, FcStatus::force_closure},
    {"three_fingers_cannot_push_right", "rectangle", 0.5, {33, 83, 50}, FcStatus::not_force_closure},
    {"three_fingers_on_one_face", "rectangle", 0.5, {10, 33, 60}, FcStatus::degenerate},
    // Two fingers in a notch of the star (200 points) pushing its sides apart: each force
    // points away from the other finger, along the line between them, inside both cones
    // at μ = 2 (ε = 0.0014). The only such grasps of the star need μ > 1.
    {"spread_apart_in_a_notch", "star", 2.0, {7, 193}, FcStatus::force_closure},
    {"four_fingers_one_per_edge", "trapezium", 0.5, {32, 91, 132, 172}, FcStatus::force_closure},
    {"four_fingers_legs_only_low_friction", "trapezium", 0.1, {70, 80, 190, 180}, FcStatus::not_force_closure},
    // Frictionless form closure: left at y = -0.93, right at y = +0.93, bottom at
    // x = -3.03, top at x = +3.03 balance every force and torque ...
    {"four_frictionless_form_closure", "rectangle", 0.0, {188, 88, 16, 116}, FcStatus::force_closure},
    // ... but with both vertical contacts on the bottom nothing pushes down.
    {"four_frictionless_nothing_pushes_down", "rectangle", 0.0, {188, 88, 16, 50}, FcStatus::not_force_closure},
};

class FcKnownAnswers : public ::testing::TestWithParam<std::tuple<std::string, KnownAnswer>> {};

TEST_P(FcKnownAnswers, MatchTheExpectedStatus) {
  const auto& [plugin_name, c] = GetParam();
  const PluginPtr<ForceClosureTest> test = load(plugin_name);
  if (!supports(*test, c.grasp.size())) GTEST_SKIP() << plugin_name << " does not handle " << c.grasp.size() << " fingers";
  const Object object = make_object(shape(c.object));
  const WrenchModel wrenches(object, c.friction);
  const GraspWrenches w = wrenches.grasp_wrenches(c.grasp);
  // The known answer itself agrees with the brute-force oracle.
  const double oracle = testing::brute_force_epsilon(w);
  if (c.expected == FcStatus::degenerate) EXPECT_EQ(oracle, -std::numeric_limits<double>::infinity());
  else EXPECT_EQ(oracle > 1e-9, c.expected == FcStatus::force_closure) << "oracle ε = " << oracle;

  const GraspContacts contacts = wrenches.grasp_contacts(c.grasp);
  const FcResult result = test->evaluate(w, kPlanarWrenchesPerContact, &contacts);
  EXPECT_EQ(result.status, c.expected) << plugin_name << " on " << c.name << ": " << to_string(result.status) << " "
                                       << result.message << " (margin " << result.margin << ")";
  if (result.status == FcStatus::force_closure) EXPECT_GT(result.margin, 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllFcPlugins, FcKnownAnswers,
                         ::testing::Combine(::testing::ValuesIn(kFcPlugins), ::testing::ValuesIn(kKnownAnswers)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
                         });

class FcRawWrenches : public ::testing::TestWithParam<std::string> {};

TEST_P(FcRawWrenches, AFlatWrenchSetIsDegenerateAndAnOctahedronIsFc) {
  const PluginPtr<ForceClosureTest> test = load(GetParam());
  Eigen::MatrixXd flat(3, 4);
  flat << 1, -1, 0.2, -0.3, 0.5, 0.4, -1, -0.6, 0, 0, 0, 0;
  EXPECT_EQ(test->evaluate(flat, 2).status, FcStatus::degenerate);
  if (!supports(*test, 3)) return;
  Eigen::MatrixXd octahedron(3, 6);
  octahedron << 1, -1, 0, 0, 0, 0, 0, 0, 1, -1, 0, 0, 0, 0, 0, 0, 1, -1;
  EXPECT_EQ(test->evaluate(octahedron, 2).status, FcStatus::force_closure);
  octahedron.row(0).array() += 1.5;  // origin now outside
  EXPECT_EQ(test->evaluate(octahedron, 2).status, FcStatus::not_force_closure);
}

TEST_P(FcRawWrenches, NonFiniteWrenchesAreAStatusNotACrash) {
  const PluginPtr<ForceClosureTest> test = load(GetParam());
  Eigen::MatrixXd w = Eigen::MatrixXd::Identity(3, 4);
  w(1, 3) = std::nan("");
  EXPECT_EQ(test->evaluate(w, 2).status, FcStatus::degenerate);
}

INSTANTIATE_TEST_SUITE_P(AllFcPlugins, FcRawWrenches, ::testing::ValuesIn(kFcPlugins));

// --- Six dimensions: contacts on the unit sphere ----------------------------------------
// Points p (unit), inward normals -p, no neighbours; μ = 0.5, 8 cone edges; ρ = 1.
ContactSurface on_sphere(const std::vector<Eigen::Vector3d>& directions) {
  Eigen::Matrix3Xd points(3, static_cast<Eigen::Index>(directions.size()));
  for (std::size_t i = 0; i < directions.size(); ++i) points.col(static_cast<Eigen::Index>(i)) = directions[i].normalized();
  return ContactSurface(points, -points, std::vector<std::vector<std::uint32_t>>(directions.size()));
}

// The contacts `chosen` of a surface as one plugin call sees them: 8 cone edges each (and
// the two torsion wrenches of soft fingers), torque scale ρ.
FcResult evaluate_on(const ForceClosureTest& test, const ContactSurface& surface, const std::vector<std::size_t>& chosen,
                     double mu, double rho = 1.0, double torsion = 0.0) {
  const FrictionModel friction{mu, 8, torsion};
  Eigen::MatrixXd wrenches(6, 0), w;
  GraspContacts contacts;
  contacts.points.resize(3, static_cast<Eigen::Index>(chosen.size()));
  contacts.normals.resize(3, static_cast<Eigen::Index>(chosen.size()));
  contacts.friction = mu;
  contacts.torque_scale = rho;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    primitive_wrenches(surface, chosen[i], friction, rho, w);
    wrenches.conservativeResize(6, wrenches.cols() + w.cols());
    wrenches.rightCols(w.cols()) = w;
    contacts.points.col(static_cast<Eigen::Index>(i)) = surface.point(chosen[i]);
    contacts.normals.col(static_cast<Eigen::Index>(i)) = surface.normal(chosen[i]);
  }
  return test.evaluate(wrenches, friction.wrenches_per_contact(surface), &contacts);
}

TEST(FcSixDimensions, TheConeEdgesLieOnTheFrictionConeAndCarryTheirTorque) {
  const ContactSurface surface = on_sphere({{1, 2, 3}});
  Eigen::MatrixXd w;
  primitive_wrenches(surface, 0, FrictionModel{0.5, 8}, 2.0, w);
  ASSERT_EQ(w.rows(), 6);
  ASSERT_EQ(w.cols(), 8);
  const Eigen::Vector3d p = surface.point(0), n = surface.normal(0);
  for (Eigen::Index j = 0; j < 8; ++j) {
    const Eigen::Vector3d f = w.col(j).head<3>();
    EXPECT_NEAR(f.norm(), 1.0, 1e-15);
    EXPECT_NEAR(std::acos(f.dot(n)), std::atan(0.5), 1e-12) << "edge " << j;
    EXPECT_LT((w.col(j).tail<3>() - p.cross(f) / 2.0).norm(), 1e-15);
    // Successive edges 45° apart round the cone's axis.
    const Eigen::Vector3d next = w.col((j + 1) % 8).head<3>();
    const Eigen::Vector3d a = f - f.dot(n) * n, b = next - next.dot(n) * n;
    EXPECT_NEAR(std::acos(a.normalized().dot(b.normalized())), M_PI / 4, 1e-12);
  }
  EXPECT_THROW(primitive_wrenches(surface, 0, FrictionModel{0.5, 2}, 1.0, w), std::invalid_argument);
}

// Soft fingers: after the 8 cone edges, the normal force with the torque p × n ± γ n.
TEST(FcSixDimensions, SoftFingersAddTheNormalForceTurningEitherWayAboutTheNormal) {
  const ContactSurface surface = on_sphere({{1, 2, 3}});
  Eigen::MatrixXd point, soft;
  primitive_wrenches(surface, 0, FrictionModel{0.5, 8}, 2.0, point);
  primitive_wrenches(surface, 0, FrictionModel{0.5, 8, 0.3}, 2.0, soft);
  ASSERT_EQ(soft.cols(), 10);
  EXPECT_EQ(soft.leftCols(8), point);
  const Eigen::Vector3d p = surface.point(0), n = surface.normal(0);
  for (const Eigen::Index c : {8, 9}) {
    EXPECT_LT((soft.col(c).head<3>() - n).norm(), 1e-15);
    // About the contact point the torque is along the normal, ±γ: its part along n.
    const Eigen::Vector3d about_contact = 2.0 * soft.col(c).tail<3>() - p.cross(n);
    EXPECT_LT((about_contact - (c == 8 ? 0.3 : -0.3) * n).norm(), 1e-15);
  }
  EXPECT_THROW(primitive_wrenches(surface, 0, FrictionModel{0.5, 8, -1.0}, 1.0, soft), std::invalid_argument);
  EXPECT_THROW(primitive_wrenches(surface, 0, FrictionModel{0.5, 8, std::nan("")}, 1.0, soft), std::invalid_argument);
}

struct SixDimensionalAnswer {
  const char* name;
  std::vector<Eigen::Vector3d> directions;
  double mu;
  FcStatus expected;
  double torsion = 0.0;  // γ of soft fingers (0: point contacts)
};

// Point contacts on a sphere: every normal passes through the centre, so torques come
// from friction alone.
const std::vector<SixDimensionalAnswer> kSixDimensionalAnswers = {
    // No torque about the axis through two antipodal contacts: the wrenches are flat.
    {"two_antipodal", {{0, 0, 1}, {0, 0, -1}}, 0.5, FcStatus::degenerate},
    // Frictionless: no torque at all, however many contacts.
    {"three_frictionless", {{1, 0, 0}, {0, 1, 0}, {-1, -1, 1}}, 0.0, FcStatus::degenerate},
    {"six_frictionless_faces", {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}, 0.0,
     FcStatus::degenerate},
    // Four contacts at a tetrahedron's vertices squeeze, and their friction resists any
    // torque.
    {"tetrahedron", {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}, 0.5, FcStatus::force_closure},
    // Four contacts on the upper cap: nothing pushes the sphere up.
    {"upper_cap", {{1, 0, 1}, {-1, 0, 1}, {0, 1, 1}, {0, -1, 1}}, 0.5, FcStatus::not_force_closure},
    // Soft fingers resist the torque about the axis: two antipodal ones close (a parallel
    // gripper's grasp), unless frictionless (nothing pushes across the axis) or on one side.
    {"two_antipodal_soft", {{0, 0, 1}, {0, 0, -1}}, 0.5, FcStatus::force_closure, 0.2},
    {"two_antipodal_soft_frictionless", {{0, 0, 1}, {0, 0, -1}}, 0.0, FcStatus::degenerate, 0.2},
    {"two_soft_on_one_cap", {{1, 0, 1}, {-1, 0, 1}}, 0.5, FcStatus::not_force_closure, 0.2},
};

class FcSixDimensionalAnswers : public ::testing::TestWithParam<std::tuple<std::string, SixDimensionalAnswer>> {};

TEST_P(FcSixDimensionalAnswers, MatchTheExpectedStatus) {
  const auto& [plugin_name, c] = GetParam();
  const PluginPtr<ForceClosureTest> test = load(plugin_name);
  const std::size_t per_contact = FrictionModel{c.mu, 8, c.torsion}.wrenches_per_contact(on_sphere({{0, 0, 1}}));
  if (!test->supports(c.directions.size(), per_contact, 6).supported) GTEST_SKIP() << plugin_name << " does not decide R^6";
  const ContactSurface surface = on_sphere(c.directions);
  std::vector<std::size_t> every(surface.size());
  std::iota(every.begin(), every.end(), std::size_t{0});
  const FcResult result = evaluate_on(*test, surface, every, c.mu, 1.0, c.torsion);
  EXPECT_EQ(result.status, c.expected) << plugin_name << " on " << c.name << ": " << to_string(result.status) << " "
                                       << result.message;
}

INSTANTIATE_TEST_SUITE_P(AllFcPlugins, FcSixDimensionalAnswers,
                         ::testing::Combine(::testing::ValuesIn(kFcPlugins), ::testing::ValuesIn(kSixDimensionalAnswers)),
                         [](const auto& info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param).name; });

// Four frictional contacts at the centres of four side faces of a box (a closed mesh):
// the normals balance the forces in the plane, friction along z lifts and turns it about
// x and y, friction in the plane turns it about z: FC. Frictionless, the same contacts
// cannot push along z: not FC (the wrenches are flat).
TEST(FcSixDimensions, FourOpposedContactsOnABoxCloseWithFrictionOnly) {
  const ContactSurface box = mesh_surface(box_mesh(Eigen::Vector3d(2, 2, 2), 2));
  std::vector<std::size_t> centres;
  for (const Eigen::Vector3d& centre : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 1, 0),
                                        Eigen::Vector3d(0, -1, 0)})
    for (std::size_t k = 0; k < box.size(); ++k)
      if ((box.point(k) - centre).norm() < 1e-12) centres.push_back(k);
  ASSERT_EQ(centres.size(), 4u);
  for (const std::string& name : kFcPlugins) {
    const PluginPtr<ForceClosureTest> test = load(name);
    if (!test->supports(4, 8, 6).supported) continue;
    EXPECT_EQ(evaluate_on(*test, box, centres, 0.5).status, FcStatus::force_closure) << name;
    EXPECT_NE(evaluate_on(*test, box, centres, 0.0).status, FcStatus::force_closure) << name;
  }
}

// Every plugin that decides R^6 agrees on random 3-to-5-finger grasps of three closed
// meshes (a sphere, a box and a cylinder, mesh.hpp) at three μ, 8 cone edges each, ρ the
// farthest vertex from the centre. Grasps within 1e-6 of the FC boundary by qhull's ε are
// skipped: there the tests may legitimately differ.
TEST(FcSixDimensions, PluginsAgreeOnRandomGraspsOfMeshes) {
  std::vector<std::pair<std::string, PluginPtr<ForceClosureTest>>> tests;
  for (const std::string& name : kFcPlugins)
    if (PluginPtr<ForceClosureTest> test = load(name); test->supports(4, 8, 6).supported) tests.emplace_back(name, std::move(test));
  ASSERT_GE(tests.size(), 2u) << "fewer than two plugins decide R^6: nothing to compare";
  ASSERT_EQ(tests.front().first, "qhull") << "the boundary is judged by qhull's ε";
  const auto position = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find_if(tests.begin(), tests.end(), [&](const auto& t) { return t.first == name; }) -
                                    tests.begin());
  };
  const std::size_t lp = position("lp"), simplex = position("simplex");
  ASSERT_LT(simplex, tests.size()) << "simplex, the fast test in R^6, is not among them";
  const std::vector<std::pair<std::string, TriangleMesh>> meshes = {
      {"sphere", sphere_mesh(1.0, 12, 6)},
      {"box", box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 3)},
      {"cylinder", cylinder_mesh(0.8, 2.0, 12, 2)}};
  std::mt19937_64 random(14);
  long compared = 0, fc = 0, near_boundary = 0;
  std::map<std::string, long> disagreements;
  for (const auto& [mesh_name, mesh] : meshes) {
    const ContactSurface surface = mesh_surface(mesh);
    const double rho = surface.points().colwise().norm().maxCoeff();
    std::uniform_int_distribution<std::size_t> contact(0, surface.size() - 1);
    for (double mu : {0.2, 0.5, 1.0}) {
      for (std::size_t fingers : {3u, 4u, 5u})
        for (int trial = 0; trial < 380; ++trial) {
          std::vector<std::size_t> chosen(fingers);
          for (std::size_t& k : chosen) k = contact(random);
          std::vector<FcResult> results;
          for (const auto& [name, test] : tests) results.push_back(evaluate_on(*test, surface, chosen, mu, rho));
          const FcResult& hull = results.front();  // qhull: margin = ε
          if (hull.status != FcStatus::degenerate && std::abs(hull.margin) < 1e-6) {
            ++near_boundary;
            continue;
          }
          ++compared;
          const bool closes = hull.status == FcStatus::force_closure;
          fc += closes;
          for (std::size_t t = 1; t < tests.size(); ++t)
            if ((results[t].status == FcStatus::force_closure) != closes && ++disagreements[tests[t].first] <= 3)
              ADD_FAILURE() << tests[t].first << " says " << to_string(results[t].status) << ", qhull "
                            << to_string(hull.status) << " (ε " << hull.margin << ") on the " << mesh_name
                            << " with μ = " << mu << ", " << fingers << " fingers";
          // lp and simplex solve the same LP: the same optimum d*.
          if (closes && lp < tests.size() && simplex < tests.size())
            EXPECT_NEAR(results[simplex].margin, results[lp].margin, 1e-9) << "on the " << mesh_name;
        }
    }
  }
  for (const auto& [name, count] : disagreements) ADD_FAILURE() << name << " disagreed with qhull on " << count << " grasps";
  EXPECT_GE(compared + near_boundary, 10000);
  EXPECT_GT(fc, 1000);  // both answers are exercised
  EXPECT_GT(compared - fc, 1000);
  std::cout << "[ FC agreement, R^6 ] " << compared << " grasps compared (" << fc << " FC), " << near_boundary
            << " within 1e-6 of the boundary skipped\n";
}

TEST(FcCapabilities, TheAntipodalTestRefusesAnythingButTwoPlanarContactsWithAReason) {
  const PluginPtr<ForceClosureTest> test = load("two_finger_antipodal");
  EXPECT_TRUE(test->supports(2, 2, 3).supported);
  const Capability four = test->supports(4, 2, 3);
  EXPECT_FALSE(four.supported);
  EXPECT_NE(four.reason.find("two planar"), std::string::npos) << four.reason;
  EXPECT_FALSE(test->supports(2, 4, 6).supported);
}

// --- Agreement on random grasps ---------------------------------------------------------
TEST(FcAgreement, AllPluginsAgreeOnRandomGraspsOfThePaperObjectsAwayFromTheBoundary) {
  std::vector<PluginPtr<ForceClosureTest>> tests;
  for (const std::string& name : kFcPlugins) tests.push_back(load(name));
  std::mt19937_64 random(2026);
  long compared = 0, near_boundary = 0, fc_grasps = 0;
  std::map<std::string, long> disagreements;
  for (const char* object_name : {"rectangle", "trapezium", "ellipse", "star"}) {
    const Object object = make_object(shape(object_name));
    std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
    for (double friction : {0.1, 0.3, 0.5, 1.0}) {
      const WrenchModel wrenches(object, friction);
      for (std::size_t fingers : {2u, 3u, 4u})
        for (int trial = 0; trial < 2100; ++trial) {
          Grasp grasp;
          for (std::size_t i = 0; i < fingers; ++i) grasp.push_back(contact(random));
          const GraspWrenches w = wrenches.grasp_wrenches(grasp);
          const GraspContacts contacts = wrenches.grasp_contacts(grasp);
          // Within tolerance of the FC boundary, tests may legitimately differ.
          const double epsilon = testing::brute_force_epsilon(w);
          if (std::isfinite(epsilon) && std::abs(epsilon) < 1e-6) {
            ++near_boundary;
            continue;
          }
          const bool expected = epsilon > 0.0;
          fc_grasps += expected;
          ++compared;
          for (std::size_t t = 0; t < tests.size(); ++t) {
            if (!supports(*tests[t], fingers)) continue;
            const FcResult result = tests[t]->evaluate(w, kPlanarWrenchesPerContact, &contacts);
            if ((result.status == FcStatus::force_closure) != expected) {
              if (++disagreements[kFcPlugins[t]] <= 3)
                ADD_FAILURE() << kFcPlugins[t] << " says " << to_string(result.status) << " for " << grasp.to_string()
                              << " on the " << object_name << " with mu = " << friction << " (oracle ε = " << epsilon
                              << ")";
            }
            // A margin that is ε itself is checked against the independent oracle.
            if (kEpsilonMargin.count(kFcPlugins[t]) && expected)
              EXPECT_NEAR(result.margin, epsilon, 1e-9) << kFcPlugins[t] << " " << grasp.to_string();
          }
        }
    }
  }
  for (const auto& [name, count] : disagreements) ADD_FAILURE() << name << " disagreed on " << count << " grasps";
  EXPECT_GE(compared + near_boundary, 100000);
  EXPECT_GT(fc_grasps, 5000);  // the sample exercises both answers
  std::cout << "[ FC agreement ] " << compared << " grasps compared (" << fc_grasps << " FC), " << near_boundary
            << " within 1e-6 of the boundary skipped\n";
  RecordProperty("compared", static_cast<int>(compared));
  RecordProperty("near_boundary", static_cast<int>(near_boundary));
}

}  // namespace
}  // namespace reachgrasp
