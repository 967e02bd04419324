// The planar hull by supporting planes (DESIGN §1.3) against qhull's (ConvexHull): the
// same facets (merged where coplanar), the same vertices and the same ε, on known
// degenerate inputs (points on a facet or an edge, repeated points, flat and collinear
// sets) and on random sets full of coplanar and repeated points.
#include "reachgrasp/planar_hull.hpp"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {
namespace {

std::string describe(const Eigen::Matrix3Xd& points) {
  std::ostringstream out;
  out.precision(17);
  out << "points (one per column):\n" << points;
  return out.str();
}

// Points that coincide are one vertex; which of them qhull makes the vertex depends on
// the order it meets them in (PlanarHull takes the first). This names each point of a
// set by the first point that coincides with it.
PlanarHull::PointSet first_of_coincident(const Eigen::Matrix3Xd& points, PlanarHull::PointSet set) {
  PlanarHull::PointSet out = 0;
  for (Eigen::Index c = 0; c < points.cols(); ++c) {
    if (!((set >> c) & 1u)) continue;
    Eigen::Index first = 0;
    while (points.col(first) != points.col(c)) ++first;
    out |= PlanarHull::PointSet{1} << first;
  }
  return out;
}

PlanarHull::PointSet as_set(const Eigen::Matrix3Xd& points, const std::vector<std::size_t>& columns) {
  PlanarHull::PointSet set = 0;
  for (std::size_t c : columns) set |= PlanarHull::PointSet{1} << c;
  return first_of_coincident(points, set);
}

// Same full-dimensionality, vertices, facets (vertices on it, normal and offset within
// `plane_tolerance`) and depth; vertices up to the choice among coincident points.
void expect_same_hull_as_qhull(const Eigen::Matrix3Xd& points, double plane_tolerance = 1e-12) {
  SCOPED_TRACE(describe(points));
  const ConvexHull qhull(points);
  const PlanarHull hull(points);
  ASSERT_EQ(hull.full_dimensional(), qhull.full_dimensional()) << "qhull: " << qhull.message()
                                                               << "; planar hull: " << hull.message();
  if (!qhull.full_dimensional()) {
    EXPECT_FALSE(hull.message().empty());
    EXPECT_EQ(hull.plane_count(), 0);
    EXPECT_EQ(hull.vertices(), 0u);
    EXPECT_EQ(hull.origin_depth(), -std::numeric_limits<double>::infinity());
    return;
  }
  EXPECT_TRUE(hull.message().empty());
  EXPECT_EQ(hull.vertices(), first_of_coincident(points, hull.vertices())) << "of coincident points, the first";
  EXPECT_EQ(hull.vertices(), as_set(points, qhull.vertices()))
      << "planar hull " << std::bitset<16>(hull.vertices()) << ", qhull "
      << std::bitset<16>(as_set(points, qhull.vertices()));
  ASSERT_EQ(hull.plane_count(), static_cast<int>(qhull.facets().size()));
  for (const HullFacet& facet : qhull.facets()) {
    int matches = 0;
    for (int h = 0; h < hull.plane_count(); ++h) {
      if ((hull.plane_points(h) & hull.vertices()) != as_set(points, facet.vertices)) continue;
      ++matches;
      EXPECT_LE((hull.normals().col(h) - facet.normal).norm(), plane_tolerance) << "plane " << h;
      EXPECT_NEAR(hull.offsets()(h), facet.offset, plane_tolerance) << "plane " << h;
    }
    EXPECT_EQ(matches, 1) << "qhull facet with normal " << facet.normal.transpose() << " and vertices "
                          << std::bitset<16>(as_set(points, facet.vertices));
  }
  EXPECT_NEAR(hull.origin_depth(), qhull.origin_depth(), plane_tolerance);
}

Eigen::Matrix3Xd columns(std::initializer_list<Eigen::Vector3d> points) {
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(points.size()));
  Eigen::Index c = 0;
  for (const Eigen::Vector3d& p : points) out.col(c++) = p;
  return out;
}

// The unit cube's corners, then `extra`.
Eigen::Matrix3Xd cube_and(std::initializer_list<Eigen::Vector3d> extra) {
  Eigen::Matrix3Xd points(3, 8 + static_cast<Eigen::Index>(extra.size()));
  for (int c = 0; c < 8; ++c) points.col(c) << (c & 1), ((c >> 1) & 1), ((c >> 2) & 1);
  points.rightCols(static_cast<Eigen::Index>(extra.size())) = columns(extra);
  return points;
}

TEST(PlanarHull, KnownHullsWithCoplanarInteriorAndRepeatedPoints) {
  struct Case {
    const char* name;
    Eigen::Matrix3Xd points;
    int planes;
    PlanarHull::PointSet vertices;
    std::size_t points_per_plane;  // on every plane: its vertices and the points inside its facet
    double depth;
  };
  const std::vector<Case> cases = {
      {"octahedron", columns({{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}), 8, 0b111111u, 3,
       1.0 / std::sqrt(3.0)},
      // Four coplanar corners a face: one plane, as qhull merges the two triangles.
      {"cube", cube_and({}), 6, 0xffu, 4, 0.0},
      {"cube and an interior point", cube_and({{0.3, 0.6, 0.5}}), 6, 0xffu, 4, 0.0},
      {"cube and a facet's centre", cube_and({{0.5, 0.5, 1.0}}), 6, 0xffu, 0, 0.0},
      {"cube and an edge's midpoint", cube_and({{0.5, 1.0, 1.0}}), 6, 0xffu, 0, 0.0},
      {"tetrahedron, a point inside a facet, one inside an edge",
       columns({{0, 0, 0}, {3, 0, 0}, {0, 3, 0}, {0, 0, 3}, {1, 1, 1}, {1.5, 1.5, 0}}), 4, 0b001111u, 0, 0.0},
      {"tetrahedron, each corner twice",
       columns({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 1}}), 4,
       0b01010101u, 6, 0.0},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PlanarHull hull(c.points);
    ASSERT_TRUE(hull.full_dimensional()) << hull.message();
    EXPECT_EQ(hull.plane_count(), c.planes);
    EXPECT_EQ(hull.vertices(), c.vertices) << std::bitset<16>(hull.vertices());
    EXPECT_NEAR(hull.origin_depth(), c.depth, 1e-15);
    for (int h = 0; h < hull.plane_count(); ++h) {
      EXPECT_NEAR(hull.normals().col(h).norm(), 1.0, 1e-15);
      for (Eigen::Index p = 0; p < c.points.cols(); ++p)
        EXPECT_LE(hull.normals().col(h).dot(c.points.col(p)) + hull.offsets()(h), 1e-15) << "outward, inside <= 0";
      if (c.points_per_plane > 0) EXPECT_EQ(std::bitset<16>(hull.plane_points(h)).count(), c.points_per_plane);
    }
    expect_same_hull_as_qhull(c.points);
  }
}

TEST(PlanarHull, FlatCollinearTooFewOrNonFiniteSetsAreNotFullDimensionalAndSayWhy) {
  struct Case {
    const char* name;
    Eigen::Matrix3Xd points;
    std::string message;  // a part of it
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {"square and centre in z = 0", columns({{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0.5, 0.5, 0}}), "flat"},
      {"five on a line", columns({{0, 0, 1}, {1, 2, 1}, {2, 4, 1}, {3, 6, 1}, {1.5, 3, 1}}), "line"},
      {"one point six times", Eigen::Matrix3Xd::Ones(3, 6), "line"},
      {"three points", Eigen::Matrix3Xd::Identity(3, 3), "3 points cannot span a 3-dimensional hull"},
      {"a NaN", columns({{1, 0, 0}, {0, nan, 0}, {0, 0, 1}, {0, 0, 0}}), "non-finite coordinates"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PlanarHull hull(c.points);
    EXPECT_FALSE(hull.full_dimensional());
    EXPECT_NE(hull.message().find(c.message), std::string::npos) << hull.message();
    EXPECT_EQ(hull_quality(hull).status, FcStatus::degenerate);
    expect_same_hull_as_qhull(c.points);
  }
  EXPECT_THROW(PlanarHull(Eigen::Matrix3Xd::Zero(3, PlanarHull::kMaxPoints + 1)), std::invalid_argument);
}

// 16 points of a circle in z = 0, moved off it by up to 1.2e-11: within a few
// kFlatTolerance of flat, so that planes through three of them with the others no more
// than kFlatTolerance outside are more than a polytope of 16 vertices has facets. That is
// degenerate too (qhull builds 28 facets, origin depth 4.5e-12: not FC either).
TEST(PlanarHull, ASetWithinRoundingOfFlatIsDegenerateNotAnOverflow) {
  Eigen::Matrix3Xd points(3, 16);
  const double z[16] = {-1.4580510714229688e-12, -2.1996386129987347e-12, 1.4951596415928011e-12,
                        1.3150841553582255e-13,  -2.189214947382091e-12,  7.5274059413729511e-12,
                        -8.6577469295886368e-13, -8.9614668863056978e-12, -5.2242061821695234e-13,
                        4.2417086365029325e-12,  1.9471839203920543e-12,  -1.2087132185630244e-11,
                        5.3061992373001237e-13,  -8.7859013569038264e-13, -1.914699501977845e-12,
                        2.4681278993113729e-12};
  const double step = 2.0 * std::acos(-1.0) / 16.0;
  for (int c = 0; c < 16; ++c) points.col(c) << std::cos(c * step), std::sin(c * step), z[c];
  const PlanarHull hull(points);
  EXPECT_FALSE(hull.full_dimensional());
  EXPECT_NE(hull.message().find("within rounding"), std::string::npos) << hull.message();
  EXPECT_EQ(hull.plane_count(), 0);
}

// Random sets of points of the lattice {-1, 0, 1}³, moved by `jitter` (normally
// distributed, each coordinate): on the lattice itself every set is full of coplanar and
// collinear points, repeats and points inside facets and edges; jittered by 1e-6, of
// slivers, nearly coincident points and facets at angles down to ~1e-6 rad (far above
// kFlatTolerance, so that no point lands within it of another's plane by chance). The
// plane of a sliver of height h is only known to ~1e-16 / h.
void expect_same_hulls_on_lattice_sets(double jitter, std::uint64_t seed) {
  const double plane_tolerance = jitter > 0.0 ? 1e-9 : 1e-12;
  std::mt19937_64 random(seed);
  std::uniform_int_distribution<int> coordinate(-1, 1);
  std::uniform_int_distribution<int> count(4, PlanarHull::kMaxPoints);
  std::normal_distribution<double> shift(0.0, jitter > 0.0 ? jitter : 1.0);
  int full_dimensional = 0;
  for (int draw = 0; draw < 1000; ++draw) {
    Eigen::Matrix3Xd points(3, count(random));
    for (Eigen::Index c = 0; c < points.cols(); ++c)
      for (int r = 0; r < 3; ++r) {
        points(r, c) = coordinate(random);
        if (jitter > 0.0) points(r, c) += shift(random);
      }
    full_dimensional += PlanarHull(points).full_dimensional();
    expect_same_hull_as_qhull(points, plane_tolerance);
    if (::testing::Test::HasFailure()) return;
  }
  EXPECT_GT(full_dimensional, 500);
}

TEST(PlanarHull, AgreesWithQhullOnRandomLatticePointSets) { expect_same_hulls_on_lattice_sets(0.0, 11); }

TEST(PlanarHull, AgreesWithQhullOnRandomNearlyDegenerateSets) { expect_same_hulls_on_lattice_sets(1e-6, 12); }

// Grasps of 4 to 8 fingers on a rectangle: contacts on one face share their forces, so
// their wrenches make coplanar facets and edge-interior points; μ = 0 repeats each wrench.
TEST(PlanarHull, AgreesWithQhullOnManyFingeredRectangleGrasps) {
  ObjectSpec spec;
  spec.shape = "rectangle";
  spec.points = 40;
  const Object object = make_object(spec);
  std::mt19937_64 random(5);
  std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
  std::uniform_int_distribution<std::size_t> fingers(4, kMaxFingers);
  for (double friction : {0.0, 0.5}) {
    const WrenchModel wrenches(object, friction);
    for (int draw = 0; draw < 300; ++draw) {
      Grasp grasp;
      for (std::size_t i = fingers(random); i > 0; --i) grasp.push_back(contact(random));
      SCOPED_TRACE(grasp.to_string());
      expect_same_hull_as_qhull(wrenches.grasp_wrenches(grasp));
      if (HasFailure()) return;
    }
  }
}

// The certificate never refuses a grasp the hull finds FC, and for full-dimensional
// wrenches refuses every grasp whose hull leaves the origin outside.
TEST(CertainlyNotForceClosure, RefusesOnlyWhatTheHullRefusesAndAllItLeavesOutside) {
  ObjectSpec star;
  star.shape = "star";
  star.points = 100;
  ObjectSpec rectangle;
  rectangle.shape = "rectangle";
  rectangle.points = 40;
  std::mt19937_64 random(6);
  std::uniform_int_distribution<std::size_t> fingers(2, kMaxFingers);
  int refused = 0, fc = 0;
  for (const ObjectSpec& spec : {star, rectangle}) {
    const Object object = make_object(spec);
    std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
    for (double friction : {0.0, 0.1, 0.5}) {
      const WrenchModel wrenches(object, friction);
      for (int draw = 0; draw < 2000; ++draw) {
        Grasp grasp;
        // Half the draws with few fingers, where most grasps are not FC.
        for (std::size_t i = std::max<std::size_t>(2, fingers(random) / (draw % 2 + 1)); i > 0; --i)
          grasp.push_back(contact(random));
        const GraspWrenches w = wrenches.grasp_wrenches(grasp);
        const PlanarHull hull(w);
        const GraspQuality quality = hull_quality(hull);
        const bool certain = certainly_not_force_closure(w);
        if (certain) EXPECT_NE(quality.status, FcStatus::force_closure) << grasp.to_string();
        if (hull.full_dimensional() && quality.epsilon < -1e-12) EXPECT_TRUE(certain) << grasp.to_string();
        refused += certain;
        fc += quality.status == FcStatus::force_closure;
        if (HasFailure()) return;
      }
    }
  }
  EXPECT_GT(refused, 2000);
  EXPECT_GT(fc, 2000);
}

// The largest angle between neighbouring force directions of a set of planar wrenches:
// below π iff the forces leave no closed half-plane free.
double largest_force_gap(const GraspWrenches& w) {
  std::vector<double> angles;
  for (Eigen::Index c = 0; c < w.cols(); ++c) angles.push_back(std::atan2(w(1, c), w(0, c)));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * M_PI - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap;
}

// The two-finger start draws: the filled slots of the table hold distinct pairs (a
// uniform filled slot is a uniform pair). The table holds every pair of contacts whose
// forces span the plane, so every pair certainly_not_force_closure lets through; the pairs
// it holds that may_close passes include every FC pair and are FC with cones 1e-4 rad
// wider (no pair refused by more than rounding gets through). On objects with faces
// (many equal cones), curves and corners, frictionless to a cone almost a half-plane.
TEST(TwoFingerPairs, HoldEveryFcPairAndNothingFarFromFc) {
  ObjectSpec star, rectangle, ellipse;
  star.shape = "star";
  star.points = 90;
  rectangle.shape = "rectangle";
  rectangle.points = 60;
  ellipse.shape = "ellipse";
  ellipse.points = 71;
  for (const ObjectSpec& spec : {star, rectangle, ellipse}) {
    const Object object = make_object(spec);
    const std::size_t n = object.size();
    for (double friction : {0.0, 0.1, 0.5, 2.0, 1e5}) {
      SCOPED_TRACE(spec.shape + ", mu = " + std::to_string(friction));
      const WrenchModel wrenches(object, friction);
      // (μ past kMaxFriction acts as kMaxFriction: no wider cone to check against.)
      const bool widens = friction < 1e3;
      const WrenchModel wider(object, widens ? std::tan(std::atan(friction) + 1e-4) : friction);
      const TwoFingerPairs pairs(wrenches);
      ASSERT_EQ(pairs.positions(), n);
      std::vector<char> held(n * n, 0);
      std::uint64_t filled = 0;
      for (std::size_t position = 0; position < n; ++position)
        for (std::size_t offset = 0; offset < pairs.most_partners(); ++offset) {
          const std::optional<Grasp> pair = pairs.at(position, offset);
          if (!pair) continue;
          ++filled;
          ASSERT_EQ(pair->size(), 2u);
          ASSERT_LT((*pair)[0], n);
          ASSERT_LT((*pair)[1], n);
          char& seen = held[(*pair)[0] * n + (*pair)[1]];
          ASSERT_EQ(seen, 0) << "pair " << pair->to_string() << " in two slots";
          seen = 1;
        }
      EXPECT_EQ(filled, pairs.size());
      std::size_t spanning = 0, fc = 0;
      for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) {
          const Grasp pair{a, b};
          const GraspWrenches w = wrenches.grasp_wrenches(pair);
          const double gap = largest_force_gap(w);
          const bool spans = gap < M_PI - 1e-12, closes = evaluate_grasp_quality(wrenches, pair).status == FcStatus::force_closure;
          const bool drawn = held[a * n + b] && pairs.may_close(pair);
          spanning += spans;
          fc += closes;
          if (!certainly_not_force_closure(w)) EXPECT_TRUE(spans) << pair.to_string();
          if (spans) EXPECT_TRUE(held[a * n + b]) << pair.to_string() << " spans but is not in the table";
          if (held[a * n + b]) EXPECT_LT(gap, M_PI + 1e-8) << pair.to_string() << " in the table, gap " << gap;
          if (closes) EXPECT_TRUE(drawn) << pair.to_string() << " is FC but never drawn";
          if (drawn && widens) EXPECT_EQ(evaluate_grasp_quality(wider, pair).status, FcStatus::force_closure) << pair.to_string();
          if (HasFailure()) return;
        }
      if (friction == 0.0) EXPECT_EQ(fc, 0u);
      if (friction == 0.5) EXPECT_GT(fc, n);
      if (friction == 1e5) EXPECT_GT(spanning, n * n / 2);
      // Most slots are filled, so that few draws are empty.
      if (spanning > 0) EXPECT_GT(static_cast<double>(pairs.size()), 0.3 * static_cast<double>(n * pairs.most_partners()));
    }
  }
}

}  // namespace
}  // namespace reachgrasp
