#pragma once
// The inverse-kinematics plugin interface and the reachability cost (DESIGN §1.5).

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/stop_token.hpp"

namespace reachgrasp {

enum class IkStatus {
  solved,       // the configuration passes every check of the criterion (reachable)
  approximate,  // the closest configuration found; some check fails (reach says which)
  failed,       // the solver could not produce a configuration (message says why)
};
const char* to_string(IkStatus status);

struct IkRequest {
  ContactTargets targets;
  const Eigen::VectorXd* warm_start = nullptr;  // a configuration to start from, if any
  // The criterion the result is graded with and the residuals a least-squares solver
  // minimises (required; built once per hand and object).
  const Reachability* reachability = nullptr;
  // If set, the solve ends early once it asks to stop (a time limit or an interrupt),
  // returning the best configuration so far.
  const StopToken* stop = nullptr;

  bool stop_requested() const { return stop != nullptr && stop->stop_requested(); }
};

struct IkResult {
  IkStatus status = IkStatus::failed;
  Eigen::VectorXd variables;     // the configuration found (the closest one if not solved)
  ReachReport reach;             // every check of the criterion on `variables` (framework's grade)
  double cost = 0.0;             // R = Σ ‖p_i − q_i‖ (paper eq. 1) = reach.cost; +inf when failed
  int iterations = 0;            // solver iterations, summed over starts
  int starts = 1;                // local solves run (multi-start solvers: starts tried)
  std::string message;

  // What the walk orders grasps by: R plus how far the configuration is from meeting the
  // other checks (ReachReport::violation), object units; +inf when failed.
  double merit() const { return cost + reach.violation; }
};

// Puts the fingertips of a hand on contact points. The cost, the checks and the status
// are computed by the framework (Reachability::evaluate) from the returned
// configuration, so every solver is judged the same way.
class IkSolver : public Plugin {
 public:
  static constexpr const char* kKind = "ik";
  ~IkSolver() override;

  // Whether this solver can work on `hand`. Default: yes.
  virtual Capability supports(const Hand& hand) const;

  // Never throws: plugin exceptions become a failed result with their message.
  IkResult solve(const Hand& hand, const IkRequest& request) const;

 protected:
  // Fill at least `variables` (size hand.variable_count()), `iterations` and, if it
  // failed, status = failed and `message`.
  virtual IkResult do_solve(const Hand& hand, const IkRequest& request) const = 0;
};

}  // namespace reachgrasp
