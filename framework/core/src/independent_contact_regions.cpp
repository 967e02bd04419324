#include "reachgrasp/independent_contact_regions.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include "reachgrasp/planar_hull.hpp"

namespace reachgrasp {
namespace {

// The search zones of one finger (DESIGN §1.4): one per hull vertex among the finger's
// primitive wrenches, each the facets through that vertex, shifted to distance ρ.
class FingerZones {
 public:
  FingerZones(const PlanarHull& hull, std::size_t finger) : normals_(3, 0) {
    for (int edge = 0; edge < kPlanarWrenchesPerContact; ++edge) {
      const int vertex = kPlanarWrenchesPerContact * static_cast<int>(finger) + edge;
      if (!hull.is_vertex(vertex)) continue;
      for (int h = 0; h < hull.plane_count(); ++h) {
        if (!((hull.plane_points(h) >> vertex) & 1u)) continue;
        normals_.conservativeResize(3, normals_.cols() + 1);
        normals_.col(normals_.cols() - 1) = hull.normals().col(h);
      }
      zone_end_[zone_count_++] = normals_.cols();
    }
  }

  // Whether contact k qualifies: each zone holds one of its primitive wrenches w, i.e.
  // a_h·w >= ρ for every facet h of the zone. True when the finger has no zone.
  bool qualifies(const Eigen::Matrix<double, 3, 2>& primitive, double rho) const {
    Support support(normals_.cols(), kPlanarWrenchesPerContact);
    support.noalias() = normals_.transpose() * primitive;
    Eigen::Index begin = 0;
    for (int zone = 0; zone < zone_count_; ++zone) {
      const Eigen::Index size = zone_end_[zone] - begin;
      if (!(support.middleRows(begin, size).array() >= rho).colwise().all().any()) return false;
      begin = zone_end_[zone];
    }
    return true;
  }

 private:
  static constexpr int kMaxNormals = kPlanarWrenchesPerContact * PlanarHull::kMaxPlanes;
  using Normals = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxNormals>;
  using Support = Eigen::Matrix<double, Eigen::Dynamic, kPlanarWrenchesPerContact, Eigen::ColMajor, kMaxNormals,
                                kPlanarWrenchesPerContact>;

  Normals normals_;  // the zones' facet normals, zone after zone
  std::array<Eigen::Index, kPlanarWrenchesPerContact> zone_end_{};
  int zone_count_ = 0;
};

}  // namespace

IndependentContactRegions compute_independent_contact_regions(const WrenchModel& wrenches, const Grasp& seed,
                                                              double quality_ratio, double tolerance) {
  if (!(quality_ratio > 0.0 && quality_ratio <= 1.0))
    throw std::invalid_argument("compute_independent_contact_regions: quality_ratio must be in (0, 1]");
  IndependentContactRegions icrs;
  icrs.seed = seed;
  GraspWrenches seed_wrenches;
  wrenches.grasp_wrenches(seed, seed_wrenches);
  const PlanarHull hull(seed_wrenches);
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

  const std::size_t ring = wrenches.object().size();
  std::vector<ContactRegion> regions;
  regions.reserve(seed.size());
  for (std::size_t finger = 0; finger < seed.size(); ++finger) {
    const FingerZones zones(hull, finger);
    const auto ok = [&](std::size_t k) { return zones.qualifies(wrenches.primitive_wrenches(k), rho); };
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
    regions.emplace_back(CircularInterval(lo, length, ring));
  }
  icrs.box = RegionSet(std::move(regions));
  return icrs;
}

}  // namespace reachgrasp
