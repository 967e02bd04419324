// B distinct grasps of the box from a Halton sequence with a randomised start.
//
// Contract:
// - Finger i uses prime base b_i = 2, 3, 5, 7, 11, 13, 17, 19. Sequence point j gives
//   finger i the offset floor(radical_inverse_{b_i}(skip + j) * length_i) in its region
//   (walked with ContactRegion::at (a contour region wraps past N-1)); j = 0, 1, ...
// - skip is the only randomness: one uniform draw in [0, 2^20) from the RandomEngine
//   passed in, so different seeds give different (shifted) point sets and the same
//   engine state gives the same grasps in the same order.
// - Points that repeat an earlier grasp (flooring merges nearby points of short
//   regions) are skipped and the sequence continues. Should 16 B + 256 points still
//   leave fewer than B distinct grasps (a box barely larger than B), the rest are the
//   first unused grasps of the box in linear order (finger 0 varying fastest).
// - A box of at most B grasps gives each of its grasps once, in linear order.
#include <array>
#include <cstdint>
#include <random>
#include <unordered_set>

#include "reachgrasp/plugin_export.hpp"
#include "reachgrasp/sampler.hpp"

namespace {

using reachgrasp::Grasp;
using reachgrasp::RegionSet;

constexpr std::array<std::uint64_t, reachgrasp::kMaxFingers> kBases{2, 3, 5, 7, 11, 13, 17, 19};

// floor(radical_inverse_base(index) * length), exactly (digit reversal in integers).
// reversed < scale <= base * index < 2^30 (index < 2^20 + 16 B + 256, B <= 10^6) and
// length < 2^32 (contacts are 32-bit), so the product fits in 64 bits.
std::size_t halton_offset(std::uint64_t index, std::uint64_t base, std::uint64_t length) {
  std::uint64_t reversed = 0, scale = 1;
  for (; index > 0; index /= base) {
    reversed = reversed * base + index % base;
    scale *= base;
  }
  return static_cast<std::size_t>(reversed * length / scale);
}

// Calls add(grasp) for the grasps of the box in linear order until it returns false.
template <class Add>
void for_each_grasp(const RegionSet& box, Add add) {
  std::vector<std::size_t> offset(box.finger_count(), 0);
  for (;;) {
    Grasp grasp;
    for (std::size_t i = 0; i < offset.size(); ++i) grasp.push_back(box.region(i).at(offset[i]));
    if (!add(grasp)) return;
    std::size_t i = 0;
    for (; i < offset.size() && ++offset[i] == box.region(i).size(); ++i) offset[i] = 0;
    if (i == offset.size()) return;
  }
}

class HaltonSampler final : public reachgrasp::BoxSampler {
 protected:
  void do_sample(const RegionSet& box, reachgrasp::RandomEngine& random, std::vector<Grasp>& out) const override {
    const std::size_t wanted = samples();
    if (box.grasp_count() <= static_cast<double>(wanted)) {
      for_each_grasp(box, [&](const Grasp& grasp) { return out.push_back(grasp), true; });
      return;
    }
    out.reserve(wanted);
    std::unordered_set<Grasp, reachgrasp::GraspHash> taken;
    taken.reserve(2 * wanted);
    const std::uint64_t skip = std::uniform_int_distribution<std::uint64_t>(0, (1u << 20) - 1)(random);
    const std::uint64_t budget = 16 * static_cast<std::uint64_t>(wanted) + 256;
    for (std::uint64_t j = 0; j < budget && out.size() < wanted; ++j) {
      Grasp grasp;
      for (std::size_t i = 0; i < box.finger_count(); ++i)
        grasp.push_back(box.region(i).at(halton_offset(skip + j, kBases[i], box.region(i).size())));
      if (taken.insert(grasp).second) out.push_back(grasp);
    }
    if (out.size() < wanted)
      for_each_grasp(box, [&](const Grasp& grasp) {
        if (taken.insert(grasp).second) out.push_back(grasp);
        return out.size() < wanted;
      });
  }
};

}  // namespace

REACHGRASP_PLUGIN(sampler, halton, "B distinct grasps of a Halton sequence over the box, randomised start (seeded)",
                  HaltonSampler)
