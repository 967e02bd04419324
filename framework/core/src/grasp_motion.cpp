#include "reachgrasp/grasp_motion.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Cholesky>

#include "reachgrasp/grip.hpp"
#include "reachgrasp/search.hpp"

namespace reachgrasp {
namespace {

using Eigen::Index;

constexpr double kSqueezeFriction = 0.5;

// The variables the joints of `tree` are driven by.
std::vector<Index> joint_variables(const Articulation& tree) {
  std::vector<Index> variables;
  for (const ArticulatedJoint& joint : tree.joints)
    if (joint.actuated) variables.push_back(static_cast<Index>(joint.variable));
  std::sort(variables.begin(), variables.end());
  variables.erase(std::unique(variables.begin(), variables.end()), variables.end());
  return variables;
}

// Least squares x of A x = b, damped.
Eigen::VectorXd damped_solve(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  Eigen::MatrixXd gram = a * a.transpose();
  gram.diagonal().array() += 1e-9 * (gram.trace() / static_cast<double>(std::max<Index>(gram.rows(), 1)) + 1.0);
  return a.transpose() * gram.ldlt().solve(b);
}

// q moved so that fingertip i goes `distance` along normal i, in a few linearised steps.
Eigen::VectorXd move_fingertips(const Hand& hand, const std::vector<Index>& variables, Eigen::VectorXd q,
                                const FingerPoints& normals, double distance) {
  constexpr int kSteps = 4;
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  const Index n = normals.cols();
  const Eigen::VectorXd step = Eigen::Map<const Eigen::VectorXd>(normals.data(), 3 * n) * (distance / kSteps);
  FingertipKinematics kinematics;
  for (int s = 0; s < kSteps; ++s) {
    hand.forward_kinematics(q, kinematics, true);
    // Variables on a bound in the direction they would go are left out, and the step
    // solved again without them.
    std::vector<Index> free = variables;
    while (!free.empty()) {
      Eigen::MatrixXd jacobian(3 * n, static_cast<Index>(free.size()));
      for (std::size_t k = 0; k < free.size(); ++k) jacobian.col(static_cast<Index>(k)) = kinematics.position_jacobian.col(free[k]);
      const Eigen::VectorXd delta = damped_solve(jacobian, step);
      std::vector<Index> kept;
      for (std::size_t k = 0; k < free.size(); ++k) {
        const Index v = free[k];
        const double to = q[v] + delta[static_cast<Index>(k)];
        if (!((to > upper[v] && q[v] >= upper[v]) || (to < lower[v] && q[v] <= lower[v]))) kept.push_back(v);
      }
      if (kept.size() == free.size()) {
        for (std::size_t k = 0; k < free.size(); ++k)
          q[free[k]] = std::clamp(q[free[k]] + delta[static_cast<Index>(k)], lower[free[k]], upper[free[k]]);
        break;
      }
      free = std::move(kept);
    }
  }
  return q;
}

// A joint's generalised force (N·mm per unit of its value, as Jᵀ f of forces in N and
// lengths in mm gives it) per N·m of torque (revolute) or N of force (prismatic).
double generalised_per_torque(const ArticulatedJoint& joint) {
  return joint.type == ArticulatedJoint::Type::revolute ? 1e3 : joint.unit;
}

// A joint's servo stiffness per unit of its value (N·m/rad, or N per unit of a prismatic
// joint's value: its travel is `unit` mm a unit).
double servo_gain(const ArticulatedJoint& joint, const MotionOptions& options) {
  return joint.type == ArticulatedJoint::Type::revolute ? options.stiffness
                                                        : options.slide_stiffness * 1e-3 * joint.unit;
}

}  // namespace

GraspMotion plan_motion(const Hand& hand, const Articulation& tree, const Eigen::VectorXd& q,
                        const ContactSurface& surface, const Grasp& grasp, const FrictionModel& friction,
                        const MotionOptions& options) {
  const ContactTargets targets = contact_targets(surface, grasp);
  const Index n = targets.normals.cols();
  const std::vector<Index> variables = joint_variables(tree);
  GraspMotion motion;
  motion.grasp = motion.squeeze = q;
  motion.pregrasp = move_fingertips(hand, variables, q, targets.normals, -options.pregrasp);
  FingertipKinematics at_pregrasp, at_grasp;
  hand.forward_kinematics(motion.pregrasp, at_pregrasp, false);
  hand.forward_kinematics(q, at_grasp, true);
  for (Index i = 0; i < n; ++i)  // how far back along the inward normal
    motion.retreat.push_back(targets.normals.col(i).dot(at_grasp.positions.col(i) - at_pregrasp.positions.col(i)));

  // The squeeze's forces within a shrunk cone where they can (kSqueezeFriction of μ): the
  // least internal force lies on the cones' edges, where any disturbance slips.
  FrictionModel inner = friction;
  inner.mu *= kSqueezeFriction;
  inner.torsion *= kSqueezeFriction;
  GripForces squeeze = least_grip(surface, grasp, inner, TaskWrench::Zero(), options.press);
  if (!squeeze.feasible) squeeze = least_grip(surface, grasp, friction, TaskWrench::Zero(), options.press);
  motion.feasible = squeeze.feasible;
  motion.forces = squeeze.forces;
  motion.torques = joint_torques(hand, tree, q, squeeze.forces);
  motion.pressing.assign(static_cast<std::size_t>(n), 0.0);
  if (!squeeze.feasible) return motion;
  // Targets: from the configuration that takes each fingertip onto its contact (the grasp
  // leaves it within finger_tolerance), τ / K further for each actuated joint's variable,
  // within the bounds; then the torques those targets still give, and the fingertip forces
  // that best make them.
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  {
    Eigen::MatrixXd jacobian(3 * n, static_cast<Index>(variables.size()));
    for (std::size_t k = 0; k < variables.size(); ++k)
      jacobian.col(static_cast<Index>(k)) = at_grasp.position_jacobian.col(variables[k]);
    const Eigen::Matrix3Xd gap = targets.points - at_grasp.positions;
    const Eigen::VectorXd onto = damped_solve(jacobian, Eigen::Map<const Eigen::VectorXd>(gap.data(), 3 * n));
    for (std::size_t k = 0; k < variables.size(); ++k)
      motion.squeeze[variables[k]] = std::clamp(q[variables[k]] + onto[static_cast<Index>(k)], lower[variables[k]],
                                                upper[variables[k]]);
  }
  const Eigen::VectorXd touching = motion.squeeze;
  Eigen::VectorXd held = Eigen::VectorXd::Zero(q.size());  // N·mm per unit of each variable
  for (std::size_t j = 0; j < tree.joints.size(); ++j) {
    const ArticulatedJoint& joint = tree.joints[j];
    if (!joint.actuated) continue;
    const auto v = static_cast<Index>(joint.variable);
    const double gain = servo_gain(joint, options);
    motion.squeeze[v] = std::clamp(touching[v] + motion.torques[static_cast<Index>(j)] / gain, lower[v], upper[v]);
    held[v] = gain * (motion.squeeze[v] - touching[v]) * generalised_per_torque(joint);
  }
  const Eigen::VectorXd given = damped_solve(at_grasp.position_jacobian.transpose(), held);
  for (Index i = 0; i < n; ++i) {
    const Eigen::Vector3d normal = targets.normals.col(i);
    motion.pressing[static_cast<std::size_t>(i)] = normal.dot(given.segment<3>(3 * i)) / normal.dot(squeeze.forces.col(i));
  }
  return motion;
}

Eigen::VectorXd joint_torques(const Hand& hand, const Articulation& tree, const Eigen::VectorXd& q,
                              const Eigen::Matrix3Xd& forces) {
  FingertipKinematics kinematics;
  hand.forward_kinematics(q, kinematics, true);
  const Eigen::Map<const Eigen::VectorXd> stacked(forces.data(), forces.size());
  const Eigen::VectorXd generalised = kinematics.position_jacobian.transpose() * stacked;  // N·mm per unit of q
  Eigen::VectorXd torques = Eigen::VectorXd::Zero(static_cast<Index>(tree.joints.size()));
  for (std::size_t j = 0; j < tree.joints.size(); ++j) {
    const ArticulatedJoint& joint = tree.joints[j];
    if (!joint.actuated) continue;
    torques[static_cast<Index>(j)] = generalised[static_cast<Index>(joint.variable)] / generalised_per_torque(joint);
  }
  return torques;
}

}  // namespace reachgrasp
