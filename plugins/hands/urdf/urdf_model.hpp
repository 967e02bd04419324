#pragma once
// The kinematic model of a hand read from a URDF (urdfdom) and a fingertip spec: the
// tree of links and joints, the variables that drive it, its fingertips and collision
// bodies, and forward kinematics with analytic Jacobians over that tree.
//
// VARIABLE LAYOUT (q, what generic IK solvers work on):
//   q[0..5]  the free wrist, unless the spec fixes it: translation t (object units) and
//            Z-Y-X Euler angles (rad), R = Rz(q[3]) Ry(q[4]) Rx(q[5]), the
//            object-from-root transform x_object = R x_root + t (as hands/sah);
//   then     one variable per independent joint (revolute and continuous: rad;
//            prismatic: URDF length units), in the order the fingers' chains meet them
//            from the root (fingers in spec order); a coupled joint (<mimic>, or the
//            spec's couplings) is not a variable: its value is multiplier · (its
//            master's) + offset, through chains of couplings, and its own limits bound
//            its master's variable; a joint on no finger's chain that follows no variable
//            is frozen at 0 (or its limit nearest 0);
//   then     with contact angles, two per finger (rad), in finger order.
//
// A fingertip is a sphere (centre and radius in its tip link). Its contact point is
// centre + radius · u and its outward normal u = Rot(a1, angle1) Rot(a2, angle2) d in the
// tip link, d the spec's tip normal and a1, a2 its contact-angle axes (both angles 0, or
// no contact angles: u = d). For the SAH (d = x, a1 = y, a2 = z) this is sah.md's
// "rotate −90° about x, about z by tip1, +90° about x, about z by tip2".
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "reachgrasp/free_wrist.hpp"
#include "reachgrasp/hand.hpp"

namespace urdf {
class ModelInterface;  // urdfdom's
}

namespace reachgrasp::urdf_hand {

// What the experiment says about the hand beyond its URDF (the [hand] keys, parsed).
struct Spec {
  std::string urdf;                     // the file (resolved)
  double scale = 1.0;                   // object units per URDF length unit
  std::vector<std::string> fingers;     // names, finger order
  std::vector<std::string> tip_links;   // one per finger
  // A fingertip in its tip link: the sphere's radius (URDF units; 0: the tip link's own
  // collision sphere, centre and radius) and centre, the contact direction at zero contact
  // angles, and the contact angles' axes and ranges.
  struct Tip {
    double radius = 0.0;
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
    bool contact_angles = false;
    Eigen::Vector3d angle_axes[2] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};  // unit
    double angle_limits[2][2] = {{0.0, 0.0}, {0.0, 0.0}};  // rad, lower <= upper
  };
  std::vector<Tip> tips = {Tip{}};  // one shared by every finger, or one per finger
  std::vector<std::string> ignore_collision;            // links whose collision geometry is left out
  // A mesh whose hull has more vertices is a polytope of at most this many holding it
  // (FclConvexBody::holding_polytope_of); 0: the hull whatever its size.
  std::size_t hull_vertices = 256;
  // A <cylinder> as the prism of 32 sides that holds it (a disc stays a disc),
  // or as the capsule over its axis (half-spheres beyond its ends: hands/sah's phalanges).
  bool exact_cylinders = true;
  std::optional<Eigen::Isometry3d> wrist;               // fixed object-from-root (object units)
  // Couplings a URDF does not state, or in place of its <mimic>: joint = multiplier ·
  // master + offset (offset in degrees for a revolute joint, URDF units for a prismatic one).
  struct Couple {
    std::string joint, master;
    double multiplier = 1.0, offset = 0.0;
  };
  std::vector<Couple> couplings;
  // Starting joint values in variable order, degrees for revolute and continuous joints
  // and URDF units for prismatic ones; empty: derived from the ranges.
  std::vector<Eigen::VectorXd> postures;
};

class Model {
 public:
  // Throws std::runtime_error with a message naming the file and the element at fault.
  explicit Model(const Spec& spec);

  std::size_t finger_count() const { return fingers_.size(); }
  const std::vector<std::string>& finger_names() const { return finger_names_; }
  std::size_t variable_count() const { return variable_count_; }
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const;
  const std::vector<std::string>& joint_names() const { return variable_names_; }
  // q's entries by name and unit (the VARIABLE LAYOUT), and what the spec set about the
  // model in sentences (Hand::variable_names, Hand::model_notes).
  std::vector<std::string> variable_names() const;
  std::vector<std::string> notes() const;

  void forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const;
  const std::vector<CollisionBody>& collision_bodies() const { return body_specs_; }
  Articulation articulation() const;
  void body_poses(const Eigen::VectorXd& q, BodyPoses& out, bool with_jacobian) const;
  HandConfiguration describe(const Eigen::VectorXd& q) const;
  // The postures (spec's, or derived: mid-range and 15 configurations spread over the
  // joint ranges) each with the wrist that best fits its fingertips to the targets, best
  // first.
  std::vector<Eigen::VectorXd> starting_postures(const ContactTargets& targets) const;

 private:
  enum class JointType { fixed, revolute, prismatic };
  struct Joint {
    std::string name;
    JointType type = JointType::fixed;
    int parent = -1, child = -1;   // links
    Eigen::Isometry3d origin;      // parent link -> joint frame (object units)
    Eigen::Vector3d axis;          // unit, joint frame
    int variable = -1;             // the q entry driving it (-1: fixed)
    double multiplier = 1.0, offset = 0.0;  // value = multiplier q[variable] + offset
    // Its own limits (rad, URDF units; infinite: continuous or unstated) and effort
    // (N·m, N; infinite: unstated).
    double lower = 0.0, upper = 0.0, effort = std::numeric_limits<double>::infinity();
  };
  struct Link {
    std::string name;
    int parent_joint = -1;
    std::vector<int> movable;  // the movable joints from the root to this link
  };
  struct Fingertip {
    int link = -1;
    Eigen::Vector3d centre;  // tip link frame, object units
    double radius = 0.0;     // object units
    Spec::Tip tip;           // its normal and contact angles
  };
  struct Body {
    int link = -1;
    Eigen::Vector3d a, b;       // link frame, object units
    Eigen::Matrix3d rotation;   // link-from-body (boxes)
  };
  // World frames of every link at q, and each movable joint's world axis and point.
  struct Frames {
    std::vector<Eigen::Isometry3d> links;
    std::vector<Eigen::Vector3d> axes, points;  // by joint
    Eigen::Matrix3d wrist_rotation;
    Eigen::Vector3d wrist_translation;
    EulerAxes wrist_axes;  // d R / d q[3+k] = [w_k]x R
  };

  void assign_variables(const urdf::ModelInterface& model, const Spec& spec, const std::string& where);
  void compute_frames(const Eigen::VectorXd& q, Frames& frames) const;
  // forward_kinematics and body_poses at frames computed already.
  void fingertips(const Eigen::VectorXd& q, const Frames& frames, FingertipKinematics& out, bool with_jacobian) const;
  void bodies(const Frames& frames, BodyPoses& out, bool with_jacobian) const;
  // Adds d x / dq of a point x fixed to `link` (world position x) into the 3 rows `rows`
  // (a matrix or a block of one).
  template <class Rows>
  void add_point_jacobian(const Frames& frames, int link, const Eigen::Vector3d& x, Rows&& rows) const;
  // Adds the angular velocity of `link` per unit of each variable into the 3 rows `rows`.
  template <class Rows>
  void add_angular_jacobian(const Frames& frames, int link, Rows&& rows) const;
  // The contact direction u of `tip` in its link's frame at contact angles (a, b), and
  // its derivatives.
  static void contact_direction(const Spec::Tip& tip, double a, double b, Eigen::Vector3d& u, Eigen::Vector3d* du_da,
                                Eigen::Vector3d* du_db);
  // Joint values (the variables between the wrist and the contact angles) -> q with the
  // wrist at identity and contact angles 0.
  Eigen::VectorXd with_joints(const Eigen::VectorXd& joints) const;
  void derive_postures();

  std::string file_;
  std::vector<Link> links_;     // parents before children (links_[0] the root)
  std::vector<Joint> joints_;
  std::vector<Fingertip> fingers_;
  std::vector<std::string> finger_names_;
  std::vector<std::string> variable_names_;  // the joint variables
  std::vector<bool> variable_is_angle_;      // ... each an angle (rad), or a length (URDF units)
  std::vector<std::pair<std::string, double>> frozen_;  // joints on no used chain, at their values
  std::vector<std::string> held_;  // mesh elements whose hull a smaller polytope holds, as notes say them
  std::vector<std::size_t> coupled_;         // joints that follow a variable they are not (by joints_ index)
  Eigen::VectorXd joint_lower_, joint_upper_;
  std::vector<Body> bodies_;
  std::vector<CollisionBody> body_specs_;
  std::optional<Eigen::Isometry3d> fixed_wrist_;
  std::size_t wrist_count_ = 6, joint_count_ = 0, variable_count_ = 0;
  bool contact_angles_ = false;
  double scale_ = 1.0;
  std::vector<Eigen::VectorXd> postures_;  // joint variables
};

}  // namespace reachgrasp::urdf_hand
