// Conformance of every box sampler plugin: one suite, parameterised over plugin names.
// A new sampler joins by adding a row to kSamplers below.
#include <algorithm>
#include <cstddef>
#include <map>
#include <ostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "conformance.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/sampler.hpp"

namespace reachgrasp {
namespace {

struct SamplerCase {
  std::string name;
  bool uses_randomness;  // different seeds give different samples (else: identical for any seed)
  bool regular_grid;     // corners first, evenly spaced offsets along each finger
};

void PrintTo(const SamplerCase& c, std::ostream* os) { *os << c.name; }

const SamplerCase kSamplers[] = {
    {"grid", false, true},
    {"random", true, false},
    {"halton", true, false},
};

const std::size_t kSampleCounts[] = {1, 7, 20, 100};

// Sets a plugin's options as the experiment reader does (conformance.hpp); no problem.
void configure(Plugin& plugin, const std::map<std::string, std::string>& values) {
  const auto problem = configure_plugin_options(plugin, values);
  ASSERT_FALSE(problem) << problem->key << ": " << problem->message;
}

struct NamedBox {
  std::string name;
  RegionSet box;
};

std::string describe(const RegionSet& box) {
  std::string text;
  for (const ContactRegion& r : box.regions()) {
    text += text.empty() ? "" : " x ";
    if (const CircularInterval* interval = r.interval())
      text += std::to_string(interval->lo()) + ".." + std::to_string(interval->hi());
    else
      text += std::to_string(r.size()) + " contacts";
    text += "/" + std::to_string(r.surface_size());
  }
  return text;
}

std::vector<NamedBox> test_boxes() {
  using CI = CircularInterval;
  std::vector<NamedBox> boxes = {
      {"2 fingers, one grasp", RegionSet({CI(17, 1, 200), CI(0, 1, 200)})},
      {"2 fingers, length 1 and 2", RegionSet({CI(199, 1, 200), CI(5, 2, 200)})},
      {"2 fingers, small", RegionSet({CI(10, 3, 200), CI(120, 4, 200)})},
      {"2 fingers, large", RegionSet({CI(10, 50, 200), CI(100, 80, 200)})},
      {"2 fingers, wrapped", RegionSet({CI::from_bounds(195, 7, 200), CI::from_bounds(190, 3, 200)})},
      {"2 fingers, wrapped and length 1", RegionSet({CI::from_bounds(195, 7, 200), CI(0, 1, 200)})},
      {"2 fingers, whole contour", RegionSet({CI(150, 200, 200), CI(199, 200, 200)})},
      {"2 fingers, 10 x 10 (B = 100 exactly)", RegionSet({CI(95, 10, 100), CI(3, 10, 100)})},
      // At B = 100 the grid's even stride over its interior points once missed every
      // point of one grid value of finger 0 here (a gap along that finger).
      {"2 fingers, 69 x 3", RegionSet({CI(150, 69, 200), CI::from_bounds(199, 1, 200)})},
      {"4 fingers, one grasp", RegionSet({CI(1, 1, 50), CI(2, 1, 50), CI(3, 1, 50), CI(49, 1, 50)})},
      {"4 fingers, small", RegionSet({CI(0, 2, 50), CI(10, 3, 50), CI(20, 1, 50), CI(48, 2, 50)})},
      {"4 fingers, large", RegionSet({CI(0, 100, 1000), CI(300, 150, 1000), CI(600, 120, 1000), CI(900, 90, 1000)})},
      {"4 fingers, wrapped", RegionSet({CI::from_bounds(195, 7, 200), CI::from_bounds(198, 1, 200),
                                       CI::from_bounds(100, 120, 200), CI::from_bounds(199, 0, 200)})},
      {"3 fingers, 2 x 3 x 17 (just over B = 100)", RegionSet({CI(0, 2, 30), CI(28, 3, 30), CI(20, 17, 30)})},
      {"8 fingers, 2^20 points each (more than 2^64 grasps)",
       RegionSet(std::vector<ContactRegion>(8, CI((1u << 20) - 5, 1u << 20, 1u << 20)))},
      {"8 fingers, length 2", RegionSet(std::vector<ContactRegion>(8, CI(99, 2, 100)))},
      // Regions that are not intervals (a mesh's, later): members in any order.
      {"2 fingers, general regions", RegionSet({ContactRegion({5, 17, 3, 99, 42}, {5, 42}, 200),
                                                ContactRegion({8, 7}, {8, 7}, 200)})},
      {"3 fingers, general regions of 1, 6 and 40", RegionSet({ContactRegion({150}, {150}, 200),
                                                               ContactRegion({1, 9, 2, 8, 3, 7}, {1, 7}, 200),
                                                               CI(20, 40, 200)})},
  };
  // Boxes of 2 to 4 fingers with lengths from 1 to the whole contour, starting anywhere
  // (so many wrap).
  std::mt19937 random(7);
  for (int k = 0; k < 24; ++k) {
    const std::size_t fingers = 2 + k % 3;
    const std::size_t ring = std::vector<std::size_t>{10, 200, 1000}[k / 3 % 3];
    std::vector<ContactRegion> regions;
    for (std::size_t i = 0; i < fingers; ++i) {
      const std::size_t lo = std::uniform_int_distribution<std::size_t>(0, ring - 1)(random);
      const std::size_t max_length = std::vector<std::size_t>{1, 3, 12, ring}[(k + i) % 4];
      regions.emplace_back(
          CI(lo, std::uniform_int_distribution<std::size_t>(1, std::min(max_length, ring))(random), ring));
    }
    RegionSet box(std::move(regions));
    boxes.push_back({"generated " + describe(box), box});
  }
  return boxes;
}

// In the box, with every contact a valid boundary index (box.contains alone accepts an
// index past N-1 that is congruent to one inside).
bool inside(const RegionSet& box, const Grasp& grasp) {
  if (!box.contains(grasp)) return false;
  for (std::size_t i = 0; i < grasp.size(); ++i)
    if (grasp[i] >= box.region(i).surface_size()) return false;
  return true;
}

// Where `contact` lies in the region's order (at()).
std::size_t offset_in(const ContactRegion& region, std::size_t contact) {
  if (const CircularInterval* interval = region.interval())
    return (contact + interval->ring_size() - interval->lo()) % interval->ring_size();
  std::size_t offset = 0;
  while (offset < region.size() && region.at(offset) != contact) ++offset;
  return offset;
}

std::vector<Grasp> sorted(std::vector<Grasp> grasps) {
  std::sort(grasps.begin(), grasps.end());
  return grasps;
}

class SamplerConformance : public ::testing::TestWithParam<SamplerCase> {
 protected:
  PluginPtr<BoxSampler> make(std::size_t samples) const {
    PluginPtr<BoxSampler> sampler = loader_.load<BoxSampler>(GetParam().name);
    configure(*sampler, {{"samples", std::to_string(samples)}});
    EXPECT_EQ(sampler->samples(), samples);
    return sampler;
  }

  std::vector<Grasp> run(const BoxSampler& sampler, const RegionSet& box, std::uint64_t seed) const {
    RandomEngine random(seed);
    std::vector<Grasp> out;
    sampler.sample(box, random, out);
    return out;
  }

  static std::size_t expected_count(std::size_t samples, const RegionSet& box) {
    return static_cast<std::size_t>(std::min(static_cast<double>(samples), box.grasp_count()));
  }

  const PluginLoader loader_{{REACHGRASP_PLUGIN_DIR}};
  const std::vector<NamedBox> boxes_ = test_boxes();
};

TEST_P(SamplerConformance, LoadsUnderItsName) {
  const PluginPtr<BoxSampler> sampler = loader_.load<BoxSampler>(GetParam().name);
  EXPECT_EQ(sampler->name(), GetParam().name);
}

TEST_P(SamplerConformance, ReturnsMinOfBAndTheBoxSize) {
  for (const std::size_t b : kSampleCounts) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_)
      EXPECT_EQ(run(*sampler, box.box, 1).size(), expected_count(b, box.box)) << box.name << ", B = " << b;
  }
}

TEST_P(SamplerConformance, EverySampleIsInsideTheBox) {
  for (const std::size_t b : kSampleCounts) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_)
      for (const std::uint64_t seed : {1u, 2u, 3u})
        for (const Grasp& grasp : run(*sampler, box.box, seed)) {
          ASSERT_EQ(grasp.size(), box.box.finger_count()) << box.name;
          EXPECT_TRUE(inside(box.box, grasp)) << grasp.to_string() << " outside " << box.name << ", B = " << b;
        }
  }
}

// Distinct when the box holds at least B grasps; when it holds fewer, count + distinct +
// inside means every grasp of the box exactly once.
TEST_P(SamplerConformance, SamplesAreDistinctAndCoverASmallBox) {
  for (const std::size_t b : kSampleCounts) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_)
      for (const std::uint64_t seed : {1u, 2u}) {
        const std::vector<Grasp> out = run(*sampler, box.box, seed);
        const std::set<Grasp> unique(out.begin(), out.end());
        EXPECT_EQ(unique.size(), out.size()) << "repeats in " << box.name << ", B = " << b;
        if (box.box.grasp_count() <= static_cast<double>(b)) {
          EXPECT_EQ(unique.size(), static_cast<std::size_t>(box.box.grasp_count()))
              << "not all of the small box " << box.name << ", B = " << b;
        }
      }
  }
}

TEST_P(SamplerConformance, SameSeedGivesTheSameSamples) {
  for (const std::size_t b : kSampleCounts) {
    const auto sampler = make(b);
    const auto other = make(b);  // a second object: no state carried between calls either
    for (const NamedBox& box : boxes_)
      for (const std::uint64_t seed : {1u, 99u}) {
        const std::vector<Grasp> first = run(*sampler, box.box, seed);
        EXPECT_EQ(run(*sampler, box.box, seed), first) << box.name << ", B = " << b;
        EXPECT_EQ(run(*other, box.box, seed), first) << box.name << ", B = " << b;
      }
  }
}

// Randomised samplers: another seed gives another set of grasps (in a box of at least 2B
// grasps, for at least one of four other seeds). Deterministic ones: the same sequence
// for every seed.
TEST_P(SamplerConformance, AnotherSeedGivesOtherSamplesIffRandomised) {
  for (const std::size_t b : kSampleCounts) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_) {
      const std::vector<Grasp> first = run(*sampler, box.box, 1);
      if (!GetParam().uses_randomness) {
        for (const std::uint64_t seed : {2u, 3u, 12345u})
          EXPECT_EQ(run(*sampler, box.box, seed), first) << box.name << ", B = " << b << ", seed " << seed;
        continue;
      }
      if (box.box.grasp_count() < 2.0 * static_cast<double>(b)) continue;
      bool differs = false;
      for (const std::uint64_t seed : {2u, 3u, 4u, 5u}) differs |= sorted(run(*sampler, box.box, seed)) != sorted(first);
      EXPECT_TRUE(differs) << "seeds 1 to 5 give the same grasps in " << box.name << ", B = " << b;
    }
  }
}

TEST_P(SamplerConformance, SampleReplacesStaleOutput) {
  const auto sampler = make(7);
  const NamedBox& box = boxes_[4];  // wrapped, 13 x 14 grasps
  const Grasp stale({100, 100});    // outside the box
  for (const std::size_t stale_count : {1u, 3u, 50u}) {
    std::vector<Grasp> out(stale_count, stale);
    RandomEngine random(1);
    sampler->sample(box.box, random, out);
    EXPECT_EQ(out, run(*sampler, box.box, 1)) << stale_count << " stale grasps";
    EXPECT_EQ(std::count(out.begin(), out.end(), stale), 0);
  }
}

TEST_P(SamplerConformance, ZeroSamplesGivesNone) {
  const auto sampler = make(0);
  for (const NamedBox& box : boxes_) {
    std::vector<Grasp> out(5, Grasp({1, 2}));
    RandomEngine random(1);
    sampler->sample(box.box, random, out);
    EXPECT_TRUE(out.empty()) << box.name;
  }
}

// Regular grids: with B at least the number of distinct corners, every corner is sampled.
TEST_P(SamplerConformance, GridHitsEveryCornerWhenBCoversThem) {
  if (!GetParam().regular_grid) GTEST_SKIP() << "not a regular grid";
  std::vector<Grasp> corners;
  for (const std::size_t b : {1u, 2u, 4u, 7u, 16u, 20u, 100u, 256u}) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_) {
      box.box.representatives(corners);
      if (b < corners.size()) continue;
      const std::vector<Grasp> out = run(*sampler, box.box, 1);
      const std::set<Grasp> got(out.begin(), out.end());
      for (const Grasp& corner : corners)
        EXPECT_TRUE(got.count(corner)) << "corner " << corner.to_string() << " missing in " << box.name << ", B = " << b;
    }
  }
}

// Regular grids: along each finger the distinct offsets used include 0 and length-1 and
// are evenly spaced (consecutive gaps differ by at most 1). Checked with B at least the
// number of corners: below that, the grid is a subset of the corners.
TEST_P(SamplerConformance, GridOffsetsAreEvenlySpacedAlongEachFinger) {
  if (!GetParam().regular_grid) GTEST_SKIP() << "not a regular grid";
  std::vector<Grasp> corners;
  for (const std::size_t b : {2u, 4u, 7u, 16u, 20u, 50u, 100u, 256u, 1000u}) {
    const auto sampler = make(b);
    for (const NamedBox& box : boxes_) {
      box.box.representatives(corners);
      if (b < corners.size()) continue;
      const std::vector<Grasp> out = run(*sampler, box.box, 1);
      for (std::size_t i = 0; i < box.box.finger_count(); ++i) {
        const ContactRegion& region = box.box.region(i);
        std::set<std::size_t> offsets;
        for (const Grasp& grasp : out) offsets.insert(offset_in(region, grasp[i]));
        const std::string where = box.name + ", finger " + std::to_string(i) + ", B = " + std::to_string(b);
        ASSERT_FALSE(offsets.empty()) << where;
        EXPECT_EQ(*offsets.begin(), 0u) << where;
        EXPECT_EQ(*offsets.rbegin(), region.size() - 1) << where;
        std::vector<std::size_t> gaps;
        for (auto it = std::next(offsets.begin()); it != offsets.end(); ++it) gaps.push_back(*it - *std::prev(it));
        if (gaps.empty()) continue;
        const auto [smallest, largest] = std::minmax_element(gaps.begin(), gaps.end());
        EXPECT_LE(*largest - *smallest, 1u) << where << ": gaps from " << *smallest << " to " << *largest;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Samplers, SamplerConformance, ::testing::ValuesIn(kSamplers),
                         [](const ::testing::TestParamInfo<SamplerCase>& info) { return info.param.name; });

}  // namespace
}  // namespace reachgrasp
