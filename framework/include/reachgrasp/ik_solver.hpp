#pragma once
// The inverse-kinematics plugin interface and the reachability cost (DESIGN §1.5).

#include <cstddef>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

enum class IkStatus {
  solved,       // every fingertip within tolerance of its target: cost <= tolerance
  approximate,  // the closest configuration found, cost > tolerance
  failed,       // the solver could not produce a configuration (message says why)
};
const char* to_string(IkStatus status);

using FingerDistances = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxFingers, 1>;

struct IkRequest {
  ContactTargets targets;
  const Eigen::VectorXd* warm_start = nullptr;  // a configuration to start from, if any
  double tolerance = 1e-6;  // reach tolerance on the cost R, object units, >= 0
  double finger_tolerance = std::numeric_limits<double>::infinity();  // on each ‖p_i − q_i‖, object units

  // Whether fingertips this far from their contacts reach them: R <= tolerance and every
  // distance <= finger_tolerance. The framework grades every solver with this.
  bool reached(const Eigen::Ref<const Eigen::VectorXd>& finger_distance) const {
    return finger_distance.sum() <= tolerance && finger_distance.maxCoeff() <= finger_tolerance;
  }
};

struct IkResult {
  IkStatus status = IkStatus::failed;
  Eigen::VectorXd variables;     // the configuration found (the closest one if not solved)
  FingerDistances finger_distance;  // ‖p_i − q_i‖ per finger, object units
  double cost = 0.0;             // R = Σ finger_distance (paper eq. 1); +inf when failed
  int iterations = 0;            // solver iterations, summed over starts
  int starts = 1;                // local solves run (multi-start solvers: starts tried)
  std::string message;
};

// Puts the fingertips of a hand on contact points. The cost and the status are
// computed by the framework from the hand's forward kinematics of the returned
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
