#pragma once
// Force synthesis (issue 32, first part): the contact forces that resist a task wrench with
// the least grip, within the friction model the force-closure tests use (wrench.hpp: the
// linearised cones, and the torsion of soft fingers), as a linear programme (GLPK's simplex).

#include <vector>

#include <Eigen/Core>

#include "reachgrasp/contact_surface.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

// The external wrench on the object to be resisted: a force and a torque about the
// object's origin, in the object frame (e.g. its weight: (0, 0, -m g) at its centre).
using TaskWrench = Eigen::Matrix<double, 6, 1>;

struct GripForces {
  bool feasible = false;         // the contacts can resist the task within the model
  double grip = 0.0;             // the least sum of the contacts' normal forces that does
  Eigen::Matrix3Xd forces;       // 3 x n: each contact's force on the object, object frame
  Eigen::VectorXd torsion;       // n: each contact's torque about its normal (soft fingers; else 0)
};

// The non-negative combination of the grasp's primitive wrenches (primitive_wrenches with
// torque scale 1: forces as given, torques in force x length) that balances `task`,
// Σ w + task = 0, of the least grip, every contact's normal force at least `min_normal`
// (a zero task and min_normal > 0: the least squeeze, an internal force that presses every
// finger). Not feasible: the task is beyond the grasp (a grasp that is force closure
// resists every task). std::invalid_argument for a grasp not on the surface or a friction
// model out of range (as primitive_wrenches).
GripForces least_grip(const ContactSurface& surface, const Grasp& grasp, const FrictionModel& friction,
                      const TaskWrench& task, double min_normal = 0.0);

// The least grip against a weight `weight` (N) at the object's origin in each of +x, -x,
// +y, -y, +z, -z, in that order, with its load.
struct DirectedGrip {
  TaskWrench load;
  GripForces grip;
};
std::vector<DirectedGrip> weight_grips(const ContactSurface& surface, const Grasp& grasp,
                                       const FrictionModel& friction, double weight);

}  // namespace reachgrasp
