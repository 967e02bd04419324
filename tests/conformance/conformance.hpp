#pragma once
// What the conformance suites share: whether a plugin is built, and random
// configurations of a hand. (Plugins are configured with the library's own
// configure_plugin_options, experiment.hpp.)
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp::conformance {

// Whether a plugin library of the build exists (optional plugins may not be built).
inline bool plugin_built(const std::string& kind, const std::string& name,
                         const std::filesystem::path& directory = REACHGRASP_PLUGIN_DIR) {
  return std::filesystem::exists(directory / ("libreachgrasp_" + kind + "_" + name + ".so"));
}

// A random configuration within a hand's bounds: bounded variables uniform within them;
// the k-th unbounded variable uniform in ±free_span[k] (the last value repeats; a
// variable bounded on one side only spans free_span from that bound).
inline Eigen::VectorXd random_configuration(const Hand& hand, const std::vector<double>& free_span,
                                            std::mt19937_64& random) {
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  Eigen::VectorXd q(lower.size());
  std::size_t free = 0;
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    double lo = lower[k], hi = upper[k];
    if (!std::isfinite(lo) || !std::isfinite(hi)) {
      const double span = free_span[std::min(free++, free_span.size() - 1)];
      lo = std::isfinite(lo) ? lo : (std::isfinite(hi) ? hi - 2.0 * span : -span);
      hi = std::isfinite(hi) ? hi : lo + (std::isfinite(lower[k]) ? span : 2.0 * span);
    }
    q[k] = std::uniform_real_distribution<double>(lo, hi)(random);
  }
  return q;
}

}  // namespace reachgrasp::conformance
