#include "reachgrasp/spatial_icr.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/force_closure.hpp"

namespace reachgrasp {

IndependentContactRegions compute_spatial_independent_contact_regions(const ContactSurface& surface,
                                                                      const FrictionModel& friction,
                                                                      double torque_scale, const Grasp& seed,
                                                                      double quality_ratio, double tolerance) {
  if (surface.is_contour())
    throw std::invalid_argument("compute_spatial_independent_contact_regions: a contour's ICR are planar");
  if (!(quality_ratio > 0.0 && quality_ratio <= 1.0))
    throw std::invalid_argument("compute_spatial_independent_contact_regions: quality_ratio must be in (0, 1]");
  for (std::size_t i = 0; i < seed.size(); ++i)
    if (seed[i] >= surface.size())
      throw std::invalid_argument("compute_spatial_independent_contact_regions: seed contact " +
                                  std::to_string(seed[i]) + " is not one of the surface's " +
                                  std::to_string(surface.size()));
  const auto m = static_cast<Eigen::Index>(friction.wrenches_per_contact(surface));
  const auto fingers = static_cast<Eigen::Index>(seed.size());
  IndependentContactRegions icrs;
  icrs.seed = seed;
  Eigen::MatrixXd wrenches(6, m * fingers), one;
  for (Eigen::Index i = 0; i < fingers; ++i) {
    primitive_wrenches(surface, seed[static_cast<std::size_t>(i)], friction, torque_scale, one);
    wrenches.middleCols(m * i, m) = one;
  }
  // Unmerged first (split facets only repeat planes in a zone); on precision trouble, merged.
  const ConvexHull hull = [&] {
    ConvexHull unmerged(wrenches, "Q0");
    return unmerged.full_dimensional() ? unmerged : ConvexHull(wrenches);
  }();
  if (!record_seed_quality(icrs, hull_quality(hull, tolerance), quality_ratio)) return icrs;
  const double rho = icrs.guaranteed_quality;

  // Per primitive wrench of the seed, the facets through it (a wrench that is no hull
  // vertex has none).
  std::vector<std::vector<Eigen::Index>> facets_through(static_cast<std::size_t>(wrenches.cols()));
  for (std::size_t f = 0; f < hull.facets().size(); ++f)
    for (const std::size_t v : hull.facets()[f].vertices) facets_through[v].push_back(static_cast<Eigen::Index>(f));

  std::vector<ContactRegion> regions;
  regions.reserve(seed.size());
  for (Eigen::Index i = 0; i < fingers; ++i) {
    // Finger i's zones: the facet normals of each of its hull vertices, zone after zone.
    std::vector<Eigen::Index> zone_end;
    Eigen::Matrix<double, 6, Eigen::Dynamic> normals(6, 0);
    for (Eigen::Index edge = 0; edge < m; ++edge) {
      const std::vector<Eigen::Index>& through = facets_through[static_cast<std::size_t>(m * i + edge)];
      if (through.empty()) continue;
      const Eigen::Index begin = normals.cols();
      normals.conservativeResize(6, begin + static_cast<Eigen::Index>(through.size()));
      for (std::size_t h = 0; h < through.size(); ++h)
        normals.col(begin + static_cast<Eigen::Index>(h)) = hull.facets()[static_cast<std::size_t>(through[h])].normal;
      zone_end.push_back(normals.cols());
    }
    // A zone holds a wrench beyond each of its shifted planes; most wrenches fail at one of
    // the first planes, so the planes are tried one at a time.
    Eigen::MatrixXd primitive;
    const auto qualifies = [&](std::size_t k) {
      primitive_wrenches(surface, k, friction, torque_scale, primitive);
      Eigen::Index begin = 0;
      for (const Eigen::Index end : zone_end) {
        bool held = false;
        for (Eigen::Index c = 0; c < primitive.cols() && !held; ++c) {
          const Eigen::Matrix<double, 6, 1> w = primitive.col(c);
          held = true;
          for (Eigen::Index h = begin; h < end && held; ++h) held = normals.col(h).dot(w) >= rho;
        }
        if (!held) return false;
        begin = end;
      }
      return true;
    };
    regions.push_back(grow_region(surface, seed[static_cast<std::size_t>(i)], qualifies));
  }
  icrs.box = RegionSet(std::move(regions));
  return icrs;
}

}  // namespace reachgrasp
