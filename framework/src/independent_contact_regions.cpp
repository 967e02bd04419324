#include "reachgrasp/independent_contact_regions.hpp"

#include <stdexcept>
#include <vector>

#include "reachgrasp/convex_hull.hpp"

namespace reachgrasp {
namespace {

// The search zone of one hull vertex: the facets through it, shifted to distance ρ.
struct SearchZone {
  std::vector<const HullFacet*> facets;

  bool contains(const Eigen::Vector3d& wrench, double rho) const {
    for (const HullFacet* facet : facets)
      if (facet->normal.dot(wrench) < rho) return false;
    return true;
  }
};

// Contact k qualifies for a finger iff each of the finger's zones holds one of its
// primitive wrenches.
bool qualifies(const Eigen::Matrix<double, 3, 2>& primitive, const std::vector<SearchZone>& zones, double rho) {
  for (const SearchZone& zone : zones)
    if (!zone.contains(primitive.col(0), rho) && !zone.contains(primitive.col(1), rho)) return false;
  return true;
}

}  // namespace

IndependentContactRegions compute_independent_contact_regions(const WrenchModel& wrenches, const Grasp& seed,
                                                              double quality_ratio, double tolerance) {
  if (!(quality_ratio > 0.0 && quality_ratio <= 1.0))
    throw std::invalid_argument("compute_independent_contact_regions: quality_ratio must be in (0, 1]");
  IndependentContactRegions icrs;
  icrs.seed = seed;
  const ConvexHull hull(wrenches.grasp_wrenches(seed));
  const GraspQuality quality = hull_quality(hull, tolerance);
  icrs.status = quality.status;
  icrs.seed_quality = quality.epsilon;
  if (quality.status != FcStatus::force_closure) {
    icrs.message = "seed grasp " + seed.to_string() + " is " + to_string(quality.status) +
                   (quality.message.empty() ? "" : ": " + quality.message);
    return icrs;
  }
  const double rho = quality_ratio * icrs.seed_quality;
  icrs.guaranteed_quality = rho;

  // Zones per finger: wrench column c belongs to finger c / 2.
  std::vector<std::vector<SearchZone>> zones(seed.size());
  for (std::size_t vertex : hull.vertices()) {
    SearchZone zone;
    for (const HullFacet& facet : hull.facets())
      for (std::size_t v : facet.vertices)
        if (v == vertex) zone.facets.push_back(&facet);
    zones[vertex / kPlanarWrenchesPerContact].push_back(std::move(zone));
  }

  const std::size_t ring = wrenches.object().size();
  std::vector<CircularInterval> regions;
  regions.reserve(seed.size());
  for (std::size_t finger = 0; finger < seed.size(); ++finger) {
    const auto ok = [&](std::size_t k) { return qualifies(wrenches.primitive_wrenches(k), zones[finger], rho); };
    // The seed contact belongs to its region by construction (its wrenches are the
    // zone vertices, at depth >= ε0 >= ρ); rounding must not take it out.
    std::size_t length = 1;
    std::size_t lo = seed[finger];
    for (std::size_t k = wrenches.object().next(seed[finger]); length < ring && ok(k); k = wrenches.object().next(k))
      ++length;
    for (std::size_t k = wrenches.object().previous(lo); length < ring && ok(k); k = wrenches.object().previous(k)) {
      lo = k;
      ++length;
    }
    regions.emplace_back(lo, length, ring);
  }
  icrs.box = GraspBox(std::move(regions));
  return icrs;
}

}  // namespace reachgrasp
