#pragma once
// The hand plugin interface: a kinematic model whose fingertips should reach contacts.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/grasp.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

// Per-finger 3-D points or vectors in the object frame, one column per finger. Fixed
// capacity: no heap allocation. Planar contacts have z = 0.
using FingerPoints = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::ColMajor, 3, kMaxFingers>;

// Where the fingertips should go: contact i is for finger i (finger order).
struct ContactTargets {
  FingerPoints points;   // contact points, object frame
  FingerPoints normals;  // inward unit surface normals at the contacts, object frame
};

// Fingertips of a configuration and, on request, their derivatives.
struct FingertipKinematics {
  FingerPoints positions;   // the contact point of each fingertip, object frame
  FingerPoints normals;     // outward unit fingertip normals (only if the hand has them)
  Eigen::MatrixXd position_jacobian;  // (3 n) x variable_count: d positions / d q
  Eigen::MatrixXd normal_jacobian;    // (3 n) x variable_count: d normals / d q
};

// A configuration as reported in result.json (grasp.hand) and drawn in figures.
struct HandConfiguration {
  std::vector<std::string> joint_names;
  std::vector<double> joints;             // in the hand's reference order (rad, or units named)
  std::optional<Eigen::Matrix4d> wrist;   // object-from-palm rigid transform, if the hand has a palm
  std::vector<Eigen::Vector3d> fingertips;  // fingertip contact points, object frame
  std::vector<std::pair<std::string, std::vector<double>>> extras;  // model-specific values
  std::vector<std::vector<Eigen::Vector3d>> links;  // polylines to draw the hand, object frame
};

// A hand: n fingers, a vector q of `variable_count()` bounded variables (joints and,
// where the hand has one, the free wrist pose), and forward kinematics from q to the
// fingertips. Generic IK solvers work on exactly this; a hand may also offer a closed-
// form IK. Implementations are immutable after configuration and thread-safe.
class Hand : public Plugin {
 public:
  static constexpr const char* kKind = "hand";
  ~Hand() override;

  virtual std::size_t finger_count() const = 0;
  virtual std::vector<std::string> finger_names() const = 0;

  // The finger-to-contact assignments worth trying, in the order to try them: each is a
  // permutation a with finger i taking contact a[i] of a grasp. A hand whose cost is the
  // same under some finger swaps lists one assignment per class of equivalent ones.
  // Default: all n! permutations, in lexicographic order.
  virtual std::vector<std::vector<std::size_t>> distinct_assignments() const;

  virtual std::size_t variable_count() const = 0;
  // Lower and upper bounds of q (may be ±infinity), each of size variable_count().
  virtual void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  // Configurations to start a multi-start IK from (at least one), within the bounds.
  virtual std::vector<Eigen::VectorXd> starting_postures(const ContactTargets& targets) const = 0;
  // Whether the fingertips have a contact normal that must oppose the surface normal.
  virtual bool has_fingertip_normals() const { return false; }
  // Forward kinematics of q (size variable_count(), within bounds); with_jacobian also
  // fills the Jacobians.
  virtual void forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out,
                                  bool with_jacobian) const = 0;

  // Closed-form IK: the q closest to reaching the targets. Only when has_closed_form().
  virtual bool has_closed_form() const { return false; }
  virtual Eigen::VectorXd closed_form_ik(const ContactTargets& targets) const;

  // The report of a configuration q (joints, wrist, fingertips, drawing).
  virtual HandConfiguration describe(const Eigen::VectorXd& q) const = 0;
};

}  // namespace reachgrasp
