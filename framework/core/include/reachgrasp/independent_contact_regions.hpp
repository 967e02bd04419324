#pragma once
// Independent contact regions by search zones (DESIGN §1.4; the paper's ICRS, §2.5).

#include <cstddef>
#include <string>

#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

// A set of independent contact regions around a force-closure seed grasp, as a box
// of grasp space (a RegionSet): region i holds the contacts of finger i (on a contour,
// a circular interval).
//
// Guarantee (when status == force_closure): every grasp that takes one contact from
// each region is force closure with Ferrari–Canny ε >= guaranteed_quality.
struct IndependentContactRegions {
  // force_closure when the regions were computed; otherwise the seed's own status and
  // `box` is empty.
  FcStatus status = FcStatus::degenerate;
  std::string message;
  Grasp seed;
  double seed_quality = 0.0;        // ε0 of the seed
  double guaranteed_quality = 0.0;  // ρ = quality_ratio · ε0
  RegionSet box;
};

// Computes the ICRS around `seed` (DESIGN §1.4): every hull facet plane is shifted
// towards the origin to distance ρ = quality_ratio · ε0; contact k qualifies for finger i
// iff, for every hull vertex owned by finger i, one primitive wrench of k lies beyond all
// shifted planes of the facets through that vertex. Region i grows from seed[i] over
// the object's neighbour graph while contacts qualify (grow_region). A finger none of
// whose wrenches is a hull vertex is unconstrained: its region is the whole contour.
//
// The hull is the seed's PlanarHull: coplanar facets are one, and of coincident wrenches
// (two fingers on one contact) only the first finger's is a vertex. Allocates the box,
// a mark per contact while a region grows and, when the seed is not FC, the message.
//
// quality_ratio in (0, 1]; tolerance as in evaluate_grasp_quality.
IndependentContactRegions compute_independent_contact_regions(const WrenchModel& wrenches,
                                                              const Grasp& seed,
                                                              double quality_ratio,
                                                              double tolerance = 1e-9);

// The seed's part of an ICRS from its quality: status, ε0 and ρ = quality_ratio · ε0, or
// when it is not FC the message that says so. True when FC (the regions are then to grow).
// For ICR computations over other hulls (spatial_icr.hpp).
bool record_seed_quality(IndependentContactRegions& icrs, const GraspQuality& quality, double quality_ratio);

// Whether a contact qualifies for a region: a callable held by reference (it must
// outlive the call it is passed to), without the copy and allocation of std::function.
class ContactPredicate {
 public:
  template <class F>
  ContactPredicate(const F& f)  // NOLINT: implicit, from any bool(std::size_t) callable
      : callable_(&f), call_([](const void* c, std::size_t k) { return (*static_cast<const F*>(c))(k); }) {}
  bool operator()(std::size_t k) const { return call_(callable_, k); }

 private:
  const void* callable_;
  bool (*call_)(const void*, std::size_t);
};

// The contacts reachable from `seed` over the surface's neighbour graph through
// contacts that qualify, breadth-first (the seed belongs whatever `qualifies` says of
// it). On a contour: the circular interval they form (from the seed round when it is the
// whole contour). On any other surface: the members in breadth-first order, with the
// members farthest either way along the two principal directions of widest spread of
// their points as representatives, at most 4 (the first member alone when they all
// coincide): a region set's representative grasps, the walk's box vertices, are at most
// 4^n.
ContactRegion grow_region(const ContactSurface& surface, std::size_t seed, ContactPredicate qualifies);

}  // namespace reachgrasp
