#pragma once
// Force closure and the Ferrari–Canny quality of a planar grasp (DESIGN §1.3).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/grasp.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

enum class FcStatus {
  force_closure,      // the origin is strictly inside the hull of the primitive wrenches
  not_force_closure,  // the hull is full-dimensional but the origin is not strictly inside
  degenerate,         // the wrenches do not span wrench space (flat hull): not FC
};
const char* to_string(FcStatus status);

struct GraspQuality {
  FcStatus status = FcStatus::degenerate;
  // Ferrari–Canny ε: radius of the largest origin-centred ball inside the hull of the
  // primitive wrenches (wrench units of WrenchModel). Signed: <= tolerance when not FC;
  // -infinity when degenerate.
  double epsilon = 0.0;
  std::string message;  // why, when degenerate
};

class PlanarHull;

// FC and ε of a wrench set from its convex hull (DESIGN §1.3): degenerate when the hull
// is not full-dimensional (message: why), else FC iff ε = origin_depth > tolerance.
GraspQuality hull_quality(bool full_dimensional, double origin_depth, const std::string& message,
                          double tolerance = 1e-9);
GraspQuality hull_quality(const PlanarHull& hull, double tolerance = 1e-9);

// Why a wrench set (d x m, one wrench per column) is flat — its affine rank, [W; 1ᵀ]'s
// rank by a fully pivoted LU at relative threshold rank_tolerance, is below d + 1, so
// its hull holds no interior point — or nullopt. What the tests that decide FC without
// a hull (`lp`, `simplex`) call degenerate, as a hull test does.
std::optional<std::string> flat_wrench_set(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double rank_tolerance);

// Whether a line or a plane through the origin leaves every planar wrench on one closed
// side, which proves the grasp is not FC (the origin is not interior to their hull),
// without a hull: the force parts against the lines along the forces, then the wrenches
// against the planes through pairs of them (the normals of the separating planes form a
// cone whose edges are orthogonal to two wrenches). O(n³) for n wrenches, tens of
// nanoseconds for a few. True only when the origin is outside the hull, on its boundary
// or within 1e-12 of the wrenches' size of it (not FC at hull_quality's tolerance); false leaves
// the verdict to the hull, and for full-dimensional wrenches means the origin is not
// outside the hull by more than rounding.
bool certainly_not_force_closure(const GraspWrenches& w);

// The two-finger grasps of a planar wrench model, for drawing starts. A table of slots
// holds every ordered contact pair (a, b) whose friction cones can positively span the
// plane of forces, and may_close passes every pair that is FC (Nguyen's condition: the
// line between the contacts lies strictly inside both cones), each with a margin for
// rounding. A uniform slot, redrawn while empty, is a uniform pair, so the draws that
// pass may_close are uniform among its pairs. On the paper's four objects at μ = 0.5 the
// table holds 23–36 % of all pairs and may_close passes 5–15 %, barely more than the FC
// ones: the rest cost two random numbers and a few products, not a wrench certificate.
//
// Contact k's cone is the arc of force directions c_k ± h around its inward normal
// (h = atan μ). Two arcs span the plane only if the angle between their centres exceeds
// π − 2h, so b's centre lies within 2h of c_a + π: a run of the contacts sorted by c.
// Slot (position, offset) is the offset-th contact of the run of the contact at
// `position` in that order; the table has positions() x most_partners() slots.
class TwoFingerPairs {
 public:
  explicit TwoFingerPairs(const WrenchModel& wrenches);
  std::uint64_t size() const { return size_; }  // the pairs in the table
  std::size_t positions() const { return sorted_.size(); }
  std::size_t most_partners() const { return most_; }
  // The pair in slot (position < positions(), offset < most_partners()), if any.
  std::optional<Grasp> at(std::size_t position, std::size_t offset) const {
    if (offset >= count_[position]) return std::nullopt;
    std::size_t partner = first_[position] + offset;
    if (partner >= sorted_.size()) partner -= sorted_.size();
    return Grasp{sorted_[position], sorted_[partner]};
  }
  // False only for pairs that are not FC (not even within rounding). Inline: the start
  // draws ask it of every pair.
  bool may_close(const Grasp& pair) const {
    // The segment d from a to b inside both cones, squeezing (d in a's cone, −d in b's) or
    // spreading (−d in a's cone, d in b's, as fingers in a notch): |n · d| > |d| cos h at
    // both ends, with the same sign of n_a · d and −n_b · d.
    const Eigen::Vector2d d = object_->point(pair[1]) - object_->point(pair[0]);
    const double along_a = object_->normal(pair[0]).dot(d), along_b = -object_->normal(pair[1]).dot(d);
    const double least = cos_ * cos_ * d.squaredNorm();
    return along_a * along_b > 0.0 && along_a * along_a > least && along_b * along_b > least;
  }

 private:
  const Object* object_;
  double cos_ = 1.0;                 // cos h, less the margin
  std::vector<std::size_t> sorted_;  // contacts by cone centre, in (-π, π]
  std::vector<std::size_t> first_;   // per position in sorted_: where its partners begin in sorted_
  std::vector<std::size_t> count_;   // per position in sorted_: its partners
  std::uint64_t size_ = 0;
  std::size_t most_ = 0;
};

// FC and ε of the primitive wrenches of a grasp, by their PlanarHull.
GraspQuality evaluate_grasp_quality(const WrenchModel& wrenches, const Grasp& grasp,
                                    double tolerance = 1e-9);

}  // namespace reachgrasp
