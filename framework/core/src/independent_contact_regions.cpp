#include "reachgrasp/independent_contact_regions.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>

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

// The members farthest either way along the two principal directions of widest spread of
// the members' points (those of non-negligible spread, widest first), each once (a member
// extreme along both counts for the first), and how many of them lie along the first; the
// first member when they all coincide. The third direction of a region on a surface is
// about its normal.
ContactRegion region_of(const ContactSurface& surface, std::vector<std::size_t> members) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const std::size_t k : members) mean += surface.point(k);
  mean /= static_cast<double>(members.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const std::size_t k : members) scatter += (surface.point(k) - mean) * (surface.point(k) - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(scatter);
  std::vector<std::size_t> extremes;
  const auto add = [&](std::size_t k) {
    if (std::find(extremes.begin(), extremes.end(), k) == extremes.end()) extremes.push_back(k);
  };
  std::size_t first_direction = 0;
  for (int axis = 2; axis >= 1; --axis) {
    if (!(principal.eigenvalues()[axis] > 1e-12 * principal.eigenvalues()[2])) break;
    const Eigen::Vector3d direction = principal.eigenvectors().col(axis);
    const auto along = [&](std::size_t k) { return direction.dot(surface.point(k)); };
    add(*std::min_element(members.begin(), members.end(), [&](auto a, auto b) { return along(a) < along(b); }));
    add(*std::max_element(members.begin(), members.end(), [&](auto a, auto b) { return along(a) < along(b); }));
    if (axis == 2) first_direction = extremes.size();
  }
  if (extremes.empty()) extremes.push_back(members.front());
  const std::size_t n = surface.size();
  return ContactRegion(std::move(members), std::move(extremes), n, first_direction);
}

// grow_region, with the predicate inlined where the ICR calls it.
template <class Qualifies>
ContactRegion grow(const ContactSurface& surface, std::size_t seed, const Qualifies& qualifies) {
  const std::size_t n = surface.size();
  if (surface.is_contour()) {
    // Breadth-first over a ring is the walk forward from the seed and the walk back,
    // each while contacts qualify: the arc, without marks (the contour's hot path).
    const auto next = [n](std::size_t k) { return k + 1 == n ? 0 : k + 1; };
    const auto previous = [n](std::size_t k) { return k == 0 ? n - 1 : k - 1; };
    std::size_t length = 1, lo = seed;
    for (std::size_t k = next(seed); length < n && qualifies(k); k = next(k)) ++length;
    for (std::size_t k = previous(lo); length < n && qualifies(k); k = previous(k), ++length) lo = k;
    return CircularInterval(lo, length, n);
  }
  // The marks and the queue are the thread's, kept between calls: a region costs its own
  // size, not the surface's. A contact is a member iff its stamp is this call's.
  struct Scratch {
    std::vector<std::uint32_t> stamp;
    std::uint32_t epoch = 0;
    std::vector<std::size_t> members;
  };
  thread_local Scratch scratch;
  std::vector<std::uint32_t>& stamp = scratch.stamp;
  std::vector<std::size_t>& members = scratch.members;
  if (stamp.size() < n || ++scratch.epoch == 0) {
    stamp.assign(std::max(n, stamp.size()), 0);
    scratch.epoch = 1;
  }
  const std::uint32_t epoch = scratch.epoch;
  members.assign(1, seed);
  stamp[seed] = epoch;
  for (std::size_t head = 0; head < members.size(); ++head)
    for (const std::uint32_t j : surface.neighbours(members[head]))
      if (stamp[j] != epoch && qualifies(j)) {
        stamp[j] = epoch;
        members.push_back(j);
      }
  return region_of(surface, members);
}

}  // namespace

bool record_seed_quality(IndependentContactRegions& icrs, const GraspQuality& quality, double quality_ratio) {
  icrs.status = quality.status;
  icrs.seed_quality = quality.epsilon;
  if (quality.status != FcStatus::force_closure) {
    icrs.message = "seed grasp " + icrs.seed.to_string() + " is " + to_string(quality.status) +
                   (quality.message.empty() ? "" : ": " + quality.message);
    return false;
  }
  icrs.guaranteed_quality = quality_ratio * icrs.seed_quality;
  return true;
}

ContactRegion grow_region(const ContactSurface& surface, std::size_t seed, ContactPredicate qualifies) {
  return grow(surface, seed, qualifies);
}

IndependentContactRegions compute_independent_contact_regions(const WrenchModel& wrenches, const Grasp& seed,
                                                              double quality_ratio, double tolerance) {
  if (!(quality_ratio > 0.0 && quality_ratio <= 1.0))
    throw std::invalid_argument("compute_independent_contact_regions: quality_ratio must be in (0, 1]");
  IndependentContactRegions icrs;
  icrs.seed = seed;
  GraspWrenches seed_wrenches;
  wrenches.grasp_wrenches(seed, seed_wrenches);
  const PlanarHull hull(seed_wrenches);
  if (!record_seed_quality(icrs, hull_quality(hull, tolerance), quality_ratio)) return icrs;
  const double rho = icrs.guaranteed_quality;

  std::vector<ContactRegion> regions;
  regions.reserve(seed.size());
  for (std::size_t finger = 0; finger < seed.size(); ++finger) {
    const FingerZones zones(hull, finger);
    // The seed contact belongs to its region by construction (its wrenches are the
    // zone vertices, at depth >= ε0 >= ρ); rounding must not take it out.
    regions.push_back(grow(wrenches.object().surface(), seed[finger], [&](std::size_t k) {
      return zones.qualifies(wrenches.primitive_wrenches(k), rho);
    }));
  }
  icrs.box = RegionSet(std::move(regions));
  return icrs;
}

}  // namespace reachgrasp
