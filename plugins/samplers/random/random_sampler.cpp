// B grasps drawn uniformly at random from the box, without repeats.
//
// Contract:
// - Randomness comes only from the RandomEngine passed in (std::uniform_int_distribution
//   on it): the same engine state gives the same grasps in the same order.
// - A box of at most B grasps gives each of its grasps once, in linear order (finger 0
//   varying fastest), whatever the engine.
// - Otherwise B distinct grasps, every B-subset of the box equally likely: Floyd's
//   algorithm over the box's linear index space (offset of finger 0 varying fastest)
//   when the box size fits in 64 bits; beyond that (more than 2^64 grasps) uniform
//   draws per finger with repeats rejected, which are then rare.
// - Offsets are walked with ContactRegion::at (a contour region wraps past N-1).
#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <unordered_set>

#include "reachgrasp/plugin_export.hpp"
#include "reachgrasp/sampler.hpp"

namespace {

using reachgrasp::Grasp;
using reachgrasp::RegionSet;

// The number of grasps of the box, or nothing when it does not fit in 64 bits.
std::optional<std::uint64_t> exact_size(const RegionSet& box) {
  std::uint64_t size = 1;
  for (const auto& region : box.regions()) {
    if (size > std::numeric_limits<std::uint64_t>::max() / region.size()) return std::nullopt;
    size *= region.size();
  }
  return size;
}

// The grasp of linear index `index` (mixed radix over the region lengths, finger 0 fastest).
Grasp grasp_at(const RegionSet& box, std::uint64_t index) {
  Grasp grasp;
  for (const auto& region : box.regions()) {
    grasp.push_back(region.at(static_cast<std::size_t>(index % region.size())));
    index /= region.size();
  }
  return grasp;
}

class RandomSampler final : public reachgrasp::BoxSampler {
 protected:
  void do_sample(const RegionSet& box, reachgrasp::RandomEngine& random, std::vector<Grasp>& out) const override {
    const std::uint64_t wanted = samples();
    const std::optional<std::uint64_t> size = exact_size(box);
    if (size && *size <= wanted) {
      for (std::uint64_t index = 0; index < *size; ++index) out.push_back(grasp_at(box, index));
      return;
    }
    out.reserve(wanted);
    if (size) {
      // Floyd: for j = size-B .. size-1 pick t in [0, j]; take t, or j if t is taken.
      std::unordered_set<std::uint64_t> taken;
      taken.reserve(2 * wanted);
      for (std::uint64_t j = *size - wanted; j < *size; ++j) {
        const std::uint64_t t = std::uniform_int_distribution<std::uint64_t>(0, j)(random);
        const std::uint64_t pick = taken.insert(t).second ? t : j;
        if (pick == j) taken.insert(j);
        out.push_back(grasp_at(box, pick));
      }
      return;
    }
    std::unordered_set<Grasp, reachgrasp::GraspHash> taken;
    taken.reserve(2 * wanted);
    while (out.size() < wanted) {
      Grasp grasp;
      for (const auto& region : box.regions())
        grasp.push_back(region.at(std::uniform_int_distribution<std::size_t>(0, region.size() - 1)(random)));
      if (taken.insert(grasp).second) out.push_back(grasp);
    }
  }
};

}  // namespace

REACHGRASP_PLUGIN(sampler, random, "B distinct grasps drawn uniformly from the box (seeded; all of it if smaller)",
                  RandomSampler)
