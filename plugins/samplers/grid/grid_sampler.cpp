// B grasps on a regular pattern in the box (the paper's choice, §3.3).
//
// Each finger's region gets k_i evenly spaced contacts, lo and hi included (k_i >= 2
// where the region has 2 contacts or more), with k_i grown on the axis of widest spacing
// until the grid has at least B points. The box corners come first, then the other grid
// points, taken at an even stride when there are more than B -- unless that stride
// misses some grid value of a finger: then one point per value first, so that along each
// finger the contacts used are the k_i evenly spaced ones.
#include <algorithm>
#include <cmath>

#include "reachgrasp/plugin_export.hpp"
#include "reachgrasp/sampler.hpp"

namespace {

class GridSampler final : public reachgrasp::BoxSampler {
 protected:
  void do_sample(const reachgrasp::RegionSet& box, reachgrasp::RandomEngine&,
                 std::vector<reachgrasp::Grasp>& out) const override {
    const std::size_t n = box.finger_count();
    const double wanted = std::min<double>(static_cast<double>(samples()), box.grasp_count());
    std::vector<std::size_t> counts(n);
    for (std::size_t i = 0; i < n; ++i) counts[i] = std::min<std::size_t>(2, box.region(i).size());
    const auto grid_size = [&] {
      double size = 1.0;
      for (std::size_t c : counts) size *= static_cast<double>(c);
      return size;
    };
    while (grid_size() < wanted) {
      std::size_t widest = 0;
      double widest_spacing = -1.0;
      for (std::size_t i = 0; i < n; ++i) {
        if (counts[i] >= box.region(i).size()) continue;
        const double spacing = static_cast<double>(box.region(i).size()) / static_cast<double>(counts[i]);
        if (spacing > widest_spacing) {
          widest_spacing = spacing;
          widest = i;
        }
      }
      ++counts[widest];
    }
    // Grid point `index` (mixed radix over counts, finger 0 fastest).
    const auto grid_point = [&](std::size_t index) {
      reachgrasp::Grasp grasp;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = index % counts[i];
        index /= counts[i];
        const std::size_t last = box.region(i).size() - 1;
        const std::size_t offset =
            counts[i] == 1 ? last / 2 : static_cast<std::size_t>(std::llround(static_cast<double>(j * last) / static_cast<double>(counts[i] - 1)));
        grasp.push_back(box.region(i).at(offset));
      }
      return grasp;
    };
    const auto is_corner = [&](std::size_t index) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = index % counts[i];
        index /= counts[i];
        if (j != 0 && j + 1 != counts[i]) return false;
      }
      return true;
    };
    const auto total = static_cast<std::size_t>(grid_size());
    const auto target = static_cast<std::size_t>(wanted);
    std::vector<std::size_t> corners, interior;
    for (std::size_t index = 0; index < total; ++index) (is_corner(index) ? corners : interior).push_back(index);
    for (std::size_t c = 0; c < corners.size() && out.size() < target; ++c) out.push_back(grid_point(corners[c]));
    const std::size_t rest = target - out.size();
    const auto take_evenly = [](const std::vector<std::size_t>& from, std::size_t count, std::vector<std::size_t>& to) {
      for (std::size_t r = 0; r < count; ++r)
        to.push_back(from[count == 1 ? from.size() / 2 : r * (from.size() - 1) / (count - 1)]);
    };
    std::vector<std::size_t> picks;
    take_evenly(interior, rest, picks);
    // A stride in step with the grid's rows can miss every point of some finger's grid
    // value, leaving a gap along that finger. Then take one point per value first (the
    // diagonal: finger i at value 1 + t mod (k_i - 2)), and the stride over the others.
    std::size_t diagonal = 0;
    for (std::size_t c : counts) diagonal = std::max(diagonal, c > 2 ? c - 2 : 0);
    const auto covers_every_value = [&] {
      for (std::size_t i = 0, place = 1; i < n; place *= counts[i++]) {
        std::vector<bool> seen(counts[i], false);
        for (std::size_t index : picks) seen[index / place % counts[i]] = true;
        for (std::size_t j = 1; j + 1 < counts[i]; ++j)
          if (!seen[j]) return false;
      }
      return true;
    };
    if (rest >= diagonal && !covers_every_value()) {
      picks.clear();
      for (std::size_t t = 0; t < diagonal; ++t) {
        std::size_t index = 0;
        for (std::size_t i = 0, place = 1; i < n; place *= counts[i++])
          if (counts[i] > 2) index += (1 + t % (counts[i] - 2)) * place;
        picks.push_back(index);
      }
      std::vector<std::size_t> others;
      for (std::size_t index : interior)
        if (std::find(picks.begin(), picks.end(), index) == picks.end()) others.push_back(index);
      take_evenly(others, rest - diagonal, picks);
    }
    for (std::size_t index : picks) out.push_back(grid_point(index));
  }
};

}  // namespace

REACHGRASP_PLUGIN(sampler, grid, "B grasps on a regular grid over the box, corners first (the paper's pattern)",
                  GridSampler)
