#pragma once
// Primitive contact wrenches of a planar object (DESIGN §1.2).

#include <cstddef>
#include <vector>

#include <Eigen/Core>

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

// The contacts of a grasp, as a force-closure test sees them beside their primitive
// wrenches: column i is finger i's contact. Fixed capacity, no heap allocation.
struct GraspContacts {
  using Columns = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxFingers>;
  Columns points;             // in the object frame (z = 0 on a planar object)
  Columns normals;            // unit, pointing into the object
  double friction = 0.0;      // Coulomb μ of every contact (before the kMaxFriction cap)
  double torque_scale = 1.0;  // ρ: a primitive wrench's torque is τ/ρ
};

// The primitive wrenches of every boundary point of an object, for one friction
// coefficient: immutable, built once, shared read-only.
//
// At point k with inward normal n and tangent t (n rotated by -90°), the friction cone
// edges are f± = (n ± μ t)/‖n ± μ t‖ and the wrench of f is (f_x, f_y, (p_x f_y − p_y f_x)/ρ),
// ρ = object.torque_scale(). Column 0 is f+, column 1 is f−. With μ = 0 both columns are
// the normal wrench. A μ above kMaxFriction acts as kMaxFriction (the limit of large μ:
// a cone within 0.006° of a half-plane, ε of order 1/μ).
class WrenchModel {
 public:
  static constexpr double kMaxFriction = 1e4;

  // friction: Coulomb coefficient μ, finite and >= 0 (throws std::invalid_argument otherwise).
  WrenchModel(const Object& object, double friction);

  const Object& object() const { return *object_; }
  double friction() const { return friction_; }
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
