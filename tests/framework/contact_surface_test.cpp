// Contact surfaces and the region growth over their neighbour graph (DESIGN §1.1, §1.4),
// on a contour and on surfaces that are not one.
#include "reachgrasp/contact_surface.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "reachgrasp/contour.hpp"
#include "reachgrasp/independent_contact_regions.hpp"

namespace reachgrasp {
namespace {

std::set<std::size_t> members_of(const ContactRegion& region) {
  std::set<std::size_t> members;
  for (std::size_t i = 0; i < region.size(); ++i) members.insert(region.at(i));
  return members;
}

// The paper's rectangle, 12 x 6, 200 points (k = 0..66 on the bottom face).
const Object& rectangle() {
  static const Object object = resample_polygon({{-6, -3}, {6, -3}, {6, 3}, {-6, 3}}, 200, "rectangle");
  return object;
}

// The same points and normals as a surface that is not a contour (its graph the ring).
ContactSurface rectangle_as_any_surface() {
  const ContactSurface& contour = rectangle().surface();
  std::vector<std::vector<std::uint32_t>> neighbours(contour.size());
  for (std::size_t k = 0; k < contour.size(); ++k)
    neighbours[k].assign(contour.neighbours(k).begin(), contour.neighbours(k).end());
  return ContactSurface(contour.points(), contour.normals(), neighbours);
}

TEST(ContactSurface, AContourIsItsPointsInThePlaneWithTheRingAndTheFrictionConesTangent) {
  const Object& object = rectangle();
  const ContactSurface& surface = object.surface();
  ASSERT_EQ(surface.size(), 200u);
  EXPECT_TRUE(surface.is_contour());
  for (std::size_t k = 0; k < surface.size(); ++k) {
    EXPECT_EQ(surface.point(k).head<2>(), object.point(k));
    EXPECT_EQ(surface.point(k).z(), 0.0);
    EXPECT_EQ(surface.normal(k).head<2>(), object.normal(k));
    // t = n rotated by -90°; the frame (t, n × t, n) is orthonormal.
    EXPECT_EQ(surface.tangent(k), Eigen::Vector3d(object.normal(k).y(), -object.normal(k).x(), 0));
    EXPECT_NEAR(surface.bitangent(k).dot(surface.tangent(k)), 0.0, 1e-15);
    EXPECT_NEAR(surface.bitangent(k).z(), -1.0, 1e-15);
    const std::vector<std::uint32_t> ring(surface.neighbours(k).begin(), surface.neighbours(k).end());
    EXPECT_EQ(ring, (std::vector<std::uint32_t>{static_cast<std::uint32_t>((k + 199) % 200),
                                                 static_cast<std::uint32_t>((k + 1) % 200)}));
  }
}

TEST(ContactSurface, AnySurfaceChecksItsGraphAndNormalsAndCompletesEachNormalToAFrame) {
  Eigen::Matrix3Xd points(3, 3), normals(3, 3);
  points << 0, 1, 0, 0, 0, 1, 0, 0, 0;
  normals << 0, 0, 0.6, 0, 1, 0, 1, 0, 0.8;
  const ContactSurface surface(points, normals, {{1, 2}, {0}, {0}});
  EXPECT_FALSE(surface.is_contour());
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(surface.tangent(k).norm(), 1.0, 1e-15);
    EXPECT_NEAR(surface.tangent(k).dot(surface.normal(k)), 0.0, 1e-15);
    EXPECT_NEAR(surface.bitangent(k).norm(), 1.0, 1e-15);
  }
  EXPECT_THROW(ContactSurface(points, normals, {{1}, {}, {}}), std::invalid_argument);        // 1 does not list 0
  EXPECT_THROW(ContactSurface(points, normals, {{0}, {}, {}}), std::invalid_argument);        // its own neighbour
  EXPECT_THROW(ContactSurface(points, normals, {{3}, {}, {}}), std::invalid_argument);        // out of range
  EXPECT_THROW(ContactSurface(points, normals, {{}, {}}), std::invalid_argument);             // a list missing
  EXPECT_THROW(ContactSurface(points, 2 * normals, {{}, {}, {}}), std::invalid_argument);     // not unit
}

TEST(GrowRegion, OnAContourItIsTheIntervalOfQualifyingContactsAroundTheSeed) {
  const ContactSurface& surface = rectangle().surface();
  // The bottom face's contacts with x < 2 qualify, and 190..199 on the left face.
  const auto qualifies = [&](std::size_t k) { return (k <= 66 && surface.point(k).x() < 2) || k >= 190; };
  const ContactRegion region = grow_region(surface, 30, qualifies);
  ASSERT_NE(region.interval(), nullptr);
  EXPECT_EQ(region.interval()->lo(), 190u);  // wrapped past 199
  EXPECT_EQ(region.interval()->hi(), 43u);   // x = -6 + 0.18 (44.5) = 2.01 at 44 fails
  EXPECT_EQ(std::vector<std::size_t>(region.representatives().begin(), region.representatives().end()),
            (std::vector<std::size_t>{190, 43}));
  // Everything qualifies: the whole contour, from the seed round.
  const ContactRegion whole = grow_region(surface, 7, [](std::size_t) { return true; });
  EXPECT_EQ(whole.size(), 200u);
  EXPECT_EQ(whole.interval()->lo(), 7u);
  // Nothing does: the seed alone, which belongs whatever is said of it.
  const ContactRegion seed = grow_region(surface, 7, [](std::size_t) { return false; });
  EXPECT_EQ(members_of(seed), (std::set<std::size_t>{7}));
}

TEST(GrowRegion, OnAnyOtherSurfaceItHasTheSameMembersAndItsExtremesAsRepresentatives) {
  const ContactSurface contour = rectangle().surface();
  const ContactSurface surface = rectangle_as_any_surface();
  const auto qualifies = [&](std::size_t k) { return k <= 66 && contour.point(k).x() < 2; };
  const ContactRegion ring = grow_region(contour, 30, qualifies);
  const ContactRegion any = grow_region(surface, 30, qualifies);
  EXPECT_EQ(any.interval(), nullptr);
  EXPECT_EQ(members_of(any), members_of(ring));
  EXPECT_EQ(any.at(0), 30u);  // breadth-first from the seed
  // Along the bottom face the one principal direction is x: its extremes are the ends.
  EXPECT_EQ(std::set<std::size_t>(any.representatives().begin(), any.representatives().end()),
            (std::set<std::size_t>{0, 43}));
}

TEST(GrowRegion, GrowsOnlyThroughQualifyingContactsOfAGrid) {
  // A 7 x 7 grid of points in the plane, 4-connected; the column x = 3 does not qualify
  // but for its top point, the only way across.
  const int side = 7;
  Eigen::Matrix3Xd points(3, side * side), normals(3, side * side);
  std::vector<std::vector<std::uint32_t>> neighbours(side * side);
  const auto index = [&](int x, int y) { return static_cast<std::uint32_t>(y * side + x); };
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      points.col(index(x, y)) << x, y, 0;
      normals.col(index(x, y)) << 0, 0, -1;
      if (x > 0) neighbours[index(x, y)].push_back(index(x - 1, y));
      if (x + 1 < side) neighbours[index(x, y)].push_back(index(x + 1, y));
      if (y > 0) neighbours[index(x, y)].push_back(index(x, y - 1));
      if (y + 1 < side) neighbours[index(x, y)].push_back(index(x, y + 1));
    }
  const ContactSurface grid(points, normals, neighbours);
  const auto left_of_the_wall = [&](std::size_t k) { return points(0, static_cast<Eigen::Index>(k)) < 3; };
  const ContactRegion left = grow_region(grid, index(0, 0), left_of_the_wall);
  EXPECT_EQ(left.size(), 3u * side);
  for (std::size_t i = 0; i < left.size(); ++i) EXPECT_LT(points(0, static_cast<Eigen::Index>(left.at(i))), 3);
  const auto with_a_door = [&](std::size_t k) { return left_of_the_wall(k) || points(0, k) > 3 || k == index(3, 6); };
  EXPECT_EQ(grow_region(grid, index(0, 0), with_a_door).size(), static_cast<std::size_t>(side * side - (side - 1)));
  // Representatives: the extremes along x and along y, each once (the seed is both
  // smallest x and smallest y).
  const std::vector<std::size_t> extremes(left.representatives().begin(), left.representatives().end());
  EXPECT_EQ(std::set<std::size_t>(extremes.begin(), extremes.end()).size(), extremes.size());
  const auto has = [&](int axis, double value) {
    return std::any_of(extremes.begin(), extremes.end(),
                       [&](std::size_t k) { return points(axis, static_cast<Eigen::Index>(k)) == value; });
  };
  EXPECT_TRUE(has(0, 0) && has(0, 2) && has(1, 0) && has(1, 6));
  for (const std::size_t k : extremes) EXPECT_TRUE(left.contains(k));
}

}  // namespace
}  // namespace reachgrasp
