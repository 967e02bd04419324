// The ICR guarantee (DESIGN §1.4), tested as a guarantee: for the paper's objects and
// many seeded FC starts, EVERY grasp of every computed box is FC with ε >= ρ, decided by
// a brute-force oracle that shares no code with the hull or the ICR computation.
#include "reachgrasp/independent_contact_regions.hpp"

#include <random>

#include <gtest/gtest.h>

#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/wrench.hpp"
#include "wrench_oracle.hpp"

namespace reachgrasp {
namespace {

struct GuaranteeCase {
  const char* name;
  ObjectSpec spec;
  double friction;
  double quality_ratio;
};

ObjectSpec rectangle() {
  ObjectSpec spec;
  spec.shape = "rectangle";
  spec.width = 12;
  spec.height = 6;
  return spec;
}

ObjectSpec trapezium() {
  ObjectSpec spec;
  spec.shape = "trapezium";
  spec.bottom = 10;
  spec.top = 4;
  spec.height = 8;
  return spec;
}

ObjectSpec ellipse() {
  ObjectSpec spec;
  spec.shape = "ellipse";
  spec.a = 6;
  spec.b = 3;
  return spec;
}

void PrintTo(const GuaranteeCase& c, std::ostream* os) { *os << c.name; }

class IcrGuarantee : public ::testing::TestWithParam<GuaranteeCase> {};

TEST_P(IcrGuarantee, EveryGraspOfEveryBoxIsForceClosureWithAtLeastRho) {
  const GuaranteeCase& c = GetParam();
  const Object object = make_object(c.spec);
  const WrenchModel wrenches(object, c.friction);
  std::mt19937_64 random(20261213);
  std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
  int boxes = 0;
  long grasps_checked = 0;
  std::size_t largest_box = 0;
  for (int draw = 0; boxes < 40 && draw < 20000; ++draw) {
    const Grasp seed{contact(random), contact(random)};
    if (seed[0] == seed[1]) continue;
    const double seed_epsilon = testing::brute_force_epsilon(wrenches.grasp_wrenches(seed));
    if (!(seed_epsilon > 1e-6)) continue;
    const IndependentContactRegions icrs = compute_independent_contact_regions(wrenches, seed, c.quality_ratio);
    ASSERT_EQ(icrs.status, FcStatus::force_closure) << seed.to_string();
    EXPECT_NEAR(icrs.seed_quality, seed_epsilon, 1e-9) << "hull ε disagrees with the oracle at " << seed.to_string();
    ASSERT_TRUE(icrs.box.contains(seed));
    ++boxes;
    const CircularInterval& r0 = *icrs.box.region(0).interval();
    const CircularInterval& r1 = *icrs.box.region(1).interval();
    largest_box = std::max<std::size_t>(largest_box, r0.length() * r1.length());
    for (std::size_t a = 0; a < r0.length(); ++a)
      for (std::size_t b = 0; b < r1.length(); ++b) {
        const Grasp g{r0.at(a), r1.at(b)};
        const double epsilon = testing::brute_force_epsilon(wrenches.grasp_wrenches(g));
        ++grasps_checked;
        ASSERT_GE(epsilon, icrs.guaranteed_quality - 1e-9)
            << "grasp " << g.to_string() << " in the box of seed " << seed.to_string() << " has ε = " << epsilon
            << " < ρ = " << icrs.guaranteed_quality;
        ASSERT_TRUE(testing::nguyen_two_finger_fc(object.point(g[0]), object.normal(g[0]), object.point(g[1]),
                                                  object.normal(g[1]), c.friction))
            << g.to_string();
      }
  }
  EXPECT_EQ(boxes, 40) << "too few FC seeds found";
  // The guarantee is only worth something if the boxes are not trivially small.
  EXPECT_GT(largest_box, 100u);
  RecordProperty("grasps_checked", static_cast<int>(grasps_checked));
}

INSTANTIATE_TEST_SUITE_P(
    PaperObjects, IcrGuarantee,
    ::testing::Values(GuaranteeCase{"rectangle_mu05_q05", rectangle(), 0.5, 0.5},
                      GuaranteeCase{"rectangle_mu03_q02", rectangle(), 0.3, 0.2},
                      GuaranteeCase{"trapezium_mu05_q05", trapezium(), 0.5, 0.5},
                      GuaranteeCase{"trapezium_mu05_q1", trapezium(), 0.5, 1.0},
                      GuaranteeCase{"ellipse_mu04_q05", ellipse(), 0.4, 0.5}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(IndependentContactRegions, FourFingerBoxesKeepTheGuaranteeOnSampledGrasps) {
  const Object object = make_object(rectangle());
  const WrenchModel wrenches(object, 0.3);
  std::mt19937_64 random(7);
  std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
  int boxes = 0;
  for (int draw = 0; boxes < 20 && draw < 100000; ++draw) {
    const Grasp seed{contact(random), contact(random), contact(random), contact(random)};
    if (!(testing::brute_force_epsilon(wrenches.grasp_wrenches(seed)) > 1e-3)) continue;
    const IndependentContactRegions icrs = compute_independent_contact_regions(wrenches, seed, 0.5);
    ASSERT_EQ(icrs.status, FcStatus::force_closure);
    ++boxes;
    std::vector<Grasp> corners;
    icrs.box.representatives(corners);
    for (int s = 0; s < 200; ++s) {
      Grasp g;
      for (std::size_t i = 0; i < 4; ++i)
        g.push_back(icrs.box.region(i).at(std::uniform_int_distribution<std::size_t>(0, icrs.box.region(i).size() - 1)(random)));
      corners.push_back(g);
    }
    for (const Grasp& g : corners)
      ASSERT_GE(testing::brute_force_epsilon(wrenches.grasp_wrenches(g)), icrs.guaranteed_quality - 1e-9)
          << g.to_string() << " in the box of " << seed.to_string();
  }
  EXPECT_EQ(boxes, 20);
}

TEST(IndependentContactRegions, SeedThatIsNotForceClosureGivesNoBox) {
  const Object object = make_object(rectangle());
  const WrenchModel wrenches(object, 0.5);
  // One point of the bottom face and one of the right face: full-dimensional, not FC.
  const IndependentContactRegions icrs = compute_independent_contact_regions(wrenches, Grasp{10, 80}, 0.5);
  EXPECT_EQ(icrs.status, FcStatus::not_force_closure);
  EXPECT_EQ(icrs.box.finger_count(), 0u);
}

TEST(IndependentContactRegions, TwoContactsOnOneFaceAreDegenerate) {
  const Object object = make_object(rectangle());
  const WrenchModel wrenches(object, 0.5);
  // Same normal, so every primitive wrench has the same f_y: a flat wrench set.
  EXPECT_EQ(compute_independent_contact_regions(wrenches, Grasp{10, 11}, 0.5).status, FcStatus::degenerate);
}

TEST(IndependentContactRegions, FrictionlessTwoFingerGraspIsDegenerate) {
  const Object object = make_object(rectangle());
  const WrenchModel wrenches(object, 0.0);
  const IndependentContactRegions icrs = compute_independent_contact_regions(wrenches, Grasp{33, 133}, 0.5);
  EXPECT_EQ(icrs.status, FcStatus::degenerate);
  EXPECT_FALSE(icrs.message.empty());
}

}  // namespace
}  // namespace reachgrasp
