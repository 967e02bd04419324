#pragma once
// Friction cones and primitive contact wrenches (DESIGN §1.2).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/object.hpp"

namespace reachgrasp {

// Wrench space of a planar object: (f_x, f_y, τ/ρ).
inline constexpr int kPlanarWrenchDimension = 3;
// Primitive wrenches per planar contact: the two edges of the friction cone.
inline constexpr int kPlanarWrenchesPerContact = 2;

// The primitive wrenches of a grasp, one column each: 3 x (2 n), fingers in order,
// columns 2i and 2i+1 belonging to finger i. Fixed capacity, no heap allocation.
using GraspWrenches = Eigen::Matrix<double, kPlanarWrenchDimension, Eigen::Dynamic, Eigen::ColMajor,
                                    kPlanarWrenchDimension, kPlanarWrenchesPerContact * kMaxFingers>;

// Coulomb friction at point contacts, its cone linearised into edges (DESIGN §1.2): on a
// contour the 2 edges of the planar cone, in the wrench space (f_x, f_y, τ/ρ) of R³; on
// any other surface `edges` edges equally spaced round the cone, in (f, τ/ρ) of R⁶.
//
// With torsion γ > 0 (3-D only) the contacts are soft fingers: they also resist a torque
// about their normal, |τ_n| <= γ f_n (γ a length: (2/3) μ a for a disc contact of radius a
// under even pressure). Two more primitive wrenches per contact, (n, (p × n ± γ n)/ρ),
// linearise it; the hull of the cone's edges and these two lies inside the soft finger's
// set |f_t|²/μ² + τ_n²/γ² <= f_n², so a grasp FC under the linearisation is FC.
struct FrictionModel {
  // Beyond this the cone is within 0.006° of a half-plane (its edges' normal parts,
  // 1 / sqrt(1 + μ²), would fall below what the FC tests can tell from zero): a larger
  // μ acts as kMaxFriction, so that a huge μ gives the verdicts of a large one.
  static constexpr double kMaxFriction = 1e4;

  double mu = 0.5;         // Coulomb coefficient, finite, >= 0
  std::size_t edges = 8;   // m on a 3-D surface, >= 3 (a contour's cone has 2 whatever this says)
  double torsion = 0.0;    // γ on a 3-D surface, finite, >= 0 (0: point contacts)

  bool soft() const { return torsion > 0.0; }
  std::size_t dimension(const ContactSurface& surface) const { return surface.is_contour() ? 3 : 6; }
  std::size_t wrenches_per_contact(const ContactSurface& surface) const {
    return surface.is_contour() ? 2 : edges + (soft() ? 2 : 0);
  }
};

// The primitive wrenches of contact k of `surface` into `out` (dimension x m, resized):
// edge j's force f_j = (n + μ (cos θ_j t + sin θ_j b)) / ‖·‖, θ_j = 2πj/m (the tangent
// frame of the surface), and its wrench (f, (p × f)/ρ); soft fingers add (n, (p × n + γ n)/ρ)
// and (n, (p × n − γ n)/ρ) as columns m and m + 1. On a contour (m = 2, θ = 0, π) that is
// f± = (n ± μ t)/‖·‖ and (f_x, f_y, (p_x f_y − p_y f_x)/ρ). ρ: torque_scale > 0.
// std::invalid_argument for a μ, an m or a γ out of range (γ > 0 on a contour).
void primitive_wrenches(const ContactSurface& surface, std::size_t k, const FrictionModel& friction,
                        double torque_scale, Eigen::MatrixXd& out);

// The contacts of a grasp, as a force-closure test sees them beside their primitive
// wrenches: column i is finger i's contact. Fixed capacity, no heap allocation.
struct GraspContacts {
  FingerPoints points;        // in the object frame (z = 0 on a planar object)
  FingerPoints normals;       // unit, pointing into the object
  double friction = 0.0;      // Coulomb μ of every contact (before the kMaxFriction cap)
  double torque_scale = 1.0;  // ρ: a primitive wrench's torque is τ/ρ
};

// The primitive wrenches of every boundary point of an object, for one friction
// coefficient: immutable, built once, shared read-only.
//
// The wrenches are primitive_wrenches of the object's surface with ρ =
// object.torque_scale(): column 0 is f+, column 1 is f− (t = n rotated by -90°). With μ = 0
// both columns are the normal wrench; a μ above kMaxFriction acts as kMaxFriction.
class WrenchModel {
 public:
  static constexpr double kMaxFriction = FrictionModel::kMaxFriction;

  // friction: Coulomb coefficient μ, finite and >= 0 (throws std::invalid_argument otherwise).
  WrenchModel(const Object& object, double friction);

  const Object& object() const { return *object_; }
  double friction() const { return friction_; }
  // The wrench space and the primitive wrenches per contact (3 and 2: the object is planar).
  std::size_t dimension() const { return kPlanarWrenchDimension; }
  std::size_t wrenches_per_contact() const { return kPlanarWrenchesPerContact; }
  const Eigen::Matrix<double, 3, 2>& primitive_wrenches(std::size_t k) const { return wrenches_[k]; }
  // The 2n primitive wrenches of a grasp (contacts must be < object().size()).
  void grasp_wrenches(const Grasp& grasp, GraspWrenches& out) const;
  GraspWrenches grasp_wrenches(const Grasp& grasp) const;
  // The contacts of a grasp (contacts must be < object().size()).
  GraspContacts grasp_contacts(const Grasp& grasp) const;

 private:
  const Object* object_;
  double friction_;
  std::vector<Eigen::Matrix<double, 3, 2>> wrenches_;
};

}  // namespace reachgrasp
