#include "reachgrasp/grasp.hpp"

#include <algorithm>

#include <gtest/gtest.h>

namespace reachgrasp {
namespace {

TEST(CircularInterval, WrapsPastTheEndOfTheContour) {
  const CircularInterval interval = CircularInterval::from_bounds(198, 3, 200);
  EXPECT_EQ(interval.length(), 6u);
  EXPECT_EQ(interval.hi(), 3u);
  for (std::size_t k : {198u, 199u, 0u, 1u, 2u, 3u}) EXPECT_TRUE(interval.contains(k)) << k;
  for (std::size_t k : {197u, 4u, 100u}) EXPECT_FALSE(interval.contains(k)) << k;
  EXPECT_EQ(interval.at(2), 0u);
}

TEST(CircularInterval, WholeContourEndsJustBeforeItsStart) {
  const CircularInterval ring(5, 10, 10);
  EXPECT_EQ(ring.hi(), 4u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_TRUE(ring.contains(k));
}

TEST(CircularInterval, RejectsEmptyOrOversizedIntervals) {
  EXPECT_THROW(CircularInterval(0, 0, 10), std::invalid_argument);
  EXPECT_THROW(CircularInterval(0, 11, 10), std::invalid_argument);
  EXPECT_THROW(CircularInterval(10, 1, 10), std::invalid_argument);
}

TEST(RegionSet, TheRepresentativesOfContourRegionsAreTheDistinctCorners) {
  const RegionSet box({CircularInterval::from_bounds(10, 20, 100), CircularInterval::from_bounds(95, 4, 100)});
  std::vector<Grasp> corners;
  box.representatives(corners);
  ASSERT_EQ(corners.size(), 4u);
  EXPECT_EQ(corners[0], Grasp({10, 95}));
  EXPECT_EQ(corners[1], Grasp({20, 95}));
  EXPECT_EQ(corners[2], Grasp({10, 4}));
  EXPECT_EQ(corners[3], Grasp({20, 4}));
  for (const Grasp& g : corners) EXPECT_TRUE(box.contains(g));
  EXPECT_FALSE(box.contains(Grasp({21, 95})));
  EXPECT_FALSE(box.contains(Grasp({10, 94})));
  EXPECT_DOUBLE_EQ(box.grasp_count(), 11.0 * 10.0);
}

TEST(RegionSet, OnePointRegionsHaveOneCorner) {
  const RegionSet box({CircularInterval(7, 1, 50), CircularInterval(3, 5, 50), CircularInterval(9, 1, 50)});
  std::vector<Grasp> corners;
  box.representatives(corners);
  EXPECT_EQ(corners.size(), 2u);
}

TEST(ContactRegion, AGeneralRegionHoldsItsMembersInTheirOrderAndRefusesWhatIsNotASet) {
  const ContactRegion region({9, 2, 40, 7}, {40, 2}, 50);
  EXPECT_EQ(region.size(), 4u);
  EXPECT_EQ(region.interval(), nullptr);
  EXPECT_EQ(region.at(0), 9u);
  EXPECT_EQ(region.at(2), 40u);
  for (std::size_t k = 0; k < 50; ++k) EXPECT_EQ(region.contains(k), k == 9 || k == 2 || k == 40 || k == 7) << k;
  EXPECT_FALSE(region.contains(59));  // congruent to 9, past the surface
  EXPECT_THROW(ContactRegion({}, {}, 50), std::invalid_argument);
  EXPECT_THROW(ContactRegion({3, 3}, {3}, 50), std::invalid_argument);
  EXPECT_THROW(ContactRegion({3, 50}, {3}, 50), std::invalid_argument);
  EXPECT_THROW(ContactRegion({3, 4}, {5}, 50), std::invalid_argument);
  EXPECT_THROW(ContactRegion({3, 4}, {}, 50), std::invalid_argument);
}

TEST(RegionSet, TheRepresentativesOfGeneralRegionsAreEveryCombinationFingerZeroFastest) {
  const RegionSet set({ContactRegion({9, 2, 40, 7}, {40, 2}, 50), CircularInterval(45, 10, 50),
                       ContactRegion({11}, {11}, 50)});
  std::vector<Grasp> grasps;
  set.representatives(grasps);
  const std::vector<Grasp> expected = {Grasp({40, 45, 11}), Grasp({2, 45, 11}), Grasp({40, 4, 11}), Grasp({2, 4, 11})};
  EXPECT_EQ(grasps, expected);
  EXPECT_DOUBLE_EQ(set.grasp_count(), 40.0);
  EXPECT_TRUE(set.contains(Grasp({7, 0, 11})));
  EXPECT_FALSE(set.contains(Grasp({8, 0, 11})));
}

// Surface regions with representatives along two directions: the combinations along the
// first direction, then the new ones along the second (a region with one direction gives
// its own to both), never a mix of directions.
TEST(RegionSet, RepresentativesAlongTwoDirectionsAreTheCornersOfTheTwoSections) {
  // Region 0: 1, 2 along its first direction, 3, 4 along its second; region 1: 5, 6 along
  // its first, 7 along its second; region 2: one direction, 8 and 9.
  const RegionSet set({ContactRegion({1, 2, 3, 4, 10}, {1, 2, 3, 4}, 50, 2), ContactRegion({5, 6, 7}, {5, 6, 7}, 50, 2),
                       ContactRegion({8, 9}, {8, 9}, 50)});
  EXPECT_EQ(std::vector<std::size_t>(set.region(0).representatives(1).begin(), set.region(0).representatives(1).end()),
            (std::vector<std::size_t>{3, 4}));
  EXPECT_EQ(set.region(2).representatives(1).size(), 2u);
  std::vector<Grasp> grasps;
  set.representatives(grasps);
  const std::vector<Grasp> expected = {
      Grasp({1, 5, 8}), Grasp({2, 5, 8}), Grasp({1, 6, 8}), Grasp({2, 6, 8}),  // first direction
      Grasp({1, 5, 9}), Grasp({2, 5, 9}), Grasp({1, 6, 9}), Grasp({2, 6, 9}),
      Grasp({3, 7, 8}), Grasp({4, 7, 8}), Grasp({3, 7, 9}), Grasp({4, 7, 9})};  // second
  EXPECT_EQ(grasps, expected);
  // first_direction 0, or the whole list: one direction, the full product.
  const RegionSet one({ContactRegion({1, 2, 3}, {1, 2, 3}, 50, 0), ContactRegion({5, 6}, {5, 6}, 50, 2)});
  one.representatives(grasps);
  EXPECT_EQ(grasps.size(), 6u);
}

TEST(Grasp, PermutedGivesFingerIItsAssignedContact) {
  const Grasp g({4, 8, 15});
  EXPECT_EQ(g.permuted({2, 0, 1}), Grasp({15, 4, 8}));
  EXPECT_EQ(g.to_string(), "(4, 8, 15)");
  EXPECT_TRUE(Grasp({1, 2}) < Grasp({1, 3}));
  EXPECT_NE(GraspHash{}(Grasp({1, 2})), GraspHash{}(Grasp({2, 1})));
}

}  // namespace
}  // namespace reachgrasp
