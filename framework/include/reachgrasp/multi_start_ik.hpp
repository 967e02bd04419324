#pragma once
// What the generic multi-start IK solvers share (the Ceres and NLopt plugins): the
// options max_iterations / starts / normal_weight, the list of starts, the fingertip
// residuals and their Jacobian, and the best-of-starts loop. A solver only adds its
// local solve from one start.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"

namespace reachgrasp {

// The residuals r of configuration q, per finger i: the 3 position errors q_i − p_i
// (fingertip minus contact, object units) and, when the hand has fingertip normals, the
// 3 normal errors w (ν_i − n_i) (outward fingertip normal minus inward surface normal,
// weighted by normal_weight), positions first. `residuals` has fingertip_residual_count()
// entries; if jacobian != nullptr it gets dr/dq, sized (residuals) x variable_count().
// `kinematics` is scratch. Throws std::logic_error if the hand gives data of the wrong
// size and std::domain_error if a residual is not finite.
Eigen::Index fingertip_residual_count(const Hand& hand, const ContactTargets& targets);
void fingertip_residuals(const Hand& hand, const ContactTargets& targets, const Eigen::VectorXd& q,
                         double normal_weight, Eigen::Ref<Eigen::VectorXd> residuals, Eigen::MatrixXd* jacobian,
                         FingertipKinematics& kinematics);

// A value of ‖r‖² below which R <= tolerance / 2 and every finger distance <=
// finger_tolerance / 2 (R <= sqrt(n) ‖r‖ and every finger distance <= ‖r‖).
double squared_residual_goal(const IkRequest& request);

// Multi-start: the warm start (clamped into the bounds), then the hand's starting
// postures (up to `starts`, clamped). It stops at the first start whose fingertips reach
// their targets as the framework grades it (R from the positions only,
// IkRequest::reached) and otherwise returns the configuration of smallest R over the
// starts. `iterations` is summed over the starts tried.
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
  };

  // Adds max_iterations, starts and normal_weight.
  void declare_options(boost::program_options::options_description& options) override;
  std::optional<OptionProblem> validate() const override;
  std::string capabilities() const override;
  // Any hand with variables and fingers.
  Capability supports(const Hand& hand) const override;

 protected:
  // The default of max_iterations and what it counts ("... per start, at most (>= 1)").
  MultiStartIkSolver(int max_iterations, std::string max_iterations_description);

  // One local solve from `start` (size variable_count(), within the bounds). It may
  // throw; the solve then fails.
  virtual LocalResult solve_from(const Hand& hand, const IkRequest& request, const Eigen::VectorXd& start,
                                 const Bounds& bounds) const = 0;
  // Put before "best of ..." in the message (e.g. the algorithm). Default: nothing.
  virtual std::string message_prefix() const { return {}; }

  IkResult do_solve(const Hand& hand, const IkRequest& request) const final;

  int max_iterations() const { return max_iterations_; }
  double normal_weight() const { return normal_weight_; }

 private:
  int max_iterations_;
  int starts_ = 0;
  double normal_weight_ = 10.0;
  std::string max_iterations_description_;
};

}  // namespace reachgrasp
