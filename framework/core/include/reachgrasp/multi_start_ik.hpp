#pragma once
// What the generic multi-start IK solvers share (the Ceres and NLopt plugins): the
// options max_iterations / starts, the list of starts and the best-of-starts loop. A
// solver only adds its local solve from one start, minimising the residuals of the
// request's Reachability (positions as the objective, the other checks as hinges).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"

namespace reachgrasp {

// Multi-start: the warm start (clamped into the bounds), then the hand's starting
// postures (up to `starts`, clamped). It stops at the first start whose configuration
// is reachable as the framework grades it (Reachability::evaluate) and otherwise
// returns the configuration of smallest merit (R + violation) over the starts.
// `iterations` is summed over the starts tried.
class MultiStartIkSolver : public IkSolver {
 public:
  struct Bounds {
    Eigen::VectorXd lower;
    Eigen::VectorXd upper;
  };
  // What a local solve from one start gives.
  struct LocalResult {
    Eigen::VectorXd variables;  // the configuration to grade (within the bounds)
    int iterations = 0;
    std::string termination;    // shown in the message of the result
    // Reachability::evaluate of `variables` when the local solve has already asked for it
    // (then not asked again).
    std::optional<ReachReport> grade;
  };

  std::string capabilities() const override;
  // Any hand with variables and fingers.
  Capability supports(const Hand& hand) const override;

 protected:
  // Adds the options max_iterations (its default, and what it counts: "... per start, at
  // most (>= 1)") and starts.
  MultiStartIkSolver(int max_iterations, std::string max_iterations_description);

  // One local solve from `start` (size variable_count(), within the bounds). It may
  // throw; the solve then fails.
  virtual LocalResult solve_from(const Hand& hand, const IkRequest& request, const Eigen::VectorXd& start,
                                 const Bounds& bounds) const = 0;
  // Put before "best of ..." in the message (e.g. the algorithm). Default: nothing.
  virtual std::string message_prefix() const { return {}; }

  IkResult do_solve(const Hand& hand, const IkRequest& request) const final;

  int max_iterations() const { return max_iterations_; }

 private:
  int max_iterations_;
  // The warm start (a walk's parent grasp's configuration) and the hand's first 4
  // postures: trying every posture at every grasp cost the SAH 12 solves an evaluation on
  // the YCB scans, and found fewer grasps in 10 s.
  int starts_ = 4;
};

}  // namespace reachgrasp
