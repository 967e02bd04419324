#include "reachgrasp/hold.hpp"

#include <algorithm>

#include "reachgrasp/grip.hpp"
#include "reachgrasp/problem.hpp"

namespace reachgrasp {

std::optional<HoldPlan> plan_hold(const Experiment& experiment, const Grasp& grasp, const Eigen::VectorXd& q) {
  const GraspProblem& problem = *experiment.problem;
  if (problem.planar() || !problem.mesh()) return std::nullopt;
  std::optional<Articulation> tree = experiment.hand->articulation();
  if (!tree) return std::nullopt;
  const TaskOptions& task = experiment.task;
  const double mu = problem.friction().mu;
  MotionOptions options;
  options.stiffness = task.stiffness;
  options.slide_stiffness = task.slide_stiffness;
  // Every contact pressed at least as hard as the least grip against the weight, in any
  // direction, asks of any contact, [task] squeeze times (the weight over μ where no grip
  // holds a direction).
  double needed = 0.0;
  bool all = true;
  for (const DirectedGrip& d : weight_grips(problem.surface(), grasp, problem.friction(), task.weight())) {
    all = all && d.grip.feasible;
    for (Eigen::Index i = 0; d.grip.feasible && i < d.grip.forces.cols(); ++i)
      needed = std::max(needed, d.grip.forces.col(i).dot(problem.surface().normal(grasp[static_cast<std::size_t>(i)])));
  }
  if (!all || !(needed > 0.0)) needed = task.weight() / (mu > 0.0 ? mu : 1.0);
  options.press = task.squeeze * needed;
  options.pregrasp = task.pregrasp;
  HoldPlan plan{std::move(*tree), {}};
  plan.motion = plan_motion(*experiment.hand, plan.tree, q, problem.surface(), grasp, problem.friction(), options);
  return plan;
}

HoldReport validate_hold(const Experiment& experiment, const Validator& validator, const HoldPlan& plan) {
  HoldCase grasp;
  grasp.hand = experiment.hand.get();
  grasp.tree = plan.tree;
  grasp.grasp = plan.motion.grasp;
  grasp.targets = plan.motion.squeeze;
  grasp.pregrasp = plan.motion.pregrasp;
  grasp.mesh = experiment.problem->mesh();
  grasp.friction = experiment.problem->friction().mu;
  grasp.torsion = experiment.problem->friction().torsion;
  grasp.mass = experiment.task.mass;
  grasp.load = experiment.task.weight();
  grasp.stiffness = experiment.task.stiffness;
  grasp.slide_stiffness = experiment.task.slide_stiffness;
  return validator.judge(grasp);
}

std::optional<HoldReport> validate_found(const Experiment& experiment, const SearchResult& result) {
  if (result.status != SearchStatus::found || !experiment.validator) return std::nullopt;
  const std::optional<HoldPlan> plan = plan_hold(experiment, result.grasp, result.ik.variables);
  if (!plan) return std::nullopt;
  return validate_hold(experiment, *experiment.validator, *plan);
}

}  // namespace reachgrasp
