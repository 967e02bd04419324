#pragma once
// The box sampler plugin interface: which B grasps of a box to test (DESIGN §1.6 step 3).

#include <cstddef>
#include <optional>
#include <random>
#include <vector>

#include "reachgrasp/grasp.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

// The one random engine of the framework; seeded from [search] seed.
using RandomEngine = std::mt19937_64;

// Picks grasps inside a box: a RegionSet, one contact region per finger. Every sampler
// has the option `samples` (B).
class BoxSampler : public Plugin {
 public:
  static constexpr const char* kKind = "sampler";
  ~BoxSampler() override;

  std::size_t samples() const { return samples_; }

  // Replaces `out` with at most samples() grasps, each inside `box` (fewer only when the
  // box holds fewer grasps). Draws randomness only from `random`.
  void sample(const RegionSet& box, RandomEngine& random, std::vector<Grasp>& out) const;

 protected:
  BoxSampler();  // adds `samples`

  // out is empty on entry; add min(samples(), box.grasp_count()) grasps of the box.
  virtual void do_sample(const RegionSet& box, RandomEngine& random, std::vector<Grasp>& out) const = 0;

 private:
  std::size_t samples_ = 20;
};

}  // namespace reachgrasp
