// ICR on 3-D surfaces (spatial_icr.hpp): the paper's guarantee in R^6 — every grasp that
// takes one contact from each region is force closure with ε >= ρ — checked against
// brute_force_epsilon_6d (wrench_oracle.hpp: supporting hyperplanes through six wrenches),
// which shares no code with the hull or the regions: exhaustively on a small mesh, by
// sampling on larger ones. Cones of 4 edges keep the oracle's C(16, 6) hyperplanes small.
#include <algorithm>
#include <iostream>
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/spatial_icr.hpp"
#include "reachgrasp/wrench.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp {
namespace {

constexpr FrictionModel kFriction{0.7, 4};

Eigen::Matrix<double, 6, Eigen::Dynamic> grasp_wrenches(const ContactSurface& surface, const Grasp& grasp, double rho,
                                                        const FrictionModel& friction = kFriction) {
  const auto m = static_cast<Eigen::Index>(friction.wrenches_per_contact(surface));
  Eigen::Matrix<double, 6, Eigen::Dynamic> w(6, m * static_cast<Eigen::Index>(grasp.size()));
  Eigen::MatrixXd one;
  for (std::size_t i = 0; i < grasp.size(); ++i) {
    primitive_wrenches(surface, grasp[i], friction, rho, one);
    w.middleCols(m * static_cast<Eigen::Index>(i), m) = one;
  }
  return w;
}

// Random FC seeds of `fingers` contacts, until `count` of them.
std::vector<Grasp> fc_seeds(const ContactSurface& surface, double rho, std::size_t fingers, int count,
                            std::mt19937_64& random, const FrictionModel& friction = kFriction) {
  std::uniform_int_distribution<std::size_t> contact(0, surface.size() - 1);
  std::vector<Grasp> seeds;
  for (int trial = 0; trial < 100000 && static_cast<int>(seeds.size()) < count; ++trial) {
    Grasp g;
    for (std::size_t i = 0; i < fingers; ++i) g.push_back(contact(random));
    if (testing::brute_force_epsilon_6d(grasp_wrenches(surface, g, rho, friction)) > 1e-3) seeds.push_back(g);
  }
  return seeds;
}

// The grasp of the region set whose members are picked by the digits of `index`.
Grasp grasp_at(const RegionSet& box, std::size_t index) {
  Grasp g;
  for (const ContactRegion& region : box.regions()) {
    g.push_back(region.at(index % region.size()));
    index /= region.size();
  }
  return g;
}

TEST(SpatialIcrOracle, MatchesQhullsEpsilon) {
  const ContactSurface surface = mesh_surface(sphere_mesh(1.0, 10, 6));
  std::mt19937_64 random(1);
  int checked = 0;
  for (const Grasp& g : fc_seeds(surface, 1.0, 4, 30, random)) {
    const auto w = grasp_wrenches(surface, g, 1.0);
    EXPECT_NEAR(testing::brute_force_epsilon_6d(w), hull_quality(ConvexHull(w)).epsilon, 1e-9) << g.to_string();
    ++checked;
  }
  EXPECT_EQ(checked, 30);
}

// Every grasp of each region set (ρ = 0.5 ε0) for 3-finger seeds on a 452-vertex sphere
// (4-finger sets are sampled below: their oracle costs 9 times as much).
TEST(SpatialIcr, EveryGraspOfTheRegionsOfASmallMeshIsForceClosureWithTheGuaranteedQuality) {
  const ContactSurface surface = mesh_surface(sphere_mesh(1.0, 30, 16));
  ASSERT_LE(surface.size(), 452u);
  std::mt19937_64 random(2);
  long grasps = 0;
  std::size_t grown = 0, every_set = 0;
  for (std::size_t fingers : {3u})
    for (const Grasp& seed : fc_seeds(surface, 1.0, fingers, 16, random)) {
      const IndependentContactRegions icrs =
          compute_spatial_independent_contact_regions(surface, kFriction, 1.0, seed, 0.5);
      ASSERT_EQ(icrs.status, FcStatus::force_closure) << icrs.message;
      ASSERT_NEAR(icrs.guaranteed_quality, 0.5 * icrs.seed_quality, 1e-15);
      for (std::size_t i = 0; i < seed.size(); ++i) {
        EXPECT_TRUE(icrs.box.region(i).contains(seed[i]));
        grown += icrs.box.region(i).size() > 1;
      }
      // Every grasp of a set of up to 20000, else 2000 drawn from it.
      const double count = icrs.box.grasp_count();
      const bool every = count <= 20000;
      every_set += every;
      std::uniform_int_distribution<std::size_t> draw(0, static_cast<std::size_t>(count) - 1);
      for (std::size_t index = 0; index < (every ? static_cast<std::size_t>(count) : 2000u); ++index, ++grasps) {
        const Grasp g = grasp_at(icrs.box, every ? index : draw(random));
        ASSERT_GE(testing::brute_force_epsilon_6d(grasp_wrenches(surface, g, 1.0)), icrs.guaranteed_quality - 1e-9)
            << "seed " << seed.to_string() << ", grasp " << g.to_string();
      }
    }
  EXPECT_GT(grasps, 500) << "the regions hold too few grasps to test the guarantee";
  EXPECT_GT(every_set, 8u) << "too few sets small enough to check whole";
  EXPECT_GT(grown, 20u) << "too few regions grew beyond their seed";
  std::cout << "[ spatial ICR ] " << grasps << " grasps of the regions checked, " << every_set
            << " of the 16 sets whole\n";
}

// Random grasps of the region sets on larger meshes: a sphere, a box and a cylinder.
TEST(SpatialIcr, SampledGraspsOfTheRegionsOfLargerMeshesAreForceClosureWithTheGuaranteedQuality) {
  std::mt19937_64 random(3);
  long grasps = 0;
  double members = 0.0, regions = 0.0;
  for (const TriangleMesh& mesh : {sphere_mesh(1.0, 30, 16), box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 8),
                                   cylinder_mesh(0.8, 2.0, 24, 8)}) {
    const ContactSurface surface = mesh_surface(mesh);
    const double rho = surface.points().colwise().norm().maxCoeff();
    for (const Grasp& seed : fc_seeds(surface, rho, 4, 6, random)) {
      const IndependentContactRegions icrs =
          compute_spatial_independent_contact_regions(surface, kFriction, rho, seed, 0.5);
      ASSERT_EQ(icrs.status, FcStatus::force_closure) << icrs.message;
      for (const ContactRegion& region : icrs.box.regions()) members += static_cast<double>(region.size()), ++regions;
      for (int sample = 0; sample < 40; ++sample, ++grasps) {
        Grasp g;
        for (const ContactRegion& region : icrs.box.regions())
          g.push_back(region.at(std::uniform_int_distribution<std::size_t>(0, region.size() - 1)(random)));
        ASSERT_GE(testing::brute_force_epsilon_6d(grasp_wrenches(surface, g, rho)), icrs.guaranteed_quality - 1e-9)
            << "seed " << seed.to_string() << ", grasp " << g.to_string();
      }
    }
  }
  EXPECT_EQ(grasps, 3 * 6 * 40);
  EXPECT_GT(members / regions, 3.0) << "the regions barely grew";
  std::cout << "[ spatial ICR ] " << grasps << " sampled grasps checked; regions of " << members / regions
            << " contacts on average\n";
}

// Soft fingers (torsion γ = 0.3, a quarter of ρ): a parallel gripper's two contacts.
// Point contacts of two fingers are never FC; soft ones are, on opposite faces, and every
// grasp of their regions keeps the guaranteed quality.
TEST(SpatialIcr, EveryGraspOfTheRegionsOfTwoSoftFingersIsForceClosureWithTheGuaranteedQuality) {
  const ContactSurface surface = mesh_surface(box_mesh(Eigen::Vector3d(2.0, 1.5, 1.0), 16));
  const double rho = surface.points().colwise().norm().maxCoeff();
  const FrictionModel soft{0.7, 4, 0.3};
  std::mt19937_64 random(4);
  EXPECT_TRUE(fc_seeds(surface, rho, 2, 1, random).empty()) << "two point contacts closed a box";
  long grasps = 0;
  std::size_t grown = 0;
  const std::vector<Grasp> seeds = fc_seeds(surface, rho, 2, 12, random, soft);
  ASSERT_EQ(seeds.size(), 12u);
  for (const Grasp& seed : seeds) {
    const IndependentContactRegions icrs = compute_spatial_independent_contact_regions(surface, soft, rho, seed, 0.5);
    ASSERT_EQ(icrs.status, FcStatus::force_closure) << icrs.message;
    for (std::size_t i = 0; i < seed.size(); ++i) grown += icrs.box.region(i).size() > 1;
    for (std::size_t index = 0; index < static_cast<std::size_t>(icrs.box.grasp_count()); ++index, ++grasps) {
      const Grasp g = grasp_at(icrs.box, index);
      ASSERT_GE(testing::brute_force_epsilon_6d(grasp_wrenches(surface, g, rho, soft)), icrs.guaranteed_quality - 1e-9)
          << "seed " << seed.to_string() << ", grasp " << g.to_string();
    }
  }
  EXPECT_GT(grown, 12u) << "too few regions grew beyond their seed";
  std::cout << "[ spatial ICR ] soft fingers: " << grasps << " grasps of 12 two-finger region sets checked\n";
}

TEST(SpatialIcr, RefusesContoursAndBadArgumentsAndReportsASeedThatIsNotForceClosure) {
  const ContactSurface surface = mesh_surface(sphere_mesh(1.0, 8, 6));
  EXPECT_THROW(compute_spatial_independent_contact_regions(surface, kFriction, 1.0, Grasp{0, 1, 2}, 0.0),
               std::invalid_argument);
  EXPECT_THROW(compute_spatial_independent_contact_regions(surface, kFriction, 1.0, Grasp{0, 1, 999}, 0.5),
               std::invalid_argument);
  const IndependentContactRegions same = compute_spatial_independent_contact_regions(surface, kFriction, 1.0, Grasp{5, 5, 5}, 0.5);
  EXPECT_NE(same.status, FcStatus::force_closure);
  EXPECT_NE(same.message.find("seed grasp"), std::string::npos) << same.message;
  EXPECT_EQ(same.box.finger_count(), 0u);
}

}  // namespace
}  // namespace reachgrasp
