#pragma once
// The hand plugin interface: a kinematic model whose fingertips should reach contacts.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/articulation.hpp"
#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

class ConvexBody;  // convex_body.hpp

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

// The collision geometry of a hand (DESIGN §1.5): rigid convex bodies, each attached to
// one link. A hand without bodies has abstract fingertip points (the paper's §4.1 hand):
// only the distance checks of the reachability criterion apply to it.
enum class BodyShape {
  sphere,   // centre a, radius
  capsule,  // the points within `radius` of the segment a–b
  box,      // centre a, axes the columns of `rotation`, half extents
  convex,   // the polytope `convex`, its body frame at a with axes the columns of `rotation`
};
const char* to_string(BodyShape shape);

// One body, as the hand declares it once (its size; where it is comes from body_poses).
struct CollisionBody {
  std::string name;            // e.g. "index_distal", "palm"
  BodyShape shape = BodyShape::sphere;
  int finger = -1;             // the finger it belongs to (finger order); -1: the palm
  bool fingertip = false;      // the finger's contact body: a sphere whose surface point
                               // along the fingertip normal is forward_kinematics' contact
  double radius = 0.0;         // sphere, capsule (object units, >= 0)
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box (object units, > 0)
  std::shared_ptr<const ConvexBody> convex;                 // convex (object units), else null
};

// Where the bodies are at a configuration, object frame, in collision_bodies() order.
struct BodyPose {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // sphere and box: centre; capsule: one end; convex: body origin
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // capsule: the other end (else = a)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // box, convex: object-from-body rotation
};
struct BodyPoses {
  std::vector<BodyPose> poses;
  // (6 bodies) x variable_count(), on request: rows 6k..6k+2 are d a_k / dq (object
  // units per unit of q), rows 6k+3..6k+5 the angular velocity of body k per unit of q
  // (rad). The velocity of any point x of body k is then d a_k + ω_k × (x − a_k).
  Eigen::MatrixXd jacobian;
};

// A configuration as reported in result.json (grasp.hand) and drawn in figures.
struct HandConfiguration {
  std::vector<std::string> joint_names;
  std::vector<double> joints;             // in the hand's reference order (rad, or units named)
  // Joints that are no variable but follow one (a URDF's <mimic>, a [hand] coupling), in
  // the units of joints.
  std::vector<std::string> coupled_joint_names;
  std::vector<double> coupled_joints;
  std::optional<Eigen::Matrix4d> wrist;   // object-from-palm rigid transform, if the hand has a palm
  std::vector<Eigen::Vector3d> fingertips;  // fingertip contact points, object frame
  std::vector<std::pair<std::string, std::vector<double>>> extras;  // model-specific values
  std::vector<std::vector<Eigen::Vector3d>> links;  // polylines to draw the hand, object frame
  std::vector<CollisionBody> bodies;                // the collision bodies (if any) ...
  std::vector<BodyPose> body_poses;                 // ... and where they are, object frame
};

// A hand: n fingers, a vector q of `variable_count()` bounded variables (joints and,
// where the hand has one, the free wrist pose), and forward kinematics from q to the
// fingertips. Generic IK solvers work on exactly this; a hand may also offer a closed-
// form IK. Implementations are immutable after configuration and thread-safe.
//
// The public members are the framework's entry points; a plugin implements the
// protected do_ hooks. Each entry point calls its hook and turns what the hook throws,
// and an output of the wrong size or not finite, into PluginError naming the hand and
// the entry point ("hand 'sah': forward_kinematics: ..."): inside an IK solve that is an
// IK failure with that message, elsewhere in the search its status plugin_error.
class Hand : public Plugin {
 public:
  static constexpr const char* kKind = "hand";
  ~Hand() override;

  // 1..kMaxFingers.
  std::size_t finger_count() const;
  // finger_count() names.
  std::vector<std::string> finger_names() const;
  // The finger-to-contact assignments worth trying, in the order to try them: each is a
  // permutation a with finger i taking contact a[i] of a grasp. At least one.
  std::vector<std::vector<std::size_t>> distinct_assignments() const;
  // >= 1.
  std::size_t variable_count() const;
  // Lower and upper bounds of q (may be ±infinity, never NaN, lower <= upper), each of
  // size variable_count().
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  // variable_count() names of q's entries, each with its unit (e.g. "wrist x (mm)").
  std::vector<std::string> variable_names() const;
  // What a user configures about the model and should see, one sentence each (`reachgrasp
  // hand`): where the fingertips are in their links, couplings, joints left frozen.
  std::vector<std::string> model_notes() const;
  // What may be wrong with the configuration though it loads, one sentence each (an
  // experiment's warnings, `reachgrasp hand`'s): a fingertip that can touch at one point only.
  std::vector<std::string> warnings() const;
  // Configurations to start a multi-start IK from: at least one, each of size
  // variable_count() and finite.
  std::vector<Eigen::VectorXd> starting_postures(const ContactTargets& targets) const;
  // Whether the fingertips have a contact normal that must oppose the surface normal.
  bool has_fingertip_normals() const;
  // Forward kinematics of q (size variable_count(), within bounds): finger_count()
  // positions (and normals, with has_fingertip_normals()); with_jacobian also fills the
  // Jacobians, (3 n) x variable_count(). Sizes are checked; values that are not finite
  // at some q are numerical trouble there, not an error (the cost is then infinite).
  void forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const;
  bool has_closed_form() const;
  // Closed-form IK: the q closest to reaching the targets (size variable_count(),
  // finite). Only when has_closed_form().
  Eigen::VectorXd closed_form_ik(const ContactTargets& targets) const;
  // The report of a configuration q (joints, wrist, fingertips, drawing): as many joint
  // names as joints, finger_count() fingertips.
  HandConfiguration describe(const Eigen::VectorXd& q) const;
  // Collision geometry; none: abstract fingertip points. A hand with bodies gives each
  // finger exactly one fingertip body (a sphere).
  std::vector<CollisionBody> collision_bodies() const;
  // The poses of collision_bodies() at q (size variable_count(), within bounds); with the
  // Jacobian (6 rows a body) on request.
  void body_poses(const Eigen::VectorXd& q, BodyPoses& out, bool with_jacobian) const;
  // The kinematic tree under the bodies, for a simulator (articulation.hpp), or none. Its
  // links' bodies are collision_bodies(), each once; its joints' variables entries of q.
  std::optional<Articulation> articulation() const;

 protected:
  virtual std::size_t do_finger_count() const = 0;
  virtual std::vector<std::string> do_finger_names() const = 0;
  // A hand whose cost is the same under some finger swaps lists one assignment per class
  // of equivalent ones. Default: all n! permutations, in lexicographic order.
  virtual std::vector<std::vector<std::size_t>> do_distinct_assignments() const;
  virtual std::size_t do_variable_count() const = 0;
  virtual void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  // Default: "q[0]", "q[1]", ...
  virtual std::vector<std::string> do_variable_names() const;
  // Default: none.
  virtual std::vector<std::string> do_model_notes() const { return {}; }
  // Default: none.
  virtual std::vector<std::string> do_warnings() const { return {}; }
  virtual std::vector<Eigen::VectorXd> do_starting_postures(const ContactTargets& targets) const = 0;
  virtual bool do_has_fingertip_normals() const { return false; }
  virtual void do_forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out,
                                     bool with_jacobian) const = 0;
  virtual bool do_has_closed_form() const { return false; }
  // Default: throws std::logic_error (no closed form).
  virtual Eigen::VectorXd do_closed_form_ik(const ContactTargets& targets) const;
  virtual HandConfiguration do_describe(const Eigen::VectorXd& q) const = 0;
  // Default: none.
  virtual std::vector<CollisionBody> do_collision_bodies() const { return {}; }
  // Default: throws std::logic_error (a hand without bodies).
  virtual void do_body_poses(const Eigen::VectorXd& q, BodyPoses& out, bool with_jacobian) const;
  // Default: none.
  virtual std::optional<Articulation> do_articulation() const { return std::nullopt; }
};

}  // namespace reachgrasp
