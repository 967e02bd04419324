#pragma once
// The grasp as a motion (issue 32): the pregrasp the fingers close from, the grasp, and the
// squeeze, joint targets a position-controlled hand of stated stiffness holds so that its
// fingertips press the object with balanced forces; and the joint torques that contact
// forces ask of the hand.

#include <vector>

#include <Eigen/Core>

#include "reachgrasp/articulation.hpp"
#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

struct MotionOptions {
  double stiffness = 5.0;          // each revolute joint's servo gain (N·m/rad, > 0)
  double slide_stiffness = 5000.0;  // each prismatic joint's (N/m, > 0)
  double press = 1.0;              // the squeeze's least normal force at every contact (N, > 0)
  double pregrasp = 20.0;          // how far the pregrasp opens each fingertip back (object units, >= 0)
};

struct GraspMotion {
  Eigen::VectorXd pregrasp, grasp, squeeze;  // configurations q (the wrist where the grasp has it)
  // The squeeze's contact forces (3 x fingers, N, on the object, object frame): the least
  // internal force (balanced) with every normal force at least MotionOptions::press, within
  // half the friction model's cones (μ and torsion halved) where it can be, else within
  // them; not feasible where none exists.
  bool feasible = false;
  Eigen::Matrix3Xd forces;
  Eigen::VectorXd torques;  // what they ask of tree.joints (joint_torques)
  // Per finger, the share of its squeeze force along the normal that the targets, held
  // within the joints' limits, still give (1: all of it; about 0: the joints that would
  // push it are on their limits), and how far the pregrasp holds the fingertip out along
  // the normal (object units).
  std::vector<double> pressing, retreat;
};

// The squeeze: each actuated joint's target is its value where the fingertips are on their
// contacts (a damped least-squares step from the grasp, which leaves them within
// finger_tolerance) plus its torque over its stiffness (τ = K (target − q) holds the
// forces once the fingertips stall on the object), clamped to its limits. The pregrasp: damped least squares on the fingertips' Jacobian in
// a few steps, each variable within its bounds. The wrist and contact angles stay.
GraspMotion plan_motion(const Hand& hand, const Articulation& tree, const Eigen::VectorXd& q,
                        const ContactSurface& surface, const Grasp& grasp, const FrictionModel& friction,
                        const MotionOptions& options);

// The torque (N·m) or force (N) each actuated joint of `tree` must exert, in tree.joints
// order (0 for a joint that follows another: its actuated joint carries it), to hold the
// fingertip forces `forces` (3 x fingers, N, on the object, object frame; lengths in mm)
// at q: τ = Σ Jᵢᵀ fᵢ.
Eigen::VectorXd joint_torques(const Hand& hand, const Articulation& tree, const Eigen::VectorXd& q,
                              const Eigen::Matrix3Xd& forces);

}  // namespace reachgrasp
