#pragma once
// Whether a hand configuration executes a grasp: the reachability criterion of DESIGN
// §1.5, its per-finger report, and the residuals a least-squares IK minimises to meet it.

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "reachgrasp/grasp.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {

class Solid;         // solid.hpp
class SupportPlane;  // support_plane.hpp

// The criterion's keys ([search] section). Lengths are in object units.
struct ReachCriterion {
  double reach_tolerance = 1e-6;  // R = Σ_i ‖p_i − q_i‖ <= this (paper eq. 1), finite, >= 0
  double finger_tolerance = std::numeric_limits<double>::infinity();  // each ‖p_i − q_i‖ <= this, > 0
  // Angle between a fingertip's outward normal and the object's inward normal at its
  // contact, degrees in (0, 180]. The default 8.6° = 2 asin(1.5 / 20) is the angle at
  // which the SAH's 10 mm sphere, touching its contact, has its centre 1.5 mm off the
  // authors' second target p − r n.
  double normal_tolerance_deg = 8.6;
  double penetration_tolerance = 1.0;  // depth of a fingertip body in the object, finite, >= 0
  // Each check can be switched off for studies (the paper's experiments keep them on).
  bool check_normal = true;
  bool check_penetration = true;
  bool check_fingertip_collision = true;
  bool check_hand_object = true;
  bool check_hand_self = true;
  bool check_environment = true;

  // The first field out of range: its key and what is expected (as Plugin::validate()).
  std::optional<OptionProblem> problem() const;
};

// The outcome of one check.
enum class CheckStatus {
  pass,
  fail,
  not_applicable,  // the hand has no normals / no bodies, or the object no solid
  off,             // switched off in the criterion
};
const char* to_string(CheckStatus status);

// What one finger's fingertip does at its contact (NaN where it does not apply).
struct FingerReach {
  double distance = std::numeric_limits<double>::quiet_NaN();          // ‖p_i − q_i‖
  double normal_angle_deg = std::numeric_limits<double>::quiet_NaN();  // fingertip normal vs inward normal
  double centre_distance = std::numeric_limits<double>::quiet_NaN();   // sphere tip: ‖c_i − (p_i − r n_i)‖
  double penetration = std::numeric_limits<double>::quiet_NaN();       // fingertip depth in the object (<= 0: outside)
  double object_clearance = std::numeric_limits<double>::quiet_NaN();  // the finger's other bodies to the object
  double finger_clearance = std::numeric_limits<double>::quiet_NaN();  // the finger's bodies to other fingers' bodies
  bool failed = false;  // one of the checks that are on fails at this finger
};

// The checks of DESIGN §1.5 on one configuration, each reported on its own.
struct ReachReport {
  std::size_t finger_count = 0;
  std::array<FingerReach, kMaxFingers> fingers{};
  double cost = std::numeric_limits<double>::infinity();  // R = Σ distances (paper eq. 1)

  CheckStatus distance = CheckStatus::fail;  // 1. R <= reach_tolerance, each distance <= finger_tolerance
  // 2. Each fingertip normal within normal_tolerance of the inward normal and, for a
  // sphere tip, its centre within finger_tolerance of p − r n (the authors' second target).
  CheckStatus normal = CheckStatus::not_applicable;
  CheckStatus penetration = CheckStatus::not_applicable;          // 3. fingertips in the object
  CheckStatus fingertip_collision = CheckStatus::not_applicable;  // 4. fingertips intersecting each other
  CheckStatus hand_object = CheckStatus::not_applicable;          // 5. links or palm intersecting the object
  CheckStatus hand_self = CheckStatus::not_applicable;            // 6. a finger's bodies intersecting another's
  CheckStatus environment = CheckStatus::not_applicable;          // 7. bodies (or, without, fingertips) below the support plane
  double palm_clearance = std::numeric_limits<double>::quiet_NaN();         // palm bodies to the object
  double hand_object_clearance = std::numeric_limits<double>::quiet_NaN();  // links and palm to the object
  double hand_self_clearance = std::numeric_limits<double>::quiet_NaN();    // between bodies of different fingers
  double environment_clearance = std::numeric_limits<double>::quiet_NaN();  // every body (fingertip) above the plane

  // How far the configuration is from meeting checks 2–6, object units, >= 0; 0 exactly
  // when none fails. The excess of each failed quantity over its tolerance, summed: a
  // centre distance, a depth or a negative clearance as it is; an angle as the arc it
  // moves a point at the fingertip's radius (1 object unit for a tip without a body).
  double violation = 0.0;

  bool reachable() const { return distance == CheckStatus::pass && feasible(); }
  bool feasible() const;  // checks 2–7 pass or do not apply
  double max_distance() const;
  // The names of the failed checks, ", "-separated ("" if none).
  std::string failures() const;
};

// Scratch space of Reachability's calls (one per thread; reused without allocating).
struct ReachWorkspace {
  FingertipKinematics kinematics;
  BodyPoses bodies;
  std::vector<Eigen::Vector4d> bounding_spheres;  // per body: centre, radius (residuals' pruning)
};

// The criterion applied to one hand on one object. Immutable after construction and
// thread-safe; hand, solid and support must outlive it. `solid` may be null (no object
// solid: checks 3 and 5 do not apply), `support` too (no environment: check 7 does not). Where the solid has a guide (Solid::guide: MeshSolid's
// distance grid), the residuals and the checks of a configuration use it, and a
// configuration that passes every check is judged again by the solid itself: what is
// reported reachable is the solid's verdict, the measures of one that is not are the
// guide's.
class Reachability {
 public:
  // Throws std::logic_error if the hand's bodies are malformed (a finger with no or two
  // fingertip bodies, a fingertip that is not a sphere).
  Reachability(const Hand& hand, const Solid* solid, ReachCriterion criterion, const SupportPlane* support = nullptr);

  const Hand& hand() const { return hand_; }
  const Solid* solid() const { return solid_; }
  const SupportPlane* support() const { return support_; }
  const ReachCriterion& criterion() const { return criterion_; }
  const std::vector<CollisionBody>& bodies() const { return bodies_; }
  // The radius of finger i's fingertip body (0 without bodies).
  double fingertip_radius(std::size_t finger) const;

  // Asks the hand once for its kinematics and, with bodies, its body poses, with their
  // Jacobians, at the origin held in its bounds. A hand that gives data of the wrong size
  // breaks its contract at every configuration: this throws the PluginError of its entry
  // point, where inside a solver it would only fail each start (every cost infinite) and a
  // walk would go on without naming it. The search and `check` ask before any IK.
  void check_kinematics() const;

  // Every check on configuration q (size variable_count()) for `targets`. Throws
  // std::logic_error when the hand gives data of the wrong size.
  ReachReport evaluate(const ContactTargets& targets, const Eigen::VectorXd& q, ReachWorkspace& workspace) const;
  ReachReport evaluate(const ContactTargets& targets, const Eigen::VectorXd& q) const;

  // Whether fingertips can touch these contacts at once: distinct contact points and, for
  // sphere tips, spheres tangent at their contacts (centres p_i − r_i n_i) that do not
  // intersect; with a support plane, each such sphere (a point tip: its contact) at least
  // the plane's clearance above it. That excludes the underside of an object on a table,
  // and every contact too near the table for the fingertip, whatever its friction cone.
  // If not, *why names the fingers.
  bool contacts_compatible(const ContactTargets& targets, std::string* why = nullptr) const;
  // The lowest point of finger i's fingertip touching `point` (inward normal `normal`),
  // above the support plane less its clearance: >= 0 where the finger may touch it (+inf
  // without a support plane).
  double support_margin(std::size_t finger, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const;

  // Least-squares residuals for an IK. The objective: per finger the 3 position errors
  // q_i − p_i (object units) and, for a hand with normals, the 3 errors of the authors'
  // second target, (q_i − r_i ν_i) − (p_i − r_i n_i) (for a sphere tip, its centre
  // against p − r n; r_i the tip radius, or 1 without a body). Then the constraints as hinges, zero exactly when the
  // constraint holds tightened by a margin, so that they never pull against the positions
  // there and the small give of a penalty stays within the tolerance the check applies:
  // per finger 3 normal residuals, kConstraintWeight · r_i · (e − chord ê) when
  // ‖e‖ > chord (e = ν_i − n_i, chord that of half normal_tolerance, r_i the tip radius
  // or 1); then kConstraintWeight · max(0, g) for each fingertip depth beyond
  // ½ penetration_tolerance, each link or palm clearance to the object below
  // ½ penetration_tolerance, each clearance between fingers' bodies below it, and each
  // body's height above the support plane below it. Only
  // checks that are on and apply get residuals. `residuals` has residual_count() entries; with jacobian != nullptr it
  // gets d residuals / dq (residual_count() x variable_count()). Throws std::logic_error
  // on data of the wrong size, std::domain_error on non-finite kinematics.
  Eigen::Index residual_count() const { return residual_count_; }
  // The leading residuals that are the objective (3 or 6 per finger); every later one is
  // a hinge, whose Jacobian row is zero wherever the residual is.
  Eigen::Index objective_count() const { return objective_count_; }
  void residuals(const ContactTargets& targets, const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> residuals,
                 Eigen::MatrixXd* jacobian, ReachWorkspace& workspace) const;
  // A value of ‖r‖² below which R <= reach_tolerance / 2 and every finger distance <=
  // finger_tolerance / 2 (R <= sqrt(n) ‖r‖, each distance <= ‖r‖), and every hinge is
  // below constraint_weight times a negligible excess.
  double squared_residual_goal(std::size_t fingers) const;
  // Check 1 (R <= reach_tolerance, each finger distance <= finger_tolerance) read from
  // residuals already computed: their leading 3 per finger are the position errors.
  bool residuals_meet_distances(const Eigen::VectorXd& residuals) const;

  static constexpr double kConstraintWeight = 10.0;  // per object unit (angles: per unit of arc)

 private:
  struct BodyPair {
    std::size_t first, second;
  };
  void validate_bodies();
  // Checks 3 and 5 by `solid` (the solid or its guide) into the report's fingers and
  // clearances: whether every fingertip is within its depth tolerance, whether every other
  // body is clear, and their violation.
  struct ObjectChecks {
    bool depth_ok = true, clear = true;
    double violation = 0.0;
  };
  ObjectChecks measure_object(const Solid& solid, const std::vector<BodyPose>& poses,
                              const std::vector<Eigen::Vector4d>& spheres, ReachReport& report) const;
  // Finger i's tip radius, or 1 object unit for a tip without a body: the length that
  // turns a normal error into a distance.
  double tip_lever(std::size_t finger) const;

  const Hand& hand_;
  const Solid* solid_;
  ReachCriterion criterion_;
  const SupportPlane* support_;
  std::vector<CollisionBody> bodies_;
  std::vector<std::ptrdiff_t> fingertip_body_;  // per finger, index into bodies_ (-1: none)
  std::vector<BodyPair> fingertip_pairs_;       // check 4
  std::vector<BodyPair> finger_pairs_;          // check 6 (bodies of different fingers, not both tips)
  bool normals_ = false;
  Eigen::Index residual_count_ = 0;
  Eigen::Index objective_count_ = 0;
};

}  // namespace reachgrasp
