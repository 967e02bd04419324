// The ICRS by the planar hull (DESIGN §1.4) is the ICRS computed the way it was before
// it, with qhull's hull (ConvexHull) per call: same status, ε0, ρ and box on random FC
// seeds of several objects, finger counts, friction coefficients and quality ratios. The
// reference below is that computation, kept here on its own; it shares nothing with
// PlanarHull or the framework's ICRS code.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "reachgrasp/convex_hull.hpp"
#include "reachgrasp/independent_contact_regions.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {
namespace {

struct ReferenceRegions {
  FcStatus status = FcStatus::degenerate;
  double seed_quality = 0.0;
  double guaranteed_quality = 0.0;
  std::vector<CircularInterval> regions;
  bool has_unconstrained_finger = false;  // one that owns no hull vertex
};

// DESIGN §1.4 with qhull: a zone per hull vertex (the facets qhull lists it on), owned by
// finger vertex / 2; region i grows from seed[i] both ways while contacts qualify, the
// zones' planes shifted to ρ (1 + rho_shift).
ReferenceRegions qhull_regions(const WrenchModel& wrenches, const Grasp& seed, double quality_ratio,
                               double rho_shift = 0.0, double tolerance = 1e-9) {
  ReferenceRegions out;
  const ConvexHull hull(wrenches.grasp_wrenches(seed));
  out.seed_quality = hull.origin_depth();
  if (!hull.full_dimensional()) return out;
  out.status = out.seed_quality > tolerance ? FcStatus::force_closure : FcStatus::not_force_closure;
  if (out.status != FcStatus::force_closure) return out;
  out.guaranteed_quality = quality_ratio * out.seed_quality;
  const double rho = out.guaranteed_quality * (1.0 + rho_shift);
  std::vector<std::vector<std::vector<const HullFacet*>>> zones(seed.size());
  for (std::size_t vertex : hull.vertices()) {
    std::vector<const HullFacet*> zone;
    for (const HullFacet& facet : hull.facets())
      for (std::size_t v : facet.vertices)
        if (v == vertex) zone.push_back(&facet);
    zones[vertex / 2].push_back(zone);
  }
  const auto in_zone = [rho](const std::vector<const HullFacet*>& zone, const Eigen::Vector3d& w) {
    for (const HullFacet* facet : zone)
      if (facet->normal.dot(w) < rho) return false;
    return true;
  };
  const Object& object = wrenches.object();
  for (std::size_t finger = 0; finger < seed.size(); ++finger) {
    out.has_unconstrained_finger = out.has_unconstrained_finger || zones[finger].empty();
    const auto ok = [&](std::size_t k) {
      const Eigen::Matrix<double, 3, 2>& w = wrenches.primitive_wrenches(k);
      for (const auto& zone : zones[finger])
        if (!in_zone(zone, w.col(0)) && !in_zone(zone, w.col(1))) return false;
      return true;
    };
    std::size_t length = 1;
    std::size_t lo = seed[finger];
    for (std::size_t k = object.next(seed[finger]); length < object.size() && ok(k); k = object.next(k)) ++length;
    for (std::size_t k = object.previous(lo); length < object.size() && ok(k); k = object.previous(k)) {
      lo = k;
      ++length;
    }
    out.regions.emplace_back(lo, length, object.size());
  }
  return out;
}

// ε0 and ρ agree to 1e-12 relative, or for a seed just inside its friction cones (ε0 <
// 1e-3) to 1e-15 absolute: a facet offset a·v (|v| ~ 1) is rounded by ~1e-16 whatever ε0
// is, and qhull and PlanarHull take it at different vertices v of the facet.
bool same_quality(double a, double b) { return std::abs(a - b) <= std::max(1e-12 * std::abs(b), 1e-15); }

ObjectSpec spec_of(const std::string& shape) {
  ObjectSpec spec;
  spec.shape = shape;
  if (shape == "rectangle") spec.width = 12, spec.height = 6;                // the paper's Example 1
  if (shape == "trapezium") spec.bottom = 10, spec.top = 4, spec.height = 8;  // Example 2
  if (shape == "ellipse") spec.a = 6, spec.b = 3;
  if (shape == "star") spec.scale = 2;  // Jia's three-point star, p = 3, ε = 0.5, m = 3
  return spec;
}

// An L-shaped polygon (non-convex: its inner corner faces outwards), written to a file.
Object l_polygon() {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("reachgrasp_icrs_reference_" + std::to_string(::getpid()) + ".txt");
  std::ofstream(file) << "0 0\n6 0\n6 2\n2 2\n2 5\n0 5\n";
  ObjectSpec spec;
  spec.shape = "polygon";
  spec.file = file;
  spec.given_keys = {"shape", "file"};
  Object object = make_object(spec);
  std::filesystem::remove(file);
  return object;
}

bool contains(const CircularInterval& outer, const CircularInterval& inner) {
  for (std::size_t offset = 0; offset < inner.length(); ++offset)
    if (!outer.contains(inner.at(offset))) return false;
  return true;
}

struct Tally {
  long drawn = 0;
  long force_closure = 0;
  long identical = 0;
  long ties = 0;           // FC seeds whose boxes differ by contacts exactly on a shifted plane
  long unconstrained = 0;  // FC seeds with a finger that owns no hull vertex (its region: all)
  void add(const Tally& other) {
    drawn += other.drawn;
    force_closure += other.force_closure;
    identical += other.identical;
    ties += other.ties;
    unconstrained += other.unconstrained;
  }
};

// A tie: a contact whose wrench lies exactly on a shifted plane (a_h·w = ρ in exact
// arithmetic, as happens on polygons, whose faces repeat one force, and with ratio 1)
// qualifies or not by the last bit of ρ and of a_h·w, and qhull's and PlanarHull's facet
// offsets differ in it (each takes a_h·v at a different vertex v of the facet). A box
// that differs by ties lies between the qhull boxes for ρ (1 ± kTie).
constexpr double kTie = 1e-12;

// Random seeds of `fingers` distinct contacts until `wanted` are FC (or a draw limit):
// every seed has the same status both ways; every FC seed the same ε0, ρ and box, up to
// ties. Distinct contacts, as the search draws them: two fingers on one contact have
// coincident wrenches, one hull vertex, and which finger's zone it makes is qhull's
// processing order (PlanarHull: the first finger's).
Tally compare_on_random_seeds(const Object& object, const std::string& name, std::size_t fingers, double friction,
                              double quality_ratio, long wanted, std::mt19937_64& random) {
  const WrenchModel wrenches(object, friction);
  std::uniform_int_distribution<std::size_t> contact(0, object.size() - 1);
  Tally tally;
  for (long draw = 0; tally.force_closure < wanted && draw < 100 * wanted; ++draw) {
    Grasp seed;
    while (seed.size() < fingers) {
      const std::size_t k = contact(random);
      bool repeated = false;
      for (std::size_t i = 0; i < seed.size(); ++i) repeated = repeated || seed[i] == k;
      if (!repeated) seed.push_back(k);
    }
    ++tally.drawn;
    const ReferenceRegions expected = qhull_regions(wrenches, seed, quality_ratio);
    const IndependentContactRegions icrs = compute_independent_contact_regions(wrenches, seed, quality_ratio);
    const std::string where = name + " μ = " + std::to_string(friction) + " ratio " + std::to_string(quality_ratio) +
                              " seed " + seed.to_string();
    EXPECT_EQ(icrs.status, expected.status) << where << ": " << icrs.message;
    if (expected.status != FcStatus::force_closure || icrs.status != FcStatus::force_closure) continue;
    ++tally.force_closure;
    EXPECT_TRUE(same_quality(icrs.seed_quality, expected.seed_quality))
        << where << ": ε0 " << icrs.seed_quality << " vs qhull " << expected.seed_quality;
    EXPECT_TRUE(same_quality(icrs.guaranteed_quality, expected.guaranteed_quality)) << where;
    EXPECT_EQ(icrs.box.finger_count(), fingers) << where;
    if (icrs.box.finger_count() != fingers) return tally;
    tally.unconstrained += expected.has_unconstrained_finger;
    if (icrs.box.regions() == std::vector<ContactRegion>(expected.regions.begin(), expected.regions.end())) {
      ++tally.identical;
      continue;
    }
    ++tally.ties;
    const ReferenceRegions larger = qhull_regions(wrenches, seed, quality_ratio, -kTie);
    const ReferenceRegions smaller = qhull_regions(wrenches, seed, quality_ratio, kTie);
    for (std::size_t i = 0; i < fingers; ++i) {
      const CircularInterval& region = *icrs.box.region(i).interval();
      EXPECT_TRUE(contains(region, smaller.regions[i]) && contains(larger.regions[i], region))
          << where << " finger " << i << ": [" << region.lo() << ", +" << region.length() << ") vs qhull ["
          << expected.regions[i].lo() << ", +" << expected.regions[i].length() << "), not a tie (qhull for ρ (1 ± "
          << kTie << "): [" << larger.regions[i].lo() << ", +" << larger.regions[i].length() << "), ["
          << smaller.regions[i].lo() << ", +" << smaller.regions[i].length() << "))";
    }
    if (::testing::Test::HasFailure()) return tally;
  }
  EXPECT_EQ(tally.force_closure, wanted) << name << ": too few FC seeds among " << tally.drawn;
  return tally;
}

TEST(IndependentContactRegionsReference, SameAsQhullOnRandomForceClosureSeeds) {
  struct Contact {
    double friction;
    double quality_ratio;
  };
  // Low, the paper's and high friction; ratio 1 shifts the planes onto the seed itself.
  const std::vector<Contact> contacts = {{0.3, 0.5}, {0.5, 0.2}, {0.8, 1.0}};
  std::vector<std::pair<std::string, Object>> objects;
  for (const char* shape : {"rectangle", "trapezium", "ellipse", "star"})
    objects.emplace_back(shape, make_object(spec_of(shape)));
  objects.emplace_back("L polygon", l_polygon());

  std::mt19937_64 random(20261215);
  // FC seeds wanted per case: fewer where FC is rare (two fingers), so that the qhull
  // reference runs on ~60 000 seeds in all (the suite also runs under ASan).
  const auto wanted = [](std::size_t fingers) { return fingers == 2 ? 150L : fingers == 3 ? 220L : 290L; };
  Tally total;
  for (const auto& [name, object] : objects)
    for (std::size_t fingers : {2, 3, 4})
      for (const Contact& c : contacts) {
        total.add(compare_on_random_seeds(object, name, fingers, c.friction, c.quality_ratio, wanted(fingers), random));
        if (HasFailure()) return;
      }
  // Frictionless: four contacts can hold a polygon by their normals alone; each wrench is
  // there twice (both friction-cone edges are the normal).
  for (const auto& [name, object] : objects) {
    if (name == "ellipse" || name == "star") continue;  // frictionless FC is rare on smooth curves
    total.add(compare_on_random_seeds(object, name, 4, 0.0, 0.5, 120, random));
    if (HasFailure()) return;
  }
  EXPECT_GE(total.force_closure, 10000);
  EXPECT_LT(total.ties, total.force_closure / 100) << "ties are the exception";
  EXPECT_GT(total.unconstrained, 0) << "no seed with a finger that owns no hull vertex";
  std::printf("[ compared ] %ld FC seeds of %ld drawn (same status on all): %ld identical boxes, %ld ties; "
              "%ld with an unconstrained finger\n",
              total.force_closure, total.drawn, total.identical, total.ties, total.unconstrained);
  RecordProperty("seeds_drawn", static_cast<int>(total.drawn));
  RecordProperty("fc_seeds_compared", static_cast<int>(total.force_closure));
  RecordProperty("identical_boxes", static_cast<int>(total.identical));
  RecordProperty("ties", static_cast<int>(total.ties));
  RecordProperty("with_unconstrained_finger", static_cast<int>(total.unconstrained));
}

}  // namespace
}  // namespace reachgrasp
