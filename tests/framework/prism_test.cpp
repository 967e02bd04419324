// The solid of a planar object: known answers, agreement with FCL (a triangle mesh of the
// same solid) and with brute force, and derivatives by finite differences.
#include "reachgrasp/prism.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>
#include <fcl/fcl.h>
#include <gtest/gtest.h>

namespace reachgrasp {
namespace {

using Contour = std::vector<Eigen::Vector2d>;

Contour rectangle(double width, double height) {
  return {{-width / 2, -height / 2}, {width / 2, -height / 2}, {width / 2, height / 2}, {-width / 2, height / 2}};
}

// The paper's star r(φ) = 3 / (1 + 0.5 cos 3φ) scaled by 9: radius 18 to 54, not convex.
Contour star(int vertices) {
  Contour contour;
  for (int k = 0; k < vertices; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / vertices, r = 27.0 / (1.0 + 0.5 * std::cos(3.0 * phi));
    contour.emplace_back(r * std::cos(phi), r * std::sin(phi));
  }
  return contour;
}

// A U of width 6 and height 6 with a notch 2 wide and 4 deep: x in [2, 4], y in [2, 6].
Contour u_shape() { return {{0, 0}, {6, 0}, {6, 6}, {4, 6}, {4, 2}, {2, 2}, {2, 6}, {0, 6}}; }

// A comb `teeth` wide: teeth + 1 tips at y = 6 one apart, notches at y = 3 between, on a
// base 3 tall; tips of 19° (acute vertices, outside and in: the nearest feature is often
// a vertex whose two edges turn by more than 90°).
Contour comb(int teeth = 10) {
  Contour contour{{0, 0}, {teeth, 0}};
  for (int k = 0; k <= 2 * teeth; ++k) contour.emplace_back(teeth - 0.5 * k, k % 2 == 0 ? 6.0 : 3.0);
  return contour;
}

// --- brute force: every edge, the crossing-number inside test --------------------------

double segment_distance_2d(const Eigen::Vector2d& u, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
  const Eigen::Vector2d d = q - p;
  const double s = std::clamp((u - p).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (u - p - s * d).norm();
}

bool brute_inside(const Contour& c, const Eigen::Vector2d& u) {
  bool inside = false;
  for (std::size_t i = 0, j = c.size() - 1; i < c.size(); j = i++)
    if ((c[i].y() > u.y()) != (c[j].y() > u.y()) &&
        u.x() < (c[j].x() - c[i].x()) * (u.y() - c[i].y()) / (c[j].y() - c[i].y()) + c[i].x())
      inside = !inside;
  return inside;
}

double brute_signed_distance(const Contour& c, double h, const Eigen::Vector3d& x) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.size(); ++i)
    d = std::min(d, segment_distance_2d(x.head<2>(), c[i], c[(i + 1) % c.size()]));
  const double over = std::abs(x.z()) - h;
  if (brute_inside(c, x.head<2>())) return std::max(-d, over);
  return over > 0.0 ? std::hypot(d, over) : d;
}

// min over t in [0, 1] of f: dense samples, then golden-section refinement around every
// sampled local minimum that could hold the global one (f is Lipschitz with `lipschitz`).
template <class Function>
double sampled_minimum(const Function& f, double lipschitz, int samples) {
  std::vector<double> values(samples + 1);
  for (int k = 0; k <= samples; ++k) values[k] = f(static_cast<double>(k) / samples);
  const double spacing = 1.0 / samples, lowest = *std::min_element(values.begin(), values.end());
  double best = lowest;
  for (int k = 0; k <= samples; ++k) {
    if (values[k] > lowest + 2.0 * lipschitz * spacing) continue;
    if ((k > 0 && values[k - 1] < values[k]) || (k < samples && values[k + 1] < values[k])) continue;
    double low = std::max(0.0, (k - 1) * spacing), high = std::min(1.0, (k + 1) * spacing);
    for (int i = 0; i < 80; ++i) {
      const double m1 = high - 0.618 * (high - low), m2 = low + 0.618 * (high - low);
      if (f(m1) < f(m2)) high = m2;
      else low = m1;
    }
    best = std::min(best, f(0.5 * (low + high)));
  }
  return best;
}

double brute_segment_minimum(const Contour& c, double h, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return sampled_minimum([&](double t) { return brute_signed_distance(c, h, a + t * (b - a)); }, (b - a).norm(), 1500);
}

// --- FCL: the same solid as a closed triangle mesh --------------------------------------

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Ear clipping of a counter-clockwise simple polygon.
std::vector<std::array<int, 3>> triangulate(const Contour& p) {
  std::vector<int> open(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) open[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  std::size_t at = 0, misses = 0;
  while (open.size() > 3) {
    const std::size_t m = open.size();
    const int a = open[(at + m - 1) % m], b = open[at % m], c = open[(at + 1) % m];
    bool ear = cross(p[b] - p[a], p[c] - p[a]) > 0.0;
    for (std::size_t k = 0; ear && k < m; ++k) {
      const int v = open[k];
      if (v == a || v == b || v == c) continue;
      ear = !(cross(p[b] - p[a], p[v] - p[a]) >= 0.0 && cross(p[c] - p[b], p[v] - p[b]) >= 0.0 &&
              cross(p[a] - p[c], p[v] - p[c]) >= 0.0);
    }
    if (ear) {
      triangles.push_back({a, b, c});
      open.erase(open.begin() + static_cast<std::ptrdiff_t>(at % m));
      misses = 0;
    } else {
      at = (at + 1) % m;
      if (++misses > 2 * m) throw std::runtime_error("triangulate: no ear (not simple?)");
    }
  }
  triangles.push_back({open[0], open[1], open[2]});
  return triangles;
}

// The caps of a contour that is star-shaped about the origin, as a fan from there: ear
// clipping would give slivers, on which FCL's GJK loses precision.
std::vector<std::array<int, 3>> fan(const Contour& p) {
  std::vector<std::array<int, 3>> triangles;
  const int n = static_cast<int>(p.size());
  for (int i = 0; i < n; ++i) triangles.push_back({-1, i, (i + 1) % n});
  return triangles;
}

class FclSolid {
 public:
  FclSolid(const Contour& contour, double h, bool star_shaped) : contour_(contour), h_(h) {
    mesh_ = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    const auto at = [&](int i, double z) {
      return i < 0 ? fcl::Vector3d(0, 0, z) : fcl::Vector3d(contour[i].x(), contour[i].y(), z);
    };
    mesh_->beginModel();
    for (const auto& [a, b, c] : star_shaped ? fan(contour) : triangulate(contour)) {
      mesh_->addTriangle(at(a, h), at(b, h), at(c, h));
      mesh_->addTriangle(at(a, -h), at(c, -h), at(b, -h));
    }
    const int n = static_cast<int>(contour.size());
    for (int i = 0; i < n; ++i) {
      mesh_->addTriangle(at(i, -h), at((i + 1) % n, -h), at((i + 1) % n, h));
      mesh_->addTriangle(at(i, -h), at((i + 1) % n, h), at(i, h));
    }
    mesh_->endModel();
  }

  // Separation distance between the surface and the shape (meaningful when they do not meet).
  double distance(const std::shared_ptr<fcl::CollisionGeometryd>& shape, const fcl::Transform3d& pose) const {
    fcl::CollisionObjectd solid(mesh_), other(shape, pose);
    fcl::DistanceRequestd request;
    request.distance_tolerance = 1e-12;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    fcl::distance(&solid, &other, request, result);
    return result.min_distance;
  }
  // The solids meet: the shape crosses the surface, or a point of it (`inner`) is inside.
  bool meets(const std::shared_ptr<fcl::CollisionGeometryd>& shape, const fcl::Transform3d& pose,
             const Eigen::Vector3d& inner) const {
    fcl::CollisionObjectd solid(mesh_), other(shape, pose);
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::CollisionResultd result;
    return fcl::collide(&solid, &other, request, result) > 0 || brute_signed_distance(contour_, h_, inner) <= 0.0;
  }

 private:
  Contour contour_;
  double h_;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> mesh_;
};

constexpr double kFclRadius = 1e-9;  // points and segments as tiny spheres and capsules

fcl::Transform3d segment_pose(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = 0.5 * (a + b);
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), b - a).toRotationMatrix();
  return pose;
}

Eigen::Matrix3d random_rotation(std::mt19937_64& random) {
  std::normal_distribution<double> n;
  const Eigen::Vector4d q(n(random), n(random), n(random), n(random));
  return Eigen::Quaterniond(q.normalized()).toRotationMatrix();
}

// Query positions around a contour: its bounding box grown by `margin`, |z| <= h + margin.
struct Around {
  Around(const Contour& c, double h, double margin) {
    Eigen::Vector2d low = c[0], high = c[0];
    for (const auto& v : c) low = low.cwiseMin(v), high = high.cwiseMax(v);
    x = std::uniform_real_distribution<double>(low.x() - margin, high.x() + margin);
    y = std::uniform_real_distribution<double>(low.y() - margin, high.y() + margin);
    z = std::uniform_real_distribution<double>(-h - margin, h + margin);
  }
  Eigen::Vector3d operator()(std::mt19937_64& random) { return {x(random), y(random), z(random)}; }
  std::uniform_real_distribution<double> x, y, z;
};

Eigen::Vector3d random_direction(std::mt19937_64& random) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(random), n(random), n(random)).normalized();
}

// --- construction --------------------------------------------------------------------

TEST(PrismConstruction, RejectsBadContoursAndThicknesses) {
  EXPECT_THROW(Prism({{0, 0}, {1, 0}}, 1.0), std::invalid_argument);
  EXPECT_THROW(Prism({{0, 0}, {1, 0}, {1, 0}, {0, 0}}, 1.0), std::invalid_argument) << "2 distinct vertices";
  EXPECT_THROW(Prism({{0, 0}, {1, 0}, {2, 0}}, 1.0), std::invalid_argument) << "no area";
  EXPECT_THROW(Prism({{0, 0}, {1, 0}, {0, NAN}}, 1.0), std::invalid_argument);
  EXPECT_THROW(Prism(rectangle(1, 1), 0.0), std::invalid_argument);
  EXPECT_THROW(Prism(rectangle(1, 1), -1.0), std::invalid_argument);
  EXPECT_THROW(Prism(rectangle(1, 1), INFINITY), std::invalid_argument);
  const Prism prism({{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, 2.0);  // duplicates ignored
  EXPECT_EQ(prism.contour().size(), 6u) << "the contour as given";
  EXPECT_DOUBLE_EQ(prism.thickness(), 2.0);
  EXPECT_DOUBLE_EQ(prism.point({2, 0.5, 0}).distance, 1.0);
}

// Points spaced along straight sides (as an object's contact points are) are merged
// away: the solid, and every query on it, is that of the corners alone.
TEST(PrismConstruction, VerticesAlongStraightSidesChangeNoQuery) {
  const Contour corners = u_shape();
  Contour dense;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[(k + 1) % corners.size()];
    for (int s = 0; s < 37; ++s) dense.push_back(a + (s / 37.0) * (b - a));
  }
  const Prism exact(corners, 3.0), spaced(dense, 3.0);
  std::mt19937_64 random(41);
  std::uniform_real_distribution<double> coordinate(-2.0, 8.0), height(-3.0, 3.0), angle(-3.2, 3.2);
  const auto point = [&] { return Eigen::Vector3d(coordinate(random), coordinate(random), height(random)); };
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d x = point(), y = point();
    ASSERT_NEAR(spaced.point(x).distance, exact.point(x).distance, 1e-12) << x.transpose();
    ASSERT_NEAR(spaced.segment(x, y).distance, exact.segment(x, y).distance, 1e-9) << x.transpose() << " " << y.transpose();
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angle(random), Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d half(0.5, 1.0, 0.25);
    ASSERT_NEAR(spaced.box(x, rotation, half).distance, exact.box(x, rotation, half).distance, 1e-9) << x.transpose();
  }
  EXPECT_EQ(spaced.contour().size(), dense.size()) << "the contour as given";
}

// --- points --------------------------------------------------------------------------

// The rectangle 12 x 6, thickness 4: x in [-6, 6], y in [-3, 3], z in [-2, 2].
TEST(PrismPoint, KnownAnswersAroundARectangle) {
  const Prism prism(rectangle(12, 6), 4.0);
  const struct {
    Eigen::Vector3d x;
    double distance;
    Eigen::Vector3d direction;
  } cases[] = {
      {{7, 0, 0}, 1.0, {1, 0, 0}},                                       // beside a face
      {{7, 0, 3}, std::sqrt(2.0), Eigen::Vector3d(1, 0, 1).normalized()},  // beyond an edge
      {{7, -4, 3}, std::sqrt(3.0), Eigen::Vector3d(1, -1, 1).normalized()},  // beyond a corner
      {{1, 1, 5}, 3.0, {0, 0, 1}},                                       // above the top
      {{1, 1, -5}, 3.0, {0, 0, -1}},                                     // under the bottom
      {{8, 7, 0}, std::hypot(2.0, 4.0), Eigen::Vector3d(2, 4, 0).normalized()},  // beside a vertical edge
      {{5.5, 0, 0}, -0.5, {1, 0, 0}},                                    // inside near a face
      {{0, -2.75, 1}, -0.25, {0, -1, 0}},                                // inside near the long face
      {{1, 1, 1.9}, -0.1, {0, 0, 1}},                                    // inside near the top
      {{0, 0, 0}, -2.0, {0, 0, 1}},                                      // the centre: the caps are nearest
      {{6, 0, 0}, 0.0, {1, 0, 0}},                                       // on a face
  };
  for (const auto& c : cases) {
    const Prism::Distance d = prism.point(c.x);
    EXPECT_NEAR(d.distance, c.distance, 1e-14) << c.x.transpose();
    EXPECT_LT((d.direction - c.direction).norm(), 1e-14) << c.x.transpose() << " : " << d.direction.transpose();
    EXPECT_EQ(d.witness, c.x);
  }
}

TEST(PrismPoint, AgreesWithBruteForceEverywhereOnStarUAndCombInBothOrientations) {
  std::mt19937_64 random(3);
  for (const auto& [contour, h] : {std::pair{star(1000), 5.0}, std::pair{u_shape(), 1.0}, std::pair{comb(), 1.0}}) {
    Contour reversed(contour.rbegin(), contour.rend());
    const Prism prism(contour, 2 * h), clockwise(reversed, 2 * h);
    Around around(contour, h, 5.0);
    for (int trial = 0; trial < 3000; ++trial) {
      const Eigen::Vector3d x = around(random);
      const double expected = brute_signed_distance(contour, h, x);
      const Prism::Distance d = prism.point(x);
      ASSERT_NEAR(d.distance, expected, 1e-12 * (1 + std::abs(expected))) << x.transpose();
      ASSERT_NEAR(clockwise.point(x).distance, expected, 1e-12 * (1 + std::abs(expected)));
      ASSERT_NEAR(d.direction.norm(), 1.0, 1e-12);
    }
  }
}

TEST(PrismPoint, DirectionIsTheGradientByFiniteDifferences) {
  const Contour contour = star(1000);
  const Prism prism(contour, 10.0);
  std::mt19937_64 random(4);
  Around around(contour, 5.0, 5.0);
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Eigen::Vector3d x = around(random);
    const Prism::Distance d = prism.point(x);
    const double step = 1e-6;
    Eigen::Vector3d central, forward;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = step * Eigen::Vector3d::Unit(k);
      const double plus = prism.point(x + e).distance, minus = prism.point(x - e).distance;
      central(k) = (plus - minus) / (2 * step);
      forward(k) = (plus - d.distance) / step;
    }
    if ((central - forward).norm() > 1e-4) continue;  // a kink (medial axis, prism edge) in reach
    ++checked;
    ASSERT_LT((central - d.direction).norm(), 1e-5) << x.transpose();
  }
  EXPECT_GT(checked, 3800);
}

// --- segments ------------------------------------------------------------------------

TEST(PrismSegment, KnownAnswersAroundARectangle) {
  const Prism prism(rectangle(12, 6), 4.0);
  const struct {
    Eigen::Vector3d a, b;
    double distance;
  } cases[] = {
      {{-10, 0, 3}, {10, 0, 3}, 1.0},      // passing over the top
      {{-10, 4, 0}, {10, 4, 0}, 1.0},      // parallel to a side face, outside
      {{-10, 0, 0}, {10, 0, 0}, -2.0},     // crossing through the middle: the caps limit the depth
      {{-10, 0, 1.5}, {10, 0, 1.5}, -0.5}, // crossing near the top
      {{-10, 2.5, 0}, {10, 2.5, 0}, -0.5}, // crossing parallel to a face, inside: a flat deepest set
      {{-1, 0, 1}, {1, 0, 1}, -1.0},       // fully inside
      {{4, 2, 0}, {5, 2.5, 0}, -1.0},      // inside near a face: deepest at the end (4, 2)
      {{0, 0, -10}, {0, 0, 10}, -2.0},     // vertical through the middle
      {{7, 0, -10}, {7, 0, 10}, 1.0},      // vertical beside a face
      {{0, 0, 3}, {0, 0, 5}, 1.0},         // vertical above
  };
  for (const auto& c : cases) {
    const Prism::Distance d = prism.segment(c.a, c.b);
    EXPECT_NEAR(d.distance, c.distance, 1e-9) << c.a.transpose() << " -> " << c.b.transpose();
    EXPECT_NEAR(prism.point(d.witness).distance, d.distance, 1e-9) << "the witness attains it";
  }
  // Beyond the corner (-6, -3): on the line x + y = -12, whose nearest point to the corner
  // (x + y = -9), (-7.5, -4.5), is on the segment.
  EXPECT_NEAR(prism.segment({-8, -4, 0}, {-4, -8, 0}).distance, 3.0 / std::sqrt(2.0), 1e-12);
  // Across the edge x = 6, z = 2, 1 out and 1 up.
  EXPECT_NEAR(prism.segment({7, -1, 3}, {7, 1, 3}).distance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(prism.segment({3, 3, 3}, {3, 3, 3}).distance, 1.0, 1e-12) << "a point";
}

TEST(PrismSegment, MeetingIsExactAtTheBoundary) {
  const Prism square({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0);  // z in [-0.5, 0.5]
  for (const double gap : {1e-9, 1e-6, 1e-3}) {
    // Above the top, along the top's diagonal; beside a face; beyond a corner, tangentially.
    EXPECT_NEAR(square.segment({-1, -1, 0.5 + gap}, {2, 2, 0.5 + gap}).distance, gap, 1e-15);
    EXPECT_LE(square.segment({-1, -1, 0.5 - gap}, {2, 2, 0.5 - gap}).distance, 0.0);
    EXPECT_NEAR(square.segment({-1, -gap, 0}, {2, -gap, 0}).distance, gap, 1e-15);
    EXPECT_LE(square.segment({-1, gap, 0}, {2, gap, 0}).distance, 0.0);
    EXPECT_NEAR(square.segment({0, 2 + gap, 0}, {2 + gap, 0, 0}).distance, gap / std::sqrt(2.0), 1e-15);
    EXPECT_LE(square.segment({0, 2 - gap, 0}, {2 - gap, 0, 0}).distance, 0.0);
  }
  // Along a face, through two vertices, on the top rim: touching, 0.
  EXPECT_NEAR(square.segment({-1, 0, 0}, {2, 0, 0}).distance, 0.0, 1e-15);
  EXPECT_NEAR(square.segment({-1, 1, 0.5}, {2, 1, 0.5}).distance, 0.0, 1e-15);
  EXPECT_NEAR(square.segment({0, 2, 0}, {2, 0, 0}).distance, 0.0, 1e-15) << "touching the corner (1, 1)";
}

TEST(PrismSegment, SpansTheNotchOfAUWithoutTouching) {
  const Prism prism(u_shape(), 4.0);  // z in [-2, 2]
  EXPECT_NEAR(prism.segment({2.25, 4, 0}, {3.75, 4, 0}).distance, 0.25, 1e-12);
  EXPECT_NEAR(prism.segment({2.5, 7, 0}, {3.5, 3, 0}).distance, 0.5, 1e-12);
  EXPECT_NEAR(prism.segment({3, 2.5, -9}, {3, 2.5, 9}).distance, 0.5, 1e-12) << "vertical, in the notch";
  // Through both arms across the notch: two inside intervals, each 1 deep at its middle.
  const Prism::Distance through = prism.segment({-1, 4, 0}, {7, 4, 0});
  EXPECT_NEAR(through.distance, -1.0, 1e-7);
  EXPECT_TRUE(std::abs(through.witness.x() - 1.0) < 1e-6 || std::abs(through.witness.x() - 5.0) < 1e-6);
  // Over the notch, above the top: separated by 1 from the top face.
  EXPECT_NEAR(prism.segment({-1, 4, 3}, {7, 4, 3}).distance, 1.0, 1e-12);
}

TEST(PrismSegment, MeetingDepthIsTheMinimumOfTheSignedDistanceAlongIt) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> length(1.0, 60.0);
  for (const auto& [contour, h] : {std::pair{star(1000), 5.0}, std::pair{u_shape(), 2.0}, std::pair{comb(), 1.0}}) {
    const Prism prism(contour, 2 * h);
    Around around(contour, h, 2.0);
    int meeting = 0;
    for (int trial = 0; meeting < 150; ++trial) {
      const Eigen::Vector3d a = around(random);
      const Eigen::Vector3d b = a + length(random) * (contour.size() > 100 ? 1.0 : 0.15) * random_direction(random);
      const Prism::Distance d = prism.segment(a, b);
      if (d.distance > 0.0) continue;
      ++meeting;
      const double expected = brute_segment_minimum(contour, h, a, b);
      ASSERT_NEAR(d.distance, expected, 1e-6) << a.transpose() << " -> " << b.transpose();
      ASSERT_LE(d.distance, expected + 2e-7) << "never shallower than a sampled point";
      ASSERT_NEAR(brute_signed_distance(contour, h, d.witness), d.distance, 2e-7) << "the witness attains it";
    }
  }
}

// A cutoff changes nothing below it and turns every distance at or beyond it into +inf.
TEST(PrismSegment, CutoffKeepsWhatIsNearerAndDropsTheRest) {
  const Contour contour = star(1000);
  const Prism prism(contour, 10.0);
  std::mt19937_64 random(13);
  Around around(contour, 5.0, 12.0);
  std::uniform_real_distribution<double> length(0.0, 40.0), cutoff(0.5, 8.0);
  int kept = 0, dropped = 0, meeting = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d a = around(random), b = a + length(random) * random_direction(random);
    const double limit = cutoff(random);
    const Prism::Distance exact = prism.segment(a, b), cut = prism.segment(a, b, limit);
    if (exact.distance >= limit) {
      ASSERT_EQ(cut.distance, std::numeric_limits<double>::infinity()) << exact.distance << " vs cutoff " << limit;
      ++dropped;
      continue;
    }
    ASSERT_EQ(cut.distance, exact.distance) << a.transpose() << " -> " << b.transpose();
    ASSERT_EQ(cut.witness, exact.witness);
    ASSERT_EQ(cut.direction, exact.direction);
    ++(exact.distance > 0.0 ? kept : meeting);
  }
  EXPECT_GT(kept, 300);
  EXPECT_GT(dropped, 300);
  EXPECT_GT(meeting, 300);
}

// A line through 100 teeth crosses the contour 200 times, more than are held at once: they
// are read in chunks, and a chunk may end between two crossings at one tip.
TEST(PrismSegment, ManyCrossingsAreReadInChunks) {
  const Contour contour = comb(100);
  const Prism prism(contour, 2.0);
  const Eigen::Vector3d a(-1, 4.5, 0.25), b(101, 4.5, 0.95);
  EXPECT_NEAR(prism.segment(a, b).distance, brute_segment_minimum(contour, 1.0, a, b), 1e-6);
  // At y = 5.5 a whole tooth is 1/6 wide, its middle 0.5 / sqrt(37) from both sides.
  EXPECT_NEAR(prism.segment({101, 5.5, 0}, {-1, 5.5, 0}).distance, -0.5 / std::sqrt(37.0), 1e-7);
  EXPECT_NEAR(prism.segment({-1, 6, 0}, {101, 6, 0}).distance, 0.0, 1e-12) << "touching the 101 tips";
  EXPECT_NEAR(prism.segment({-1, 6 + 1e-6, 0}, {101, 6 + 1e-6, 0}).distance, 1e-6, 1e-12);
}

// d distance / d a = (1 − t) direction and d / d b = t direction (the envelope theorem),
// t the witness's parameter, wherever the deepest or nearest point is unique.
TEST(PrismSegment, EndpointDerivativesFollowTheEnvelopeTheorem) {
  const Contour contour = star(1000);
  const Prism prism(contour, 10.0);
  std::mt19937_64 random(9);
  Around around(contour, 5.0, 6.0);
  std::uniform_real_distribution<double> length(2.0, 40.0);
  int separated = 0, meeting = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Vector3d a = around(random), b = a + length(random) * random_direction(random);
    const Prism::Distance d = prism.segment(a, b);
    const double t = (d.witness - a).dot(b - a) / (b - a).squaredNorm();
    const bool inside = d.distance <= 0.0;
    const double step = inside ? 1e-3 : 1e-6, tolerance = inside ? 2e-3 : 1e-5;
    for (int end = 0; end < 2; ++end) {
      const Eigen::Vector3d v = random_direction(random) * step;
      const double plus = end == 0 ? prism.segment(a + v, b).distance : prism.segment(a, b + v).distance;
      const double minus = end == 0 ? prism.segment(a - v, b).distance : prism.segment(a, b - v).distance;
      const double central = (plus - minus) / (2 * step), forward = (plus - d.distance) / step;
      if (std::abs(central - forward) > tolerance) continue;  // not smooth here
      const double expected = (end == 0 ? 1.0 - t : t) * d.slope * d.direction.dot(v) / step;
      ASSERT_NEAR(central, expected, tolerance) << a.transpose() << " -> " << b.transpose() << " end " << end;
      ++(inside ? meeting : separated);
    }
  }
  EXPECT_GT(separated, 2000);
  EXPECT_GT(meeting, 500);
}

// --- boxes ---------------------------------------------------------------------------

TEST(PrismBox, KnownAnswersAroundASquareAndARectangle) {
  const Prism square({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0);  // z in [-0.5, 0.5]
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d half(0.5, 0.5, 0.5);
  EXPECT_NEAR(square.box({2.5, 0.5, 0}, identity, half).distance, 1.0, 1e-14) << "beside a face";
  EXPECT_NEAR(square.box({2, 2, 0}, identity, half).distance, std::sqrt(0.5), 1e-14) << "diagonally";
  EXPECT_NEAR(square.box({2, 2, 2}, identity, half).distance, std::sqrt(1.5), 1e-14) << "corner to corner";
  EXPECT_NEAR(square.box({0.5, 0.5, 3}, identity, half).distance, 2.0, 1e-14) << "above";
  EXPECT_NEAR(square.box({1.1 + std::sqrt(0.5), 0.5, 0}, turned, half).distance, 0.1, 1e-14) << "rotated 45°";
  EXPECT_NEAR(square.box({1.5 + 1e-9, 0.5, 0}, identity, half).distance, 1e-9, 1e-15);
  EXPECT_NEAR(square.box({0.5, 0.5, 1.0 + 1e-9}, identity, half).distance, 1e-9, 1e-15);
  EXPECT_NEAR(square.box({1.5, 0.5, 0}, identity, half).distance, 0.0, 1e-15) << "touching a face";
  EXPECT_LE(square.box({1.5, 0.5, 0}, identity, half).distance, 0.0);
  EXPECT_LE(square.box({0.5, 0.5, 1.0}, identity, half).distance, 0.0) << "resting on the top";
  EXPECT_NEAR(square.box({1.5 - 1e-9, 0.5, 0}, identity, {0.5, 0.6, 0.6}).distance, -1e-9, 1e-15);
  // The box contains the prism: the prism's edges are 1.5 deep in the box at least.
  EXPECT_NEAR(square.box({0.5, 0.5, 0}, identity, {2, 2, 2}).distance, -1.5, 1e-12);
  const Prism plate(rectangle(12, 6), 4.0);  // x in [-6, 6], y in [-3, 3], z in [-2, 2]
  // Inside: the box's vertical edges at (±1, ±1) are 2 deep at z = 0.
  const Prism::Distance inside = plate.box({0, 0, 0}, identity, {1, 1, 1});
  EXPECT_NEAR(inside.distance, -2.0, 1e-7);
  EXPECT_NEAR(std::abs(inside.witness.z()), 0.0, 1e-3);
  // A skewer through the plate, its edges 0.5 deep; a slab crossing the top by 0.25.
  EXPECT_NEAR(plate.box({0, 0, 0}, identity, {0.25, 0.25, 9}).distance, -2.0, 1e-7);
  EXPECT_NEAR(plate.box({0, 0, 2.75}, identity, {20, 20, 1}).distance, -0.25, 1e-12);
  EXPECT_NEAR(plate.box({0, 0, 3.75}, identity, {20, 20, 1}).distance, 0.75, 1e-12);
  // A thin plate slicing the square, z in [0.2, 0.3], its edges all outside: its axis
  // along z reaches 0.3 deep at the bottom face's middle.
  EXPECT_NEAR(square.box({0.5, 0.5, 0.25}, identity, {3, 3, 0.05}).distance, -0.3, 1e-7);
}

TEST(PrismBox, SpansTheNotchOfAUWithoutTouching) {
  const Prism prism(u_shape(), 4.0);
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(prism.box({3, 4, 0}, identity, {0.9, 1, 5}).distance, 0.1, 1e-12);
  EXPECT_NEAR(prism.box({3, 7, 0}, identity, {0.8, 4.9, 1}).distance, 0.1, 1e-12) << "stopped by the notch bottom";
  // Turned so that its corners point at the walls: corners at x = 3 ± 0.9.
  const Eigen::Matrix3d turned = Eigen::AngleAxisd(std::numbers::pi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(prism.box({3, 4, 0}, turned, {0.9 / std::sqrt(2.0), 0.9 / std::sqrt(2.0), 1}).distance, 0.1, 1e-12);
  EXPECT_LE(prism.box({3, 4, 0}, identity, {1.1, 1, 1}).distance, 0.0) << "wider than the notch";
}

// The meeting measure as documented: the deepest point of the box's edges and axes and of
// the prism's edges inside the other solid (here by dense sampling of those segments).
TEST(PrismBox, MeetingMeasureIsTheDeepestPointOfTheEdgesAndAxesOfEitherSolid) {
  const Contour contour = star(200);
  const double h = 5.0;
  const Prism prism(contour, 2 * h);
  std::mt19937_64 random(10);
  Around around(contour, h, 0.0);
  std::uniform_real_distribution<double> extent(1.0, 12.0);
  int meeting = 0;
  while (meeting < 60) {
    const Eigen::Vector3d centre = around(random), half(extent(random), extent(random), extent(random));
    const Eigen::Matrix3d rotation = random_rotation(random);
    const Prism::Distance d = prism.box(centre, rotation, half);
    if (d.distance > 0.0) continue;
    ++meeting;
    double expected = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k)
      for (int bit = 1; bit < 8; bit <<= 1) {
        if (k & bit) continue;
        const auto corner = [&](int c) {
          return Eigen::Vector3d(centre + rotation * half.cwiseProduct(Eigen::Vector3d(
                                                        c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1)));
        };
        expected = std::min(expected, std::min(0.0, brute_segment_minimum(contour, h, corner(k), corner(k | bit))));
      }
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d reach = half(axis) * rotation.col(axis);
      expected = std::min(expected, std::min(0.0, brute_segment_minimum(contour, h, centre - reach, centre + reach)));
    }
    const auto box_depth = [&](const Eigen::Vector3d& x) {  // minus the box's signed distance, inside only
      const Eigen::Vector3d q = (rotation.transpose() * (x - centre)).cwiseAbs() - half;
      return q.maxCoeff();
    };
    const int n = static_cast<int>(contour.size());
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(contour[i].x(), contour[i].y(), 0);
      const Eigen::Vector3d q(contour[(i + 1) % n].x(), contour[(i + 1) % n].y(), 0);
      const Eigen::Vector3d up(0, 0, h);
      using Ends = std::pair<Eigen::Vector3d, Eigen::Vector3d>;
      for (const auto& [s, e] : {Ends{p - up, p + up}, Ends{p + up, q + up}, Ends{p - up, q - up}}) {
        const auto along = [&](double t) { return box_depth(s + t * (e - s)); };
        expected = std::min(expected, std::min(0.0, sampled_minimum(along, (e - s).norm(), 200)));
      }
    }
    ASSERT_NEAR(d.distance, expected, 1e-6) << centre.transpose() << " / " << half.transpose();
  }
}

TEST(PrismBox, DirectionIsTheDerivativeOfTheDistanceInTheBoxTranslation) {
  const Contour contour = star(1000);
  const Prism prism(contour, 10.0);
  std::mt19937_64 random(12);
  Around around(contour, 5.0, 8.0);
  std::uniform_real_distribution<double> extent(0.5, 6.0);
  int separated = 0, meeting = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d centre = around(random), half(extent(random), extent(random), extent(random));
    const Eigen::Matrix3d rotation = random_rotation(random);
    const Prism::Distance d = prism.box(centre, rotation, half);
    const bool inside = d.distance <= 0.0;
    const double step = inside ? 1e-3 : 1e-6, tolerance = inside ? 2e-3 : 1e-5;
    const Eigen::Vector3d v = random_direction(random) * step;
    const double plus = prism.box(centre + v, rotation, half).distance;
    const double minus = prism.box(centre - v, rotation, half).distance;
    const double central = (plus - minus) / (2 * step), forward = (plus - d.distance) / step;
    if (std::abs(central - forward) > tolerance) continue;
    ASSERT_NEAR(central, d.slope * d.direction.dot(v) / step, tolerance) << centre.transpose();
    ASSERT_NEAR(d.direction.norm(), 1.0, 1e-12);
    ++(inside ? meeting : separated);
  }
  EXPECT_GT(separated, 800);
  EXPECT_GT(meeting, 300);
}

// --- agreement with FCL ----------------------------------------------------------------

struct FclCase {
  Contour contour;
  double h;
  int queries;
  double margin;  // of the query region around the solid
};

class PrismAgainstFcl : public ::testing::TestWithParam<int> {
 protected:
  static FclCase make(int which) {
    if (which == 0) return {star(1000), 5.0, 4000, 4.0};
    if (which == 1) return {u_shape(), 2.0, 1500, 1.5};
    return {comb(), 1.0, 1500, 1.5};
  }
};

// Separation distances to 1e-8 relative (FCL's GJK, libccd: ~1e-10 seen), the meeting
// boolean exactly away from contact (|distance| > 1e-6).
void expect_agreement(double ours, double fcl, bool fcl_meets, const std::string& what, int& separated, int& met) {
  if (std::abs(ours) > 1e-6) {
    ASSERT_EQ(ours <= 0.0, fcl_meets) << what << " ours " << ours << " fcl " << fcl;
  }
  if (ours > 1e-6 && !fcl_meets) {
    ASSERT_NEAR(ours, fcl, 1e-8 * (1.0 + ours)) << what;
    ++separated;
  }
  met += ours <= 0.0;
}

TEST_P(PrismAgainstFcl, PointsAsTinySpheres) {
  const FclCase c = make(GetParam());
  const Prism prism(c.contour, 2 * c.h);
  const FclSolid solid(c.contour, c.h, GetParam() == 0);
  const auto sphere = std::make_shared<fcl::Sphered>(kFclRadius);
  std::mt19937_64 random(20);
  Around around(c.contour, c.h, c.margin);
  int separated = 0, met = 0;
  for (int trial = 0; trial < c.queries; ++trial) {
    const Eigen::Vector3d x = around(random);
    const fcl::Transform3d pose{fcl::Translation3d(x)};
    const double ours = prism.point(x).distance;
    expect_agreement(ours, solid.distance(sphere, pose) + kFclRadius, solid.meets(sphere, pose, x),
                     "point " + std::to_string(trial), separated, met);
  }
  EXPECT_GT(separated, c.queries / 4);
  EXPECT_GT(met, c.queries / 10);
}

TEST_P(PrismAgainstFcl, SegmentsAsThinCapsules) {
  const FclCase c = make(GetParam());
  const Prism prism(c.contour, 2 * c.h);
  const FclSolid solid(c.contour, c.h, GetParam() == 0);
  std::mt19937_64 random(21);
  Around around(c.contour, c.h, c.margin);
  std::uniform_real_distribution<double> length(0.1, GetParam() == 0 ? 40.0 : 4.0);  // star: 36 to 108 across
  int separated = 0, met = 0;
  for (int trial = 0; trial < c.queries; ++trial) {
    const Eigen::Vector3d a = around(random), b = a + length(random) * random_direction(random);
    const auto capsule = std::make_shared<fcl::Capsuled>(kFclRadius, (b - a).norm());
    const fcl::Transform3d pose = segment_pose(a, b);
    const double ours = prism.segment(a, b).distance;
    expect_agreement(ours, solid.distance(capsule, pose) + kFclRadius, solid.meets(capsule, pose, a),
                     "segment " + std::to_string(trial), separated, met);
  }
  EXPECT_GT(separated, c.queries / 4);
  EXPECT_GT(met, c.queries / 10);
}

TEST_P(PrismAgainstFcl, OrientedBoxes) {
  const FclCase c = make(GetParam());
  const Prism prism(c.contour, 2 * c.h);
  const FclSolid solid(c.contour, c.h, GetParam() == 0);
  std::mt19937_64 random(22);
  Around around(c.contour, c.h, 1.5 * c.margin);
  std::uniform_real_distribution<double> extent(0.05, GetParam() == 0 ? 8.0 : 1.0);
  int separated = 0, met = 0;
  for (int trial = 0; trial < c.queries; ++trial) {
    const Eigen::Vector3d centre = around(random), half(extent(random), extent(random), extent(random));
    const Eigen::Matrix3d rotation = random_rotation(random);
    const auto box = std::make_shared<fcl::Boxd>(2 * half);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.linear() = rotation;
    pose.translation() = centre;
    const double ours = prism.box(centre, rotation, half).distance;
    expect_agreement(ours, solid.distance(box, pose), solid.meets(box, pose, centre), "box " + std::to_string(trial),
                     separated, met);
  }
  EXPECT_GT(separated, c.queries / 4);
  EXPECT_GT(met, c.queries / 10);
}

INSTANTIATE_TEST_SUITE_P(PrismShapes, PrismAgainstFcl, ::testing::Values(0, 1, 2), [](const auto& info) {
  return std::string(info.param == 0 ? "Star1000" : info.param == 1 ? "UShape" : "Comb");
});

// --- a large contour: the tree stays shallow, answers stay exact ------------------------

TEST(PrismLarge, AMillionVertexContourAgreesWithBruteForce) {
  const Contour contour = star(1000000);
  const Prism prism(contour, 10.0);
  std::mt19937_64 random(30);
  Around around(contour, 5.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x = around(random);
    const double expected = brute_signed_distance(contour, 5.0, x);
    ASSERT_NEAR(prism.point(x).distance, expected, 1e-9) << x.transpose();
  }
  // Across the whole star through its middle: the caps limit the depth to 5.
  EXPECT_NEAR(prism.segment({-70, 1, 0}, {70, 1, 0}).distance, -5.0, 1e-7);
  const Eigen::Vector3d a(60, -10, 8), b(70, 30, 9);  // outside, beyond the lobe at 60°
  EXPECT_NEAR(prism.segment(a, b).distance,
              sampled_minimum([&](double t) { return brute_signed_distance(contour, 5.0, a + t * (b - a)); }, 41.0, 60),
              1e-9);
}

}  // namespace
}  // namespace reachgrasp
