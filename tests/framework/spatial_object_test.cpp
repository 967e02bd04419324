// 3-D objects from the [object] section (object_spec.hpp's make_spatial_object) and their
// grasp problem (spatial_problem.hpp): the primitives close, centred, with the contacts
// asked for; a mesh file's unit and scale; subdivision keeps the solid; bad values are
// named; SpatialProblem's wrenches, ε and ICRS are those of the pieces it is made of,
// and ε agrees with a brute-force oracle.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <unistd.h>

#include "reachgrasp/error.hpp"
#include "reachgrasp/fcl_convex.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/spatial_icr.hpp"
#include "reachgrasp/spatial_problem.hpp"
#include "mesh_volume.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

using testing::enclosed_volume;

ObjectSpec spec_of(const std::string& shape, std::size_t points, std::set<std::string> keys = {}) {
  ObjectSpec spec;
  spec.shape = shape;
  spec.points = points;
  keys.insert({"shape", "points"});
  spec.given_keys = std::move(keys);
  spec.origin = "x.ini";
  return spec;
}

std::string error_of(const ObjectSpec& spec) {
  try {
    make_spatial_object(spec);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "make_spatial_object accepted " << spec.shape;
  return {};
}

// A 30 mm ball, a 60 x 40 x 30 box and a cylinder of radius 25, length 80.
struct Primitives {
  ObjectSpec sphere = spec_of("sphere", 1000, {"radius"});
  ObjectSpec box = spec_of("box", 1000, {"width", "height", "depth"});
  ObjectSpec cylinder = spec_of("cylinder", 1500, {"radius", "length"});
  Primitives() {
    sphere.radius = 30;
    box.width = 60, box.height = 40, box.depth = 30;
    cylinder.radius = 25, cylinder.length = 80;
  }
};

TEST(SpatialObject, PrimitivesAreClosedCentredSolidsWithTheContactsAskedFor) {
  constexpr double kPi = std::numbers::pi;
  struct Case {
    ObjectSpec spec;
    double volume, tolerance;
  };
  const auto [sphere, box, cylinder] = Primitives();
  ObjectSpec egg = spec_of("superquadric", 500, {"a", "b", "c"});
  egg.a = 10, egg.b = 20, egg.c = 30;
  for (const Case& c : {Case{sphere, 4.0 / 3.0 * kPi * 27000, 0.01}, Case{box, 72000, 1e-12},
                        Case{cylinder, kPi * 625 * 80, 0.01}, Case{egg, 4.0 / 3.0 * kPi * 6000, 0.02}}) {
    const SpatialObject object = make_spatial_object(c.spec);
    SCOPED_TRACE(object.description);
    EXPECT_EQ(mesh_problem(object.mesh), std::nullopt);
    EXPECT_GE(static_cast<std::size_t>(object.mesh.vertices.cols()), c.spec.points);
    EXPECT_LT(static_cast<std::size_t>(object.mesh.vertices.cols()), 2 * c.spec.points);
    EXPECT_NEAR(enclosed_volume(object.mesh), c.volume, c.tolerance * c.volume);
    EXPECT_LT(centre_of_mass(object.mesh).norm(), 1e-9);
    EXPECT_NE(object.description.find(std::to_string(object.mesh.vertices.cols()) + " points"), std::string::npos);
  }
}

// A primitive's closed-form solid (the sphere's ball, the box's, the cylinder's prism of
// its rims) is the convex hull of its own mesh, asked of FCL (FclSolid), which shares no
// code with them: the same signed distance of points in and out, within the mesh's
// chordal error for the ball, and the same distance of separated segments.
TEST(SpatialObject, PrimitiveSolidsAnswerAsTheHullOfTheirMesh) {
  const auto [sphere, box, cylinder] = Primitives();
  std::mt19937 random(5);
  std::uniform_real_distribution<double> coordinate(-60.0, 60.0), offset(-10.0, 10.0);
  for (const auto& [spec, tolerance] : {std::pair{sphere, 0.5}, {box, 1e-6}, {cylinder, 1e-6}}) {
    const SpatialObject object = make_spatial_object(spec);
    SCOPED_TRACE(object.description);
    ASSERT_NE(object.solid, nullptr);
    const FclSolid hull(object.mesh.vertices);
    for (int trial = 0; trial < 300; ++trial) {
      const Vector3d x(coordinate(random), coordinate(random), coordinate(random));
      EXPECT_NEAR(object.solid->point(x).distance, hull.point(x).distance, tolerance) << x.transpose();
      const Vector3d y = x + Vector3d(offset(random), offset(random), offset(random));
      const Solid::Distance fcl = hull.segment(x, y);
      if (fcl.distance > 1.0) EXPECT_NEAR(object.solid->segment(x, y).distance, fcl.distance, tolerance);
    }
  }
}

TEST(SpatialObject, CentreOfMassOfAnOffsetSolidIsItsCentre) {
  TriangleMesh box = box_mesh(Vector3d(2, 3, 4), 3);
  box.vertices.colwise() += Vector3d(5, -7, 11);
  EXPECT_LT((centre_of_mass(box) - Vector3d(5, -7, 11)).norm(), 1e-12);
}

TEST(SpatialObject, SubdivisionKeepsTheSolidAndReachesTheCount) {
  const TriangleMesh coarse = box_mesh(Vector3d(2, 3, 4), 1);  // 8 vertices
  const TriangleMesh fine = subdivide_mesh(coarse, 100);
  EXPECT_EQ(mesh_problem(fine), std::nullopt);
  EXPECT_GE(fine.vertices.cols(), 100);
  EXPECT_NEAR(enclosed_volume(fine), 24.0, 1e-12);
  // Every new vertex lies on the box's surface: one coordinate at its half extent.
  for (Eigen::Index k = 0; k < fine.vertices.cols(); ++k) {
    const Vector3d outside = fine.vertices.col(k).cwiseAbs().cwiseQuotient(Vector3d(1, 1.5, 2));
    EXPECT_NEAR(outside.maxCoeff(), 1.0, 1e-12) << k;
  }
  EXPECT_EQ(subdivide_mesh(coarse, 8).vertices.cols(), 8);  // as many already: unchanged
}

class SpatialObjectFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("reachgrasp_spatial_object_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path obj(const TriangleMesh& mesh, const std::string& name) {
    std::ofstream out(dir / name);
    for (Eigen::Index v = 0; v < mesh.vertices.cols(); ++v)
      out << "v " << mesh.vertices(0, v) << " " << mesh.vertices(1, v) << " " << mesh.vertices(2, v) << "\n";
    for (const auto& f : mesh.faces) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    return dir / name;
  }
  ObjectSpec mesh_spec(const fs::path& file, std::set<std::string> keys = {}) {
    ObjectSpec spec = spec_of("mesh", 200, std::move(keys));
    spec.given_keys.erase("points");
    spec.file = file;
    return spec;
  }
};

TEST_F(SpatialObjectFile, IsReadInItsUnitScaledCentredAndSubdividedOnRequest) {
  TriangleMesh box = box_mesh(Vector3d(2, 3, 4), 1);
  box.vertices.colwise() += Vector3d(1, 1, 1);  // off centre in the file
  ObjectSpec spec = mesh_spec(obj(box, "box.obj"), {"unit", "scale"});
  spec.unit = "cm";
  spec.scale = 2;
  const SpatialObject object = make_spatial_object(spec);
  EXPECT_EQ(object.mesh.vertices.cols(), 8);  // no points key: as read
  EXPECT_NEAR(enclosed_volume(object.mesh), 24.0 * 20 * 20 * 20, 1e-6);
  EXPECT_LT(centre_of_mass(object.mesh).norm(), 1e-9);
  spec.given_keys.insert("points");
  spec.points = 50;
  EXPECT_GE(make_spatial_object(spec).mesh.vertices.cols(), 50);
}

TEST_F(SpatialObjectFile, BadValuesAndBadMeshesAreNamed) {
  ObjectSpec sphere = spec_of("sphere", 200, {"radius"});
  sphere.radius = -1;
  EXPECT_EQ(error_of(sphere), "x.ini: [object] radius = -1: expected a finite length > 0");
  ObjectSpec egg = spec_of("superquadric", 200, {"e1"});
  egg.e1 = 3;
  EXPECT_EQ(error_of(egg), "x.ini: [object] e1 = 3: expected an exponent in (0, 2]");
  EXPECT_EQ(error_of(spec_of("sphere", 200, {"thickness"})), "x.ini: [object] thickness does not apply to shape sphere");
  EXPECT_EQ(error_of(spec_of("mesh", 200)), "x.ini: [object] file is required for shape mesh");
  ObjectSpec furlong = mesh_spec(obj(box_mesh(Vector3d(1, 1, 1), 1), "box.obj"), {"unit"});
  furlong.unit = "furlong";
  EXPECT_EQ(error_of(furlong), "x.ini: [object] unit = furlong: expected one of m, cm, mm, in");
  EXPECT_EQ(error_of(spec_of("box", 200000)),
            "x.ini: [object] points = 200000: too many points for a 3-D object: expected at most 100000");

  TriangleMesh open = box_mesh(Vector3d(1, 1, 1), 1);
  open.faces.pop_back();
  const fs::path file = obj(open, "open.obj");
  const std::string message = error_of(mesh_spec(file));
  EXPECT_EQ(message.rfind("x.ini: [object] file: " + file.string() + ": the mesh bounds no solid: open", 0), 0u) << message;
  const std::string missing = error_of(mesh_spec(dir / "missing.obj"));
  EXPECT_NE(missing.find((dir / "missing.obj").string()), std::string::npos) << missing;
}

TEST(SpatialProblem, IsThePiecesItIsMadeOfAndItsEpsilonTheOracles) {
  TriangleMesh mesh = sphere_mesh(30.0, 24, 12);
  const FrictionModel friction{0.4, 6};
  const SpatialProblem problem(mesh, friction, "sphere");
  EXPECT_EQ(problem.dimension(), 6u);
  EXPECT_EQ(problem.wrenches_per_contact(), 6u);
  EXPECT_EQ(problem.planar(), nullptr);
  // Its solid is the mesh's hull: the centre deep inside, a point beyond the radius out.
  ASSERT_NE(problem.solid(), nullptr);
  EXPECT_LT(problem.solid()->point(Vector3d::Zero()).distance, -29.0);
  EXPECT_NEAR(problem.solid()->point(Vector3d(45, 0, 0)).distance, 15.0, 1e-6);
  EXPECT_EQ(problem.description(), "sphere");
  ASSERT_NE(problem.mesh(), nullptr);
  EXPECT_DOUBLE_EQ(problem.torque_scale(), problem.surface().points().colwise().norm().maxCoeff());

  std::mt19937_64 random(3);
  std::uniform_int_distribution<std::size_t> contact(0, problem.size() - 1);
  int fc = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Grasp grasp{contact(random), contact(random), contact(random)};
    Eigen::MatrixXd w, one;
    problem.grasp_wrenches(grasp, w);
    ASSERT_EQ(w.cols(), 18);
    for (std::size_t i = 0; i < 3; ++i) {
      primitive_wrenches(problem.surface(), grasp[i], friction, problem.torque_scale(), one);
      EXPECT_EQ(w.middleCols(6 * static_cast<Eigen::Index>(i), 6), one);
    }
    const GraspQuality quality = problem.quality(grasp);
    const double oracle = testing::brute_force_epsilon_6d(w);
    if (std::isfinite(oracle) && std::abs(oracle) > 1e-9) {
      EXPECT_EQ(quality.status == FcStatus::force_closure, oracle > 0) << grasp.to_string();
      EXPECT_NEAR(quality.epsilon, oracle, 1e-9) << grasp.to_string();
    }
    if (quality.status != FcStatus::force_closure) continue;
    ++fc;
    const IndependentContactRegions mine = problem.regions(grasp, 0.5);
    const IndependentContactRegions direct = compute_spatial_independent_contact_regions(
        problem.surface(), friction, problem.torque_scale(), grasp, 0.5);
    EXPECT_EQ(mine.box.regions(), direct.box.regions());
  }
  EXPECT_GT(fc, 3);
  EXPECT_THROW(SpatialProblem(mesh, FrictionModel{0.4, 2}, "two edges"), std::invalid_argument);
  // A box with the middle of its top pushed down to its centre is not convex: its solid
  // is its hull, and its description says so.
  TriangleMesh dented = box_mesh(Vector3d(2, 2, 2), 2);
  for (Eigen::Index k = 0; k < dented.vertices.cols(); ++k)
    if (dented.vertices.col(k).isApprox(Vector3d(0, 0, 1))) dented.vertices(2, k) = 0.0;
  EXPECT_NE(SpatialProblem(dented, friction, "dented").description().find("not convex"), std::string::npos);
  EXPECT_EQ(SpatialProblem(box_mesh(Vector3d(2, 2, 2), 2), friction, "box").description(), "box");
  mesh.faces.pop_back();
  EXPECT_THROW(SpatialProblem(mesh, friction, "open"), std::invalid_argument);
}

}  // namespace
}  // namespace reachgrasp
