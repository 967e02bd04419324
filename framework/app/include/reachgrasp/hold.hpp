#pragma once
// Whether a found grasp holds (issue 32): its motion (pregrasp, grasp, squeeze) planned for
// the experiment's hand, and a validator's judgement of it.

#include <optional>

#include <Eigen/Core>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/grasp_motion.hpp"

namespace reachgrasp {

struct HoldPlan {
  Articulation tree;
  GraspMotion motion;  // for [task] squeeze, stiffness and pregrasp
};

// The plan of a 3-D grasp (contacts in finger order) at the hand's configuration q, or
// none: a planar object, or a hand without articulation.
std::optional<HoldPlan> plan_hold(const Experiment& experiment, const Grasp& grasp, const Eigen::VectorXd& q);

// The validator's judgement of the plan, the object and [task] as the experiment has them.
HoldReport validate_hold(const Experiment& experiment, const Validator& validator, const HoldPlan& plan);

// The [validate] plugin's judgement of a search's found grasp; none without the plugin, a
// grasp, or a plan (plan_hold).
std::optional<HoldReport> validate_found(const Experiment& experiment, const SearchResult& result);

}  // namespace reachgrasp
