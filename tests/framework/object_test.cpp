// Specification of reachgrasp::Object and make_object (DESIGN §1.1, object.hpp).

#include "reachgrasp/object_spec.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "reachgrasp/error.hpp"

namespace reachgrasp {
namespace {

using Eigen::Vector2d;
constexpr double pi = std::numbers::pi;

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const std::vector<Vector2d>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * twice;
}

// Area centroid of the closed polygon through v (the samples' dense polygon).
Vector2d centroid(const std::vector<Vector2d>& v) {
  double twice = 0.0;
  Vector2d moment = Vector2d::Zero();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vector2d& a = v[i];
    const Vector2d& b = v[(i + 1) % v.size()];
    twice += cross(a, b);
    moment += (a + b) * cross(a, b);
  }
  return moment / (3.0 * twice);
}

// Even-odd point-in-polygon test.
bool inside(const std::vector<Vector2d>& polygon, const Vector2d& q) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vector2d& a = polygon[i];
    const Vector2d& b = polygon[j];
    if ((a.y() > q.y()) != (b.y() > q.y()) &&
        q.x() < (b.x() - a.x()) * (q.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

double distance_to_boundary(const std::vector<Vector2d>& polygon, const Vector2d& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vector2d& a = polygon[i];
    const Vector2d d = polygon[(i + 1) % polygon.size()] - a;
    const double t = std::clamp((q - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * d - q).norm());
  }
  return best;
}

// Composite Simpson's rule, `steps` even.
double simpson(const std::function<double(double)>& f, double a, double b, int steps = 400) {
  const double h = (b - a) / steps;
  double sum = f(a) + f(b);
  for (int i = 1; i < steps; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// The message of the InputError make_object throws, or a test failure.
std::string error_of(const ObjectSpec& spec) {
  try {
    make_object(spec);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "make_object accepted shape " << spec.shape;
  return {};
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

void expect_unit_normals(const Object& object) {
  for (std::size_t k = 0; k < object.size(); ++k)
    EXPECT_NEAR(object.normal(k).norm(), 1.0, 1e-12) << "normal " << k;
}

// ---------------------------------------------------------------------------------
// Object itself.

TEST(ObjectTest, KeepsDataAndComputesTorqueScale) {
  const Object triangle({{1, 0}, {0, 2}, {-1, -1}}, {{-1, 0}, {0, -1}, {0.6, 0.8}}, "triangle");
  EXPECT_EQ(triangle.size(), 3u);
  EXPECT_EQ(triangle.point(1), Vector2d(0, 2));  // not centred
  EXPECT_EQ(triangle.normal(2), Vector2d(0.6, 0.8));
  EXPECT_DOUBLE_EQ(triangle.torque_scale(), 2.0);
  EXPECT_EQ(triangle.description(), "triangle");
  EXPECT_EQ(triangle.next(2), 0u);
  EXPECT_EQ(triangle.previous(0), 2u);
}

TEST(ObjectTest, NormalisesNearlyUnitNormals) {
  const Object object({{1, 0}, {0, 1}, {-1, 0}}, {{-(1 + 5e-7), 0}, {0, -1}, {1, 0}}, "t");
  EXPECT_DOUBLE_EQ(object.normal(0).norm(), 1.0);
}

TEST(ObjectTest, RejectsInvalidData) {
  const std::vector<Vector2d> three = {{1, 0}, {0, 1}, {-1, 0}};
  const std::vector<Vector2d> unit = {{-1, 0}, {0, -1}, {1, 0}};
  EXPECT_THROW(Object(three, {{-1, 0}, {0, -1}}, "sizes"), InputError);
  EXPECT_THROW(Object({{1, 0}, {0, 1}}, {{-1, 0}, {0, -1}}, "two"), InputError);
  EXPECT_THROW(Object(three, {{-1, 0}, {0, -1}, {2, 0}}, "long normal"), InputError);
  EXPECT_THROW(Object(three, {{-1, 0}, {0, -1}, {0, 0}}, "zero normal"), InputError);
  EXPECT_THROW(Object({{1, 0}, {0, NAN}, {-1, 0}}, unit, "nan"), InputError);
  EXPECT_THROW(Object({{0, 0}, {0, 0}, {0, 0}}, unit, "all at origin"), InputError);
}

// ---------------------------------------------------------------------------------
// Shapes.

ObjectSpec rectangle_spec(double width, double height, std::size_t points) {
  ObjectSpec spec;
  spec.shape = "rectangle";
  spec.width = width;
  spec.height = height;
  spec.points = points;
  return spec;
}

// Arc length from the bottom-left corner, counter-clockwise, of a point on the
// boundary of the centred w × h rectangle.
double rectangle_arc_length(const Vector2d& p, double w, double h) {
  const double x = 0.5 * w;
  const double y = 0.5 * h;
  if (std::abs(p.y() + y) < 1e-9) return p.x() + x;
  if (std::abs(p.x() - x) < 1e-9) return w + p.y() + y;
  if (std::abs(p.y() - y) < 1e-9) return w + h + x - p.x();
  return 2 * w + h + y - p.y();
}

TEST(ObjectShapeTest, Rectangle) {
  const Object object = make_object(rectangle_spec(12, 6, 200));
  ASSERT_EQ(object.size(), 200u);
  EXPECT_EQ(object.description(), "rectangle 12 x 6, 200 points");
  expect_unit_normals(object);
  const double spacing = 36.0 / 200;
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Vector2d& p = object.point(k);
    const Vector2d& n = object.normal(k);
    SCOPED_TRACE("sample " + std::to_string(k));
    // On the boundary, with the inward normal of its face.
    if (std::abs(p.x() - 6) < 1e-9) EXPECT_LT((n - Vector2d(-1, 0)).norm(), 1e-12);
    else if (std::abs(p.x() + 6) < 1e-9) EXPECT_LT((n - Vector2d(1, 0)).norm(), 1e-12);
    else if (std::abs(p.y() - 3) < 1e-9) EXPECT_LT((n - Vector2d(0, -1)).norm(), 1e-12);
    else if (std::abs(p.y() + 3) < 1e-9) EXPECT_LT((n - Vector2d(0, 1)).norm(), 1e-12);
    else ADD_FAILURE() << "off the boundary: " << p.transpose();
    EXPECT_LE(std::abs(p.x()), 6 + 1e-12);
    EXPECT_LE(std::abs(p.y()), 3 + 1e-12);
    // Arc-length resampling from the bottom-left corner: s_k = (k + 0.5) L / N.
    EXPECT_NEAR(rectangle_arc_length(p, 12, 6), (k + 0.5) * spacing, 1e-9);
  }
  EXPECT_GT(signed_area(object.points()), 0.0);  // counter-clockwise
  // The chords cut the four corners, which moves the samples' polygon centroid by
  // at most (cut area ~ spacing²) × (distance ~ 7) / (area 72) ≪ 1e-2.
  EXPECT_LT(centroid(object.points()).norm(), 1e-2);
  // No sample is a corner: the farthest one is within one spacing of the half diagonal.
  const double half_diagonal = std::hypot(6.0, 3.0);
  EXPECT_LE(object.torque_scale(), half_diagonal + 1e-12);
  EXPECT_GT(object.torque_scale(), half_diagonal - spacing);
}

TEST(ObjectShapeTest, SampleOnACornerTakesTheNormalOfTheEdgeStartingThere) {
  // Perimeter 8, 8 samples at s = 0.5, 1.5, ...: s = 2.5 and 6.5 are corners.
  const Object object = make_object(rectangle_spec(2.5, 1.5, 8));
  EXPECT_EQ(object.point(2), Vector2d(1.25, -0.75));  // bottom-right corner
  EXPECT_EQ(object.normal(2), Vector2d(-1, 0));        // of the right edge
  EXPECT_EQ(object.point(6), Vector2d(-1.25, 0.75));  // top-left corner
  EXPECT_EQ(object.normal(6), Vector2d(1, 0));         // of the left edge
  EXPECT_EQ(object.normal(1), Vector2d(0, 1));
  EXPECT_DOUBLE_EQ(object.torque_scale(), std::hypot(1.25, 0.75));
}

TEST(ObjectShapeTest, TrapeziumIsCentredOnItsAreaCentroid) {
  ObjectSpec spec;
  spec.shape = "trapezium";
  spec.bottom = 10;
  spec.top = 4;
  spec.height = 6;
  spec.points = 200;
  const Object object = make_object(spec);
  ASSERT_EQ(object.size(), 200u);
  expect_unit_normals(object);

  // Uncentred, the centroid is at y = h (b + 2t) / (3 (b + t)) above the bottom edge.
  const double above_bottom = 6.0 * (10 + 2 * 4) / (3.0 * (10 + 4));
  const double y_bottom = -above_bottom;
  const double y_top = 6.0 - above_bottom;
  const std::vector<Vector2d> trapezium = {{-5, y_bottom}, {5, y_bottom}, {2, y_top}, {-2, y_top}};
  int on_top = 0;
  int on_bottom = 0;
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Vector2d& p = object.point(k);
    const Vector2d& n = object.normal(k);
    SCOPED_TRACE("sample " + std::to_string(k));
    EXPECT_LT(distance_to_boundary(trapezium, p), 1e-9);
    EXPECT_TRUE(inside(trapezium, p + 1e-6 * n));
    EXPECT_FALSE(inside(trapezium, p - 1e-6 * n));
    if (std::abs(p.y() - y_top) < 1e-9) {
      ++on_top;
      EXPECT_LT((n - Vector2d(0, -1)).norm(), 1e-12);
    }
    if (std::abs(p.y() - y_bottom) < 1e-9) ++on_bottom;
  }
  // Uniform spacing L / N puts edge length × N / L samples on each parallel edge.
  const double perimeter = 14 + 2 * std::hypot(3.0, 6.0);
  EXPECT_NEAR(on_top, 4 * 200 / perimeter, 1.0);
  EXPECT_NEAR(on_bottom, 10 * 200 / perimeter, 1.0);
  // Starts at the bottom-left corner.
  EXPECT_LT((object.point(0) - Vector2d(-5 + 0.5 * perimeter / 200, y_bottom)).norm(), 1e-12);
  EXPECT_GT(signed_area(object.points()), 0.0);
  // The mean of the points (perimeter centroid) would be 0.23 off; the samples' polygon
  // only cuts the corners (see the rectangle).
  EXPECT_LT(centroid(object.points()).norm(), 1e-2);
}

TEST(ObjectShapeTest, Ellipse) {
  const double a = 6;
  const double b = 3;
  ObjectSpec spec;
  spec.shape = "ellipse";
  spec.a = a;
  spec.b = b;
  spec.points = 200;
  const Object object = make_object(spec);
  ASSERT_EQ(object.size(), 200u);
  expect_unit_normals(object);
  EXPECT_LT((object.point(0) - Vector2d(a, 0)).norm(), 1e-12);

  const auto speed = [&](double t) { return std::hypot(a * std::sin(t), b * std::cos(t)); };
  std::vector<double> arcs;
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Vector2d& p = object.point(k);
    SCOPED_TRACE("sample " + std::to_string(k));
    EXPECT_NEAR(std::pow(p.x() / a, 2) + std::pow(p.y() / b, 2), 1.0, 1e-9);
    const Vector2d inward = -Vector2d(p.x() / (a * a), p.y() / (b * b)).normalized();
    EXPECT_LT((object.normal(k) - inward).norm(), 1e-8);
    // Arc length to the next sample, integrated independently over the parameter.
    const Vector2d& q = object.point(object.next(k));
    const double t0 = std::atan2(p.y() / b, p.x() / a);
    double t1 = std::atan2(q.y() / b, q.x() / a);
    while (t1 <= t0) t1 += 2 * pi;
    arcs.push_back(simpson(speed, t0, t1));
  }
  // Ramanujan's second approximation, relative error ~1e-10 for a = 2b.
  const double h = std::pow((a - b) / (a + b), 2);
  const double perimeter = pi * (a + b) * (1 + 3 * h / (10 + std::sqrt(4 - 3 * h)));
  for (double arc : arcs) EXPECT_NEAR(arc / (perimeter / 200), 1.0, 1e-6);
  EXPECT_GT(signed_area(object.points()), 0.0);
  EXPECT_LT(centroid(object.points()).norm(), 1e-12);  // symmetric about both axes
}

// Jia's star r(φ) = s p / (1 + ε cos mφ), with its inward normal.
struct Star {
  double sp, eps, m;
  double r(double phi) const { return sp / (1 + eps * std::cos(m * phi)); }
  double dr(double phi) const {
    return sp * eps * m * std::sin(m * phi) / std::pow(1 + eps * std::cos(m * phi), 2);
  }
  Vector2d inward_normal(double phi) const {
    const Vector2d radial(std::cos(phi), std::sin(phi));
    const Vector2d tangent = dr(phi) * radial + r(phi) * Vector2d(-radial.y(), radial.x());
    return Vector2d(-tangent.y(), tangent.x()).normalized();
  }
  // Star-shaped about the polar origin.
  bool contains(const Vector2d& q) const { return q.norm() < r(std::atan2(q.y(), q.x())); }
};

// Checks the samples against the star whose polar origin is at `pole` in the object frame.
void expect_star(const Object& object, const Star& star, const Vector2d& pole) {
  expect_unit_normals(object);
  std::vector<double> arcs;
  const auto speed = [&](double phi) { return std::hypot(star.r(phi), star.dr(phi)); };
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Vector2d c = object.point(k) - pole;
    const Vector2d& n = object.normal(k);
    SCOPED_TRACE("sample " + std::to_string(k));
    const double phi = std::atan2(c.y(), c.x());
    EXPECT_NEAR(c.norm(), star.r(phi), 1e-9);
    EXPECT_LT((n - star.inward_normal(phi)).norm(), 1e-8);
    EXPECT_TRUE(star.contains(c + 1e-5 * n));
    EXPECT_FALSE(star.contains(c - 1e-5 * n));
    const Vector2d d = object.point(object.next(k)) - pole;
    double phi_next = std::atan2(d.y(), d.x());
    while (phi_next <= phi) phi_next += 2 * pi;
    arcs.push_back(simpson(speed, phi, phi_next, 2000));
  }
  const double mean = std::accumulate(arcs.begin(), arcs.end(), 0.0) / arcs.size();
  for (double arc : arcs) EXPECT_NEAR(arc / mean, 1.0, 1e-6);
  EXPECT_GT(signed_area(object.points()), 0.0);
}

TEST(ObjectShapeTest, ThreePointStarIsCentredOnItsPole) {
  ObjectSpec spec;
  spec.shape = "star";
  spec.points = 200;  // defaults: scale 1, p 3, eps 0.5, m 3
  const Object object = make_object(spec);
  ASSERT_EQ(object.size(), 200u);
  EXPECT_EQ(object.description(), "star scale 1, p 3, eps 0.5, m 3, 200 points");
  // Symmetric under 120° rotations, so the area centroid is the polar origin.
  expect_star(object, {3, 0.5, 3}, Vector2d::Zero());
  EXPECT_LT((object.point(0) - Vector2d(2, 0)).norm(), 1e-12);  // φ = 0: r = p / (1 + ε)
  EXPECT_NEAR(object.torque_scale(), 6.0, 1e-3);                 // the tips, r = p / (1 - ε)
}

TEST(ObjectShapeTest, OneLobeStarIsCentredOnItsAreaCentroid) {
  // m = 1 is an ellipse with a focus at the pole: r(0) = 2 s, r(π) = 6 s, so the area
  // centroid (its centre) is at (-2 s, 0) from the pole. The mean of arc-length samples
  // would agree by symmetry, but any error in the centroid shifts the polar fit.
  ObjectSpec spec;
  spec.shape = "star";
  spec.scale = 2;
  spec.m = 1;
  spec.points = 160;
  spec.given_keys = {"shape", "scale", "m", "points"};
  const Object object = make_object(spec);
  expect_star(object, {6, 0.5, 1}, Vector2d(4, 0));
}

// ---------------------------------------------------------------------------------
// Data files.

class ObjectFileTest : public testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("reachgrasp_object_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = directory_ / name;
    std::ofstream(path) << text;
    return path;
  }

  static ObjectSpec polygon(const std::filesystem::path& file, std::size_t points = 16) {
    ObjectSpec spec;
    spec.shape = "polygon";
    spec.file = file;
    spec.points = points;
    spec.given_keys = {"shape", "file", "points"};
    return spec;
  }

  static ObjectSpec point_file(const std::filesystem::path& file) {
    ObjectSpec spec;
    spec.shape = "point_file";
    spec.file = file;
    spec.given_keys = {"shape", "file"};
    return spec;
  }

  std::filesystem::path directory_;
};

void expect_same_object(const Object& a, const Object& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_LT((a.point(k) - b.point(k)).norm(), 1e-12) << k;
    EXPECT_LT((a.normal(k) - b.normal(k)).norm(), 1e-12) << k;
  }
}

TEST_F(ObjectFileTest, PolygonEitherOrientationGivesTheSameObject) {
  const auto ccw = write("ccw.txt", "0 0\n4 0\n4 4\n0 4\n");
  const auto cw = write("cw.txt", "0 0\n0 4\n4 4\n4 0\n");       // same first vertex
  const auto cw_other = write("cw2.txt", "0 4\n4 4\n4 0\n0 0\n");  // starts elsewhere
  const Object object = make_object(polygon(ccw));
  EXPECT_EQ(object.description(), "polygon " + ccw.string() + ", 16 points");
  expect_same_object(object, make_object(polygon(cw)));

  // Reversed keeping its first vertex (0, 4) first: the same samples, 4 indices on.
  const Object other = make_object(polygon(cw_other));
  ASSERT_EQ(other.size(), 16u);
  for (std::size_t k = 0; k < 16; ++k) {
    EXPECT_LT((other.point(k) - object.point((k + 12) % 16)).norm(), 1e-12) << k;
    EXPECT_LT((other.normal(k) - object.normal((k + 12) % 16)).norm(), 1e-12) << k;
  }
  // Centred: the square spans [-2, 2]²; sample 0 is half a spacing along edge (0,0)-(4,0).
  EXPECT_LT((object.point(0) - Vector2d(-1.5, -2)).norm(), 1e-12);
  EXPECT_EQ(object.normal(0), Vector2d(0, 1));
  EXPECT_GT(signed_area(object.points()), 0.0);
}

TEST_F(ObjectFileTest, PolygonCommentsBlankLinesAndClosingVertex) {
  const auto clean = write("clean.txt", "0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n");
  const auto messy = write("messy.txt",
                           "# an L shape\n\n  0 0   # origin\n2\t0\n+2 1e0\r\n\n1 1\n"
                           "   \n1 2\n0 2\n0 0\n# closed\n");
  const Object object = make_object(polygon(clean));
  expect_same_object(object, make_object(polygon(messy)));

  // The L of area 3 has its centroid at (5/6, 5/6); sampling starts at (0, 0).
  const Vector2d shift(5.0 / 6, 5.0 / 6);
  const std::vector<Vector2d> l_shape = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_LT((object.point(0) + shift - Vector2d(0.25, 0)).norm(), 1e-12);
  for (std::size_t k = 0; k < object.size(); ++k) {
    const Vector2d p = object.point(k) + shift;
    EXPECT_LT(distance_to_boundary(l_shape, p), 1e-12) << k;
    EXPECT_TRUE(inside(l_shape, p + 1e-6 * object.normal(k))) << k;
    EXPECT_FALSE(inside(l_shape, p - 1e-6 * object.normal(k))) << k;
  }
}

TEST_F(ObjectFileTest, PolygonErrors) {
  const auto expect_error = [&](const std::string& name, const std::string& text,
                                const std::vector<std::string>& parts) {
    const auto file = write(name, text);
    const std::string message = error_of(polygon(file));
    EXPECT_TRUE(contains(message, file.string())) << message;
    for (const std::string& part : parts) EXPECT_TRUE(contains(message, part)) << message;
  };
  EXPECT_TRUE(
      contains(error_of(polygon(directory_ / "missing.txt")), "missing.txt: no such file"));
  expect_error("empty.txt", "# nothing\n\n", {"no vertices"});
  // Beyond the range of squared distances: the key or line and the remedy, not a
  // "repeated vertex" (issue 11).
  expect_error("huge.txt", "0 0\n1e300 0\n1e300 1e300\n0 1e300\n", {"huge.txt:2:", "beyond 1e100", "rescale"});
  expect_error("tiny.txt", "0 0\n1e-300 0\n1e-300 1e-300\n0 1e-300\n", {"spans only", "less than 1e-100", "rescale"});
  expect_error("three.txt", "0 0\n1 0\n# c\n1 1 1\n", {"three.txt:4:", "\"1 1 1\""});
  expect_error("text.txt", "0 0\n1 x\n1 1\n", {"text.txt:2:", "\"1 x\""});
  expect_error("one.txt", "0 0\n1\n1 1\n", {"one.txt:2:"});
  expect_error("nan.txt", "0 0\n1 0\nnan 1\n", {"nan.txt:3:", "not a finite number"});
  expect_error("inf.txt", "0 0\n1 0\n1 -inf\n", {"inf.txt:3:", "not a finite number"});
  expect_error("two.txt", "0 0\n1 0\n", {"2 vertices", "at least 3"});
  expect_error("bowtie.txt", "0 0\n1 1\n1 0\n0 1\n",
               {"self-intersect", "line 1 to line 2", "line 3 to line 4"});
  expect_error("collinear.txt", "0 0\n1 0\n2 0\n", {"zero area"});
  expect_error("duplicate.txt", "0 0\n1 0\n1 0\n0 1\n", {"duplicate.txt:3:", "repeats", "line 2"});
  expect_error("spike.txt", "0 0\n2 0\n2 2\n2 1\n",
               {"self-intersect", "spike.txt:3:", "line 2 to line 3"});
  expect_error("touch.txt", "0 0\n4 0\n4 4\n2 0\n0 4\n", {"self-intersect"});
}

// The sweep's verdict against every pair of edges (the check was quadratic; issue 11 made
// it O(n log n)): random polygons on a 4 x 4 integer grid, where edges cross, touch at a
// vertex, run along each other and pass through vertices all the time. The oracle is
// exact integer arithmetic over all pairs of non-neighbouring edges, plus neighbours that
// double back; it shares no code with the framework.
TEST_F(ObjectFileTest, SelfIntersectionAgreesWithEveryPairOnRandomGridPolygons) {
  using Point = std::array<long, 2>;
  const auto orient = [](const Point& a, const Point& b, const Point& c) {
    const long v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    return (v > 0) - (v < 0);
  };
  const auto on = [](const Point& a, const Point& b, const Point& p) {
    return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
           p[1] <= std::max(a[1], b[1]);
  };
  const auto meet = [&](const Point& a, const Point& b, const Point& c, const Point& d) {
    const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (o1 * o2 < 0 && o3 * o4 < 0) return true;
    return (o1 == 0 && on(a, b, c)) || (o2 == 0 && on(a, b, d)) || (o3 == 0 && on(c, d, a)) ||
           (o4 == 0 && on(c, d, b));
  };
  std::mt19937 random(11);
  int simple = 0, crossing = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const std::size_t n = 3 + random() % 7;
    std::vector<Point> v(n);
    for (Point& p : v) p = {static_cast<long>(random() % 4), static_cast<long>(random() % 4)};
    bool usable = v.back() != v.front();  // a closing vertex equal to the first is dropped
    bool collinear = true;
    for (std::size_t k = 0; k < n; ++k) {
      usable &= v[k] != v[(k + 1) % n];
      collinear &= orient(v[0], v[1], v[k]) == 0;
    }
    if (!usable || collinear) continue;  // other errors than self-intersection
    bool intersects = false;
    for (std::size_t i = 0; i < n; ++i) {
      const Point &a = v[(i + n - 1) % n], &b = v[i], &c = v[(i + 1) % n];
      const long dot = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]);
      intersects |= orient(a, b, c) == 0 && dot < 0;  // doubles back
      for (std::size_t j = i + 2; j < n; ++j)
        if (!(i == 0 && j == n - 1)) intersects |= meet(v[i], v[i + 1], v[j], v[(j + 1) % n]);
    }
    std::string text;
    for (const Point& p : v) text += std::to_string(p[0]) + " " + std::to_string(p[1]) + "\n";
    std::string message;
    try {
      make_object(polygon(write("grid.txt", text)));
    } catch (const InputError& error) {
      message = error.what();
    }
    EXPECT_EQ(contains(message, "self-intersect"), intersects) << text << message;
    if (!intersects) EXPECT_EQ(message, "") << text;
    (intersects ? crossing : simple) += 1;
  }
  EXPECT_GT(simple, 100);  // both verdicts are well represented
  EXPECT_GT(crossing, 1000);
}

TEST_F(ObjectFileTest, AStopRequestEndsReadingWithInterrupted) {
  std::string text;
  for (int k = 0; k < 10000; ++k) text += std::to_string(std::cos(k * 2 * pi / 10000)) + " " + std::to_string(std::sin(k * 2 * pi / 10000)) + "\n";
  const ObjectSpec spec = polygon(write("circle.txt", text));
  EXPECT_NO_THROW(make_object(spec));
  const std::atomic<bool> interrupt{true};
  EXPECT_THROW(make_object(spec, StopToken(&interrupt, StopToken::Clock::time_point::max())), Interrupted);
}

// A regular 12-gon of radius 2 centred at (5, -3), with inward normals scaled by 3.
std::string twelve_gon(bool clockwise, int outward_line = 0, int zero_line = 0) {
  std::string text = "# x y nx ny\n";
  for (int line = 1; line <= 12; ++line) {
    const double phi = (clockwise ? -1 : 1) * 2 * pi * (line - 1) / 12;
    const Vector2d radial(std::cos(phi), std::sin(phi));
    const Vector2d p = Vector2d(5, -3) + 2 * radial;
    Vector2d n = -3 * radial;
    if (line == outward_line) n = -n;
    if (line == zero_line) n.setZero();
    text += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(n.x()) +
            " " + std::to_string(n.y()) + "\n";
  }
  return text;
}

TEST_F(ObjectFileTest, PointFileIsUsedAsGivenButCentred) {
  const auto file = write("gon.txt", twelve_gon(false));
  const Object object = make_object(point_file(file));
  ASSERT_EQ(object.size(), 12u);
  EXPECT_EQ(object.description(), "point_file " + file.string() + ", 12 points");
  for (std::size_t k = 0; k < 12; ++k) {
    const Vector2d radial(std::cos(2 * pi * k / 12), std::sin(2 * pi * k / 12));
    EXPECT_LT((object.point(k) - 2 * radial).norm(), 1e-5) << k;  // to_string: 6 decimals
    EXPECT_LT((object.normal(k) + radial).norm(), 1e-5) << k;
  }
  expect_unit_normals(object);
  EXPECT_LT(centroid(object.points()).norm(), 1e-12);
}

TEST_F(ObjectFileTest, ClockwisePointFileIsReversedWithItsNormals) {
  const Object object = make_object(point_file(write("cw.txt", twelve_gon(true))));
  ASSERT_EQ(object.size(), 12u);
  EXPECT_GT(signed_area(object.points()), 0.0);
  // Reversing the clockwise list (first point kept) gives the counter-clockwise one.
  const Object ccw = make_object(point_file(write("ccw.txt", twelve_gon(false))));
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_LT((object.point(k) - ccw.point(k)).norm(), 1e-5) << k;
    EXPECT_LT((object.normal(k) + object.point(k).normalized()).norm(), 1e-5) << k;
  }
}

TEST_F(ObjectFileTest, PointFileErrors) {
  const auto outward = write("out.txt", twelve_gon(false, 5));
  std::string message = error_of(point_file(outward));
  EXPECT_TRUE(contains(message, outward.string() + ":6:")) << message;  // comment is line 1
  EXPECT_TRUE(contains(message, "out of the object")) << message;

  const auto outward_cw = write("out_cw.txt", twelve_gon(true, 9));
  message = error_of(point_file(outward_cw));
  EXPECT_TRUE(contains(message, outward_cw.string() + ":10:")) << message;

  const auto zero = write("zero.txt", twelve_gon(false, 0, 3));
  message = error_of(point_file(zero));
  EXPECT_TRUE(contains(message, zero.string() + ":4:")) << message;
  EXPECT_TRUE(contains(message, "zero-length normal")) << message;

  ObjectSpec with_points = point_file(write("gon.txt", twelve_gon(false)));
  with_points.given_keys.insert("points");
  EXPECT_TRUE(contains(error_of(with_points), "points does not apply to shape point_file"));

  const auto two_numbers = write("two.txt", "0 0 0 1\n1 0 -1 0\n0 1\n");
  EXPECT_TRUE(contains(error_of(point_file(two_numbers)), two_numbers.string() + ":3:"));
  const auto bowtie = write("bowtie.txt", "0 0 0 1\n1 1 0 -1\n1 0 0 1\n0 1 0 -1\n");
  EXPECT_TRUE(contains(error_of(point_file(bowtie)), "self-intersect"));
  const auto collinear = write("line.txt", "0 0 0 1\n1 0 0 1\n2 0 0 1\n");
  EXPECT_TRUE(contains(error_of(point_file(collinear)), "zero area"));
}

// ---------------------------------------------------------------------------------
// Spec validation.

TEST(ObjectSpecTest, Errors) {
  ObjectSpec spec = rectangle_spec(12, 6, 200);
  spec.origin = "experiments/x.ini";

  ObjectSpec bad = spec;
  bad.shape = "blob";
  EXPECT_EQ(error_of(bad),
            "experiments/x.ini: [object] shape = blob: expected one of rectangle, trapezium, "
            "ellipse, star, polygon, point_file, sphere, box, cylinder, superquadric, mesh");

  bad = spec;
  bad.points = 3;
  EXPECT_EQ(error_of(bad),
            "experiments/x.ini: [object] points = 3: too few points: expected at least 8");

  bad = spec;
  bad.width = -1;
  EXPECT_EQ(error_of(bad),
            "experiments/x.ini: [object] width = -1: expected a finite length > 0");

  bad = spec;
  bad.width = 1e300;  // squared, it overflows: every normal had length 0
  EXPECT_EQ(error_of(bad), "experiments/x.ini: [object] width = 1e+300: expected a length within [1e-100, 1e100] "
                           "(rescale the object's units)");
  bad.width = 1e-300;
  EXPECT_TRUE(contains(error_of(bad), "[object] width = 1e-300: expected a length within [1e-100, 1e100]"));

  bad = spec;
  bad.height = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(contains(error_of(bad), "[object] height = nan"));

  bad = spec;
  bad.given_keys = {"shape", "width", "a"};
  EXPECT_EQ(error_of(bad), "experiments/x.ini: [object] a does not apply to shape rectangle");

  bad = spec;
  bad.shape = "trapezium";
  bad.top = 0;
  EXPECT_TRUE(contains(error_of(bad), "[object] top = 0: expected a finite length > 0"));

  bad = spec;
  bad.shape = "ellipse";
  bad.b = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(contains(error_of(bad), "[object] b = inf"));

  bad = spec;
  bad.shape = "star";
  bad.eps = 1;
  EXPECT_TRUE(contains(error_of(bad), "[object] eps = 1: expected 0 <= eps < 1"));
  bad.eps = 0.5;
  bad.m = 0;
  EXPECT_TRUE(contains(error_of(bad), "[object] m = 0"));

  bad = spec;
  bad.shape = "polygon";
  EXPECT_TRUE(contains(error_of(bad), "[object] file is required for shape polygon"));
  bad.shape = "point_file";
  EXPECT_TRUE(contains(error_of(bad), "[object] file is required for shape point_file"));
}

TEST(ObjectSpecTest, GivenKeysThatApplyAreAccepted) {
  ObjectSpec spec = rectangle_spec(2, 1, 8);
  spec.given_keys = {"shape", "points", "width", "height"};
  EXPECT_EQ(make_object(spec).size(), 8u);
  spec.shape = "ellipse";
  spec.given_keys = {"shape", "points", "a", "b"};
  EXPECT_EQ(make_object(spec).size(), 8u);
}

}  // namespace
}  // namespace reachgrasp
