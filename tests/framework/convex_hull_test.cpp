// Known answers of the hull wrapper and the FC evaluation (DESIGN §1.3).
#include "reachgrasp/convex_hull.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/wrench.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp {
namespace {

TEST(ConvexHull, OctahedronAroundTheOriginHasDepthOneOverRootThree) {
  Eigen::MatrixXd points(3, 6);
  points << 1, -1, 0, 0, 0, 0,  //
      0, 0, 1, -1, 0, 0,        //
      0, 0, 0, 0, 1, -1;
  const ConvexHull hull(points);
  ASSERT_TRUE(hull.full_dimensional());
  EXPECT_EQ(hull.facets().size(), 8u);
  EXPECT_EQ(hull.vertices().size(), 6u);
  EXPECT_NEAR(hull.origin_depth(), 1.0 / std::sqrt(3.0), 1e-12);
  for (const HullFacet& facet : hull.facets()) {
    EXPECT_NEAR(facet.normal.norm(), 1.0, 1e-12);
    for (Eigen::Index c = 0; c < points.cols(); ++c)
      EXPECT_LE(facet.normal.dot(points.col(c)) + facet.offset, 1e-12) << "outward normal, inside <= 0";
  }
}

TEST(ConvexHull, InteriorPointIsNotAVertexAndShiftedHullHasNegativeDepth) {
  Eigen::MatrixXd points(3, 5);
  points << 2, 3, 2, 2, 2.2,  //
      0, 0, 1, 0, 0.2,        //
      0, 0, 0, 1, 0.2;
  const ConvexHull hull(points);
  ASSERT_TRUE(hull.full_dimensional());
  EXPECT_EQ(hull.vertices(), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_NEAR(hull.origin_depth(), -2.0, 1e-12);  // the facet x = 2 is 2 beyond the origin
}

TEST(ConvexHull, FlatOrTooSmallSetsAreNotFullDimensionalAndSayWhy) {
  Eigen::MatrixXd flat(3, 5);
  flat << 1, 0, -1, 0, 0.5,  //
      0, 1, 0, -1, 0.5,      //
      0, 0, 0, 0, 0;
  const ConvexHull hull(flat);
  EXPECT_FALSE(hull.full_dimensional());
  EXPECT_NE(hull.message().find("flat"), std::string::npos) << hull.message();
  EXPECT_TRUE(hull.facets().empty());
  EXPECT_EQ(hull.origin_depth(), -std::numeric_limits<double>::infinity());

  EXPECT_FALSE(ConvexHull(Eigen::MatrixXd::Identity(3, 3)).full_dimensional());
  Eigen::MatrixXd nan = Eigen::MatrixXd::Identity(3, 4);
  nan(0, 3) = std::nan("");
  EXPECT_FALSE(ConvexHull(nan).full_dimensional());
}

TEST(GraspQuality, AgreesWithTheBruteForceOracleOnRandomRectangleGrasps) {
  ObjectSpec spec;
  spec.shape = "rectangle";
  const Object object = make_object(spec);
  const WrenchModel wrenches(object, 0.4);
  std::mt19937_64 random(3);
  std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
  int fc = 0;
  for (int i = 0; i < 2000; ++i) {
    const Grasp g{contact(random), contact(random), contact(random)};
    const GraspQuality quality = evaluate_grasp_quality(wrenches, g);
    const double oracle = testing::brute_force_epsilon(wrenches.grasp_wrenches(g));
    if (quality.status == FcStatus::degenerate) {
      EXPECT_EQ(oracle, -std::numeric_limits<double>::infinity()) << g.to_string();
      continue;
    }
    EXPECT_NEAR(quality.epsilon, oracle, 1e-9) << g.to_string();
    fc += quality.status == FcStatus::force_closure;
  }
  EXPECT_GT(fc, 100);  // the sample holds FC grasps as well as non-FC ones
  EXPECT_LT(fc, 1900);
}

TEST(WrenchModel, PrimitiveWrenchesAreTheFrictionConeEdgesWithScaledTorque) {
  ObjectSpec spec;
  spec.shape = "rectangle";
  const Object object = make_object(spec);
  const WrenchModel wrenches(object, 0.5);
  const std::size_t k = 33;  // bottom face, normal +y
  const auto& w = wrenches.primitive_wrenches(k);
  for (int e = 0; e < 2; ++e) {
    const Eigen::Vector2d f = w.col(e).head<2>();
    EXPECT_NEAR(f.norm(), 1.0, 1e-12);
    EXPECT_NEAR(std::acos(f.dot(object.normal(k))), std::atan(0.5), 1e-12);
    const Eigen::Vector2d& p = object.point(k);
    EXPECT_NEAR(w(2, e), (p.x() * f.y() - p.y() * f.x()) / object.torque_scale(), 1e-12);
  }
  EXPECT_GT(std::abs(w(0, 0) - w(0, 1)), 0.1);  // the two edges differ
  EXPECT_THROW(WrenchModel(object, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace reachgrasp
