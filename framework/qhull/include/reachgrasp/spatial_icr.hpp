#pragma once
// Independent contact regions on a 3-D surface (a closed mesh's, mesh.hpp): DESIGN §1.4
// in the wrench space R^6, the regions grown over the mesh's neighbour graph
// breadth-first, as Roa & Suárez grow 3-D ICR. In reachgrasp_qhull: the seed's hull in
// R^6 is qhull's.

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/independent_contact_regions.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

// The ICRS around `seed` on `surface` (not a contour), each contact's cone linearised as
// `friction` says, torques scaled by `torque_scale`: every facet plane of the seed's
// primitive wrenches' hull is shifted towards the origin to distance ρ = quality_ratio ·
// ε0; contact k qualifies for finger i iff, for every hull vertex among finger i's
// primitive wrenches, one primitive wrench of k lies beyond all shifted planes of the
// facets through that vertex. Region i is grow_region from seed[i] over the contacts that
// qualify; a finger none of whose wrenches is a hull vertex takes its whole component of
// the surface.
//
// The hull is qhull's without merging (Q0): a facet the merged hull has whole may come
// split, which only repeats nearly equal planes in a zone; ε0 is its facets' least depth.
// Where that meets qhull's precision trouble, the merged hull (qhull's defaults).
//
// Guarantee (status force_closure): every grasp that takes one contact from each region
// is force closure with Ferrari–Canny ε >= ρ, in the same linearised wrench space.
// A seed that is not FC (or whose wrenches span no solid) gives its status, a message
// and no regions. std::invalid_argument for a contour, a ratio outside (0, 1], or a seed
// contact that is not on the surface.
IndependentContactRegions compute_spatial_independent_contact_regions(const ContactSurface& surface,
                                                                      const FrictionModel& friction,
                                                                      double torque_scale, const Grasp& seed,
                                                                      double quality_ratio, double tolerance = 1e-9);

}  // namespace reachgrasp
