// Generic inverse kinematics by bounded nonlinear least squares (Ceres Solver).
//
// Residuals: those of the request's Reachability. Per finger the 3 position errors
// q_i − p_i (fingertip minus contact, object units: the objective), then one hinge per
// other check of the criterion (normal angle, fingertip depth, clearances), zero exactly
// when that check holds with a margin. One parameter block holds every variable of the
// hand, with the hand's finite bounds; the Jacobian is the hand's analytic one.
//
// Bounds. Ceres keeps a bounded parameter in its box by projecting each
// Levenberg–Marquardt step, which stalls when variables sit on a bound that the step
// would cross (the step of the others is computed as if those could move, and the trust
// region shrinks to nothing): alone, it solved ~5 % of reachable SAH round trips. So the
// solve is an active-set loop around Ceres. Variables on a bound whose gradient or
// Gauss–Newton step points out of the box are held (their Jacobian column is zero, so
// LM leaves them and computes the others' step exactly); a Ceres solve runs until it
// converges, reaches the cost goal, or a free variable lands on a bound; then the held
// set is recomputed there and the next solve goes on with the trust region the last one
// ended with. A start ends at a point where the held set is stable at convergence (a
// KKT point), at the goal, or when its iterations are spent.
//
// Each start also stops once ½‖r‖² is below a goal that guarantees R <= reach_tolerance
// / 2 and every finger distance <= finger_tolerance / 2.
//
// Multi-start (reachgrasp::MultiStartIkSolver, shared with the NLopt solver, as are the
// options max_iterations / starts): the warm start (clamped into the bounds), then the
// hand's starting postures. It stops at the first start whose configuration is reachable
// as the framework grades it (Reachability::evaluate) and otherwise returns the
// configuration of smallest merit (R + violation) over the starts. `iterations` counts
// LM iterations (not Ceres' iteration 0) over every round and start.
//
// Only this file includes Ceres (heavy headers).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/multi_start_ik.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::ContactTargets;
using reachgrasp::Hand;
using reachgrasp::Reachability;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The residuals and their Jacobian, for one solve (scratch buffers and the held set:
// not shared between calls). Held variables get a zero Jacobian column.
class ReachResiduals final : public ceres::CostFunction {
 public:
  ReachResiduals(const Reachability& reachability, const ContactTargets& targets)
      : reachability_(reachability),
        targets_(targets),
        variables_(static_cast<Eigen::Index>(reachability.hand().variable_count())),
        q_(variables_),
        held_(static_cast<std::size_t>(variables_), false) {
    set_num_residuals(static_cast<int>(reachability.residual_count()));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(variables_));
  }

  std::vector<bool>& held() { return held_; }
  // Whether an evaluation with the Jacobian failed since the last reset (it was then
  // given as zero, which ends the Ceres solve: Ceres logs an error for a failed one).
  bool jacobian_failed() const { return jacobian_failed_; }
  void reset() { jacobian_failed_ = false; }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    double* jacobian = jacobians != nullptr ? jacobians[0] : nullptr;
    if (evaluate(parameters[0], residuals, jacobian)) {
      if (jacobian != nullptr) {
        for (Eigen::Index k = 0; k < variables_; ++k)
          if (held_[static_cast<std::size_t>(k)])
            for (int r = 0; r < num_residuals(); ++r) jacobian[r * variables_ + k] = 0.0;
      }
      return true;
    }
    if (jacobian == nullptr) return false;  // a rejected step (no log)
    jacobian_failed_ = true;
    if (!evaluate(parameters[0], residuals, nullptr)) return false;
    std::fill(jacobian, jacobian + num_residuals() * variables_, 0.0);
    return true;
  }

  // Residuals and (if jacobian != nullptr) the full row-major Jacobian at q; false if
  // the hand threw or gave something not finite or of the wrong size.
  bool evaluate(const double* q, double* residuals, double* jacobian) const {
    try {
      q_ = Eigen::Map<const Eigen::VectorXd>(q, variables_);
      reachability_.residuals(targets_, q_, Eigen::Map<Eigen::VectorXd>(residuals, num_residuals()),
                              jacobian != nullptr ? &jacobian_ : nullptr, workspace_);
      if (jacobian != nullptr) {
        Eigen::Map<RowMajorMatrix> j(jacobian, num_residuals(), variables_);
        j = jacobian_;
        if (!j.allFinite()) return false;
      }
      return true;
    } catch (...) {
      return false;
    }
  }

 private:
  const Reachability& reachability_;
  const ContactTargets& targets_;
  Eigen::Index variables_;
  mutable Eigen::VectorXd q_;
  mutable reachgrasp::ReachWorkspace workspace_;
  mutable Eigen::MatrixXd jacobian_;
  std::vector<bool> held_;
  mutable bool jacobian_failed_ = false;
};

// Ends a Ceres solve once ½ ‖r‖² <= cost_goal, or once the free set should change: after
// a successful step, a free variable is on a bound (it reached one, or Ceres projected
// its step back onto the one it started on).
class StopCallback final : public ceres::IterationCallback {
 public:
  StopCallback(double cost_goal, const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
               const Eigen::VectorXd& upper, const reachgrasp::IkRequest& request)
      : cost_goal_(cost_goal), x_(x), lower_(lower), upper_(upper), request_(request) {}

  // Before each solve, with the held set of that solve.
  void arm(const std::vector<bool>& held) {
    held_ = held;
    reached_goal_ = free_set_changed_ = false;
  }
  bool reached_goal() const { return reached_goal_; }
  bool free_set_changed() const { return free_set_changed_; }

  bool fixed(Eigen::Index k) const { return lower_[k] >= upper_[k]; }
  // -1 on the lower bound, +1 on the upper, 0 off both (Ceres projects onto them exactly).
  int on_bound(Eigen::Index k) const { return x_[k] <= lower_[k] ? -1 : x_[k] >= upper_[k] ? 1 : 0; }

  bool stopped() const { return stopped_; }

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (request_.stop_requested()) {  // ends with the last successful step's x
      stopped_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (summary.cost <= cost_goal_) {
      reached_goal_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    if (summary.iteration == 0 || !summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    for (Eigen::Index k = 0; k < x_.size(); ++k)
      if (!held_[static_cast<std::size_t>(k)] && on_bound(k) != 0) {
        free_set_changed_ = true;
        return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
      }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  double cost_goal_;
  const Eigen::VectorXd& x_;  // the parameter block (updated every iteration)
  const Eigen::VectorXd& lower_;
  const Eigen::VectorXd& upper_;
  const reachgrasp::IkRequest& request_;
  std::vector<bool> held_;
  bool reached_goal_ = false;
  bool free_set_changed_ = false;
  bool stopped_ = false;
};

// The variables to hold on their bounds at x: those with equal bounds, those whose
// gradient points out of the box, and those whose Gauss–Newton step (lightly damped,
// over the free ones) does, added one pass at a time until the step of the free set
// keeps every free variable that is on a bound inside the box.
std::vector<bool> held_set(const RowMajorMatrix& jacobian, const Eigen::VectorXd& r, const StopCallback& bounds) {
  const Eigen::Index n = jacobian.cols();
  const Eigen::VectorXd gradient = jacobian.transpose() * r;
  std::vector<bool> held(static_cast<std::size_t>(n), false);
  std::vector<Eigen::Index> side(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k < n; ++k) {
    side[static_cast<std::size_t>(k)] = bounds.on_bound(k);
    const double outward = side[static_cast<std::size_t>(k)] * -gradient[k];  // > 0: −g leaves the box
    held[static_cast<std::size_t>(k)] = outward > 0.0 || bounds.fixed(k);
  }
  const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
  for (Eigen::Index pass = 0; pass < n; ++pass) {
    Eigen::MatrixXd a = normal;
    Eigen::VectorXd b = -gradient;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (!held[static_cast<std::size_t>(k)]) continue;
      a.row(k).setZero();
      a.col(k).setZero();
      a(k, k) = 1.0;
      b[k] = 0.0;
    }
    const double damping = 1e-9 * std::max(a.diagonal().maxCoeff(), 1e-300);
    a.diagonal().array() += damping;
    const Eigen::VectorXd step = a.ldlt().solve(b);
    bool changed = false;
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      if (!held[i] && side[i] != 0 && side[i] * step[k] > 0.0) held[i] = changed = true;
    }
    if (!changed) break;
  }
  return held;
}

class CeresIk final : public reachgrasp::MultiStartIkSolver {
  static constexpr double kInitialRadius = 1e4;  // Ceres' default

 public:
  CeresIk() : MultiStartIkSolver(100, "Levenberg-Marquardt iterations per start, at most (>= 1)") {}

 protected:
  LocalResult solve_from(const Hand& hand, const reachgrasp::IkRequest& request, const Eigen::VectorXd& start,
                         const Bounds& bounds) const override {
    const auto variables = static_cast<Eigen::Index>(hand.variable_count());
    const Eigen::VectorXd& lower = bounds.lower;
    const Eigen::VectorXd& upper = bounds.upper;
    const int max_iterations = this->max_iterations();
    ReachResiduals residuals(*request.reachability, request.targets);
    const auto residual_count = static_cast<Eigen::Index>(residuals.num_residuals());
    // Ceres' cost is ½ ‖r‖².
    const double goal = request.reachability->squared_residual_goal(hand.finger_count());

    // One problem for every round of this start: x is its parameter block.
    Eigen::VectorXd x = start;
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    problem.AddResidualBlock(&residuals, nullptr, x.data());
    for (Eigen::Index k = 0; k < variables; ++k) {
      if (std::isfinite(lower[k])) problem.SetParameterLowerBound(x.data(), static_cast<int>(k), lower[k]);
      if (std::isfinite(upper[k])) problem.SetParameterUpperBound(x.data(), static_cast<int>(k), upper[k]);
    }
    StopCallback stop(0.5 * goal, x, lower, upper, request);
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.function_tolerance = 1e-14;
    options.gradient_tolerance = 1e-14;
    options.parameter_tolerance = 1e-12;
    options.num_threads = 1;
    options.minimizer_progress_to_stdout = false;
    options.logging_type = ceres::SILENT;
    options.update_state_every_iteration = true;  // the callback reads x
    options.callbacks.push_back(&stop);

    Eigen::VectorXd r(residual_count);
    RowMajorMatrix jacobian(residual_count, variables);
    LocalResult local;
    std::string& termination = local.termination;
    int& iterations = local.iterations;
    // Active-set rounds; each ends by convergence, the goal, a change of the free set, or
    // the iteration budget. A failed kinematics at the start skips the start (before
    // Ceres, which would log an error).
    options.initial_trust_region_radius = kInitialRadius;
    for (int round = 0;; ++round) {
      if (!residuals.evaluate(x.data(), r.data(), jacobian.data())) {
        termination = round == 0 ? "the hand's kinematics failed at the start" : "the hand's kinematics failed";
        break;
      }
      const std::vector<bool> held = held_set(jacobian, r, stop);
      if (round > 0 && termination == "CONVERGENCE" && held == residuals.held()) break;  // a KKT point
      if (iterations >= max_iterations || round > 4 * variables + 10) {
        if (termination.empty()) termination = "NO_CONVERGENCE";
        break;
      }
      residuals.held() = held;
      stop.arm(held);
      options.max_num_iterations = max_iterations - iterations;
      ceres::Solver::Summary summary;
      ceres::Solve(options, &problem, &summary);
      // Ceres counts iteration 0 (the evaluation at the start) as a successful step.
      iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
      termination = ceres::TerminationTypeToString(summary.termination_type);
      if (residuals.jacobian_failed()) {
        termination = "stopped: the hand's Jacobian failed";
        break;
      }
      if (stop.stopped()) {
        termination = "stopped";
        break;
      }
      if (stop.reached_goal() || summary.termination_type == ceres::FAILURE) break;
      if (stop.free_set_changed()) termination = "free set changed";
      // The next round goes on with the trust region this one ended with.
      if (!summary.iterations.empty())
        options.initial_trust_region_radius =
            std::clamp(summary.iterations.back().trust_region_radius, 1e-8, kInitialRadius);
    }
    for (Eigen::Index k = 0; k < variables; ++k) x[k] = std::clamp(x[k], lower[k], upper[k]);
    local.variables = x;
    return local;
  }
};

}  // namespace

REACHGRASP_PLUGIN(ik, ceres,
                  "bounded nonlinear least squares on the hand's forward kinematics (Ceres, active-set "
                  "Levenberg-Marquardt), multi-start",
                  CeresIk)
