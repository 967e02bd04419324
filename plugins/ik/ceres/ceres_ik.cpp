// Generic inverse kinematics by bounded nonlinear least squares (Ceres Solver).
//
// Residuals per finger i: the 3 position errors q_i − p_i (fingertip minus contact,
// object units) and, when the hand has fingertip normals, the 3 normal errors
// w (ν_i − n_i) (outward fingertip normal minus inward surface normal, weighted by
// `normal_weight`). One parameter block holds every variable of the hand, with the
// hand's finite bounds; the Jacobian is the hand's analytic one.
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
// Each start also stops once ½‖r‖² is below a goal that guarantees R <= tolerance / 2
// and every finger distance <= finger_tolerance / 2.
//
// Multi-start: the warm start (clamped into the bounds), then the hand's starting
// postures. It stops at the first start whose fingertips reach their targets as the
// framework grades it (R = Σ ‖p_i − q_i‖ from the positions only, IkRequest::reached)
// and otherwise returns the configuration of smallest R over the starts. `iterations`
// counts LM iterations (not Ceres' iteration 0) over every round and start.
//
// Only this file includes Ceres (heavy headers).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/program_options/options_description.hpp>
#include <ceres/ceres.h>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace po = boost::program_options;

namespace {

using reachgrasp::ContactTargets;
using reachgrasp::FingertipKinematics;
using reachgrasp::Hand;
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The framework's grading of configuration q: R = Σ_i ‖p_i − q_i‖ from the positions
// only (+inf if not finite) and whether the request counts it as reached.
struct Grade {
  double cost = std::numeric_limits<double>::infinity();
  bool reached = false;
};
Grade grade_of(const Hand& hand, const reachgrasp::IkRequest& request, const Eigen::VectorXd& q) {
  FingertipKinematics kinematics;
  hand.forward_kinematics(q, kinematics, false);
  if (kinematics.positions.cols() != request.targets.points.cols()) return {};
  const Eigen::VectorXd distance = (kinematics.positions - request.targets.points).colwise().norm().transpose();
  if (!distance.allFinite()) return {};
  return {distance.sum(), request.reached(distance)};
}

// The residuals and their Jacobian, for one solve (scratch buffers and the held set:
// not shared between calls). Held variables get a zero Jacobian column.
class FingertipResiduals final : public ceres::CostFunction {
 public:
  FingertipResiduals(const Hand& hand, const ContactTargets& targets, double normal_weight)
      : hand_(hand),
        targets_(targets),
        fingers_(targets.points.cols()),
        variables_(static_cast<Eigen::Index>(hand.variable_count())),
        with_normals_(hand.has_fingertip_normals()),
        normal_weight_(normal_weight),
        q_(variables_),
        held_(static_cast<std::size_t>(variables_), false) {
    set_num_residuals(static_cast<int>((with_normals_ ? 6 : 3) * fingers_));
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
      hand_.forward_kinematics(q_, kinematics_, jacobian != nullptr);
      const Eigen::Index p = 3 * fingers_;
      if (kinematics_.positions.cols() != fingers_) return false;
      Eigen::Map<Eigen::Matrix3Xd>(residuals, 3, fingers_) = kinematics_.positions - targets_.points;
      if (with_normals_) {
        if (kinematics_.normals.cols() != fingers_ || targets_.normals.cols() != fingers_) return false;
        Eigen::Map<Eigen::Matrix3Xd>(residuals + p, 3, fingers_) =
            normal_weight_ * (kinematics_.normals - targets_.normals);
      }
      if (!Eigen::Map<const Eigen::VectorXd>(residuals, num_residuals()).allFinite()) return false;
      if (jacobian != nullptr) {
        Eigen::Map<RowMajorMatrix> j(jacobian, num_residuals(), variables_);
        if (kinematics_.position_jacobian.rows() != p || kinematics_.position_jacobian.cols() != variables_)
          return false;
        j.topRows(p) = kinematics_.position_jacobian;
        if (with_normals_) {
          if (kinematics_.normal_jacobian.rows() != p || kinematics_.normal_jacobian.cols() != variables_)
            return false;
          j.bottomRows(p) = normal_weight_ * kinematics_.normal_jacobian;
        }
        if (!j.allFinite()) return false;
      }
      return true;
    } catch (...) {
      return false;
    }
  }

 private:
  const Hand& hand_;
  const ContactTargets& targets_;
  Eigen::Index fingers_;
  Eigen::Index variables_;
  bool with_normals_;
  double normal_weight_;
  mutable Eigen::VectorXd q_;
  mutable FingertipKinematics kinematics_;
  std::vector<bool> held_;
  mutable bool jacobian_failed_ = false;
};

// Ends a Ceres solve once ½ ‖r‖² <= cost_goal, or once the free set should change: after
// a successful step, a free variable is on a bound (it reached one, or Ceres projected
// its step back onto the one it started on).
class StopCallback final : public ceres::IterationCallback {
 public:
  StopCallback(double cost_goal, const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
               const Eigen::VectorXd& upper)
      : cost_goal_(cost_goal), x_(x), lower_(lower), upper_(upper) {}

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

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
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
  std::vector<bool> held_;
  bool reached_goal_ = false;
  bool free_set_changed_ = false;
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

class CeresIk final : public reachgrasp::IkSolver {
  static constexpr double kInitialRadius = 1e4;  // Ceres' default

 public:
  void declare_options(po::options_description& options) override {
    options.add_options()
        ("max_iterations", reachgrasp::option(&max_iterations_),
         "Levenberg-Marquardt iterations per start, at most (>= 1)")
        ("starts", reachgrasp::option(&starts_),
         "how many of the hand's starting postures to try after the warm start (>= 0; 0: all)")
        ("normal_weight", reachgrasp::option(&normal_weight_),
         "weight of the fingertip-normal residuals (object units per unit normal error, >= 0)");
  }
  std::optional<reachgrasp::OptionProblem> validate() const override {
    if (max_iterations_ < 1) return reachgrasp::OptionProblem{"max_iterations", "expected an integer >= 1"};
    if (starts_ < 0) return reachgrasp::OptionProblem{"starts", "expected an integer >= 0 (0: all)"};
    if (!(std::isfinite(normal_weight_) && normal_weight_ >= 0.0))
      return reachgrasp::OptionProblem{"normal_weight", "expected a finite number >= 0"};
    return std::nullopt;
  }
  std::string capabilities() const override {
    return "any hand exposing variables, bounds and fingertip Jacobians (positions, and normals if it has them)";
  }
  reachgrasp::Capability supports(const Hand& hand) const override {
    if (hand.variable_count() == 0 || hand.finger_count() == 0)
      return reachgrasp::Capability::no(std::string("hand '") + hand.name() + "' has no variables or no fingers");
    return reachgrasp::Capability::yes();
  }

 protected:
  reachgrasp::IkResult do_solve(const Hand& hand, const reachgrasp::IkRequest& request) const override {
    const auto variables = static_cast<Eigen::Index>(hand.variable_count());
    const ContactTargets& targets = request.targets;
    Eigen::VectorXd lower, upper;
    hand.variable_bounds(lower, upper);
    if (lower.size() != variables || upper.size() != variables)
      throw std::logic_error("the hand's bounds do not have variable_count() entries");
    const auto clamp = [&](Eigen::VectorXd q) {
      for (Eigen::Index k = 0; k < variables; ++k) q[k] = std::clamp(q[k], lower[k], upper[k]);
      return q;
    };

    // The starts, in order: the warm start, then the hand's postures (up to `starts`).
    std::vector<Eigen::VectorXd> starts;
    std::vector<std::string> start_names;
    std::string note;
    if (request.warm_start != nullptr) {
      if (request.warm_start->size() == variables && request.warm_start->allFinite()) {
        starts.push_back(clamp(*request.warm_start));
        start_names.emplace_back("warm start");
      } else {
        note = "; warm start ignored (wrong size or not finite)";
      }
    }
    std::vector<Eigen::VectorXd> postures = hand.starting_postures(targets);
    const std::size_t take = starts_ == 0 ? postures.size()
                                          : std::min(postures.size(), static_cast<std::size_t>(starts_));
    for (std::size_t k = 0; k < take; ++k) {
      if (postures[k].size() != variables) throw std::logic_error("a starting posture has the wrong size");
      starts.push_back(clamp(std::move(postures[k])));
      start_names.push_back("hand posture " + std::to_string(k));
    }

    FingertipResiduals residuals(hand, targets, normal_weight_);
    const auto residual_count = static_cast<Eigen::Index>(residuals.num_residuals());
    // R <= sqrt(n) ‖r‖ and every finger distance <= ‖r‖; Ceres' cost is ½ ‖r‖². Below this
    // goal, R <= tolerance / 2 and every distance <= finger_tolerance / 2.
    const double fingers = static_cast<double>(targets.points.cols());
    const double goal = std::min(request.tolerance * request.tolerance / (4.0 * fingers),
                                 0.25 * request.finger_tolerance * request.finger_tolerance);

    // One problem for every start and round: x is its parameter block.
    Eigen::VectorXd x(variables);
    ceres::Problem::Options problem_options;
    problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    problem.AddResidualBlock(&residuals, nullptr, x.data());
    for (Eigen::Index k = 0; k < variables; ++k) {
      if (std::isfinite(lower[k])) problem.SetParameterLowerBound(x.data(), static_cast<int>(k), lower[k]);
      if (std::isfinite(upper[k])) problem.SetParameterUpperBound(x.data(), static_cast<int>(k), upper[k]);
    }
    StopCallback stop(0.5 * goal, x, lower, upper);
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
    reachgrasp::IkResult result;
    result.status = reachgrasp::IkStatus::approximate;  // the framework re-grades it from FK
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_start = 0, tried = 0;
    std::string best_termination;
    for (std::size_t s = 0; s < starts.size(); ++s) {
      ++tried;
      x = starts[s];  // same size: no reallocation of the parameter block
      residuals.reset();
      std::string termination;
      int iterations = 0;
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
        if (iterations >= max_iterations_ || round > 4 * variables + 10) {
          if (termination.empty()) termination = "NO_CONVERGENCE";
          break;
        }
        residuals.held() = held;
        stop.arm(held);
        options.max_num_iterations = max_iterations_ - iterations;
        ceres::Solver::Summary summary;
        ceres::Solve(options, &problem, &summary);
        // Ceres counts iteration 0 (the evaluation at the start) as a successful step.
        iterations += std::max(0, static_cast<int>(summary.iterations.size()) - 1);
        termination = ceres::TerminationTypeToString(summary.termination_type);
        if (residuals.jacobian_failed()) {
          termination = "stopped: the hand's Jacobian failed";
          break;
        }
        if (stop.reached_goal() || summary.termination_type == ceres::FAILURE) break;
        if (stop.free_set_changed()) termination = "free set changed";
        // The next round goes on with the trust region this one ended with.
        if (!summary.iterations.empty())
          options.initial_trust_region_radius =
              std::clamp(summary.iterations.back().trust_region_radius, 1e-8, kInitialRadius);
      }
      result.iterations += iterations;
      for (Eigen::Index k = 0; k < variables; ++k) x[k] = std::clamp(x[k], lower[k], upper[k]);  // in place: Ceres holds x
      const Grade grade = grade_of(hand, request, x);
      if (grade.reached || grade.cost < best || result.variables.size() == 0) {
        best = grade.cost;
        best_start = s;
        result.variables = x;
        best_termination = std::move(termination);
      }
      if (grade.reached) break;
    }
    if (starts.empty() || !std::isfinite(best)) {
      result.status = reachgrasp::IkStatus::failed;
      result.message = starts.empty() ? "no start: no warm start and the hand gave no starting posture"
                                      : "no start gave a finite cost";
      return result;
    }
    result.message = "best of " + std::to_string(tried) + " of " + std::to_string(starts.size()) +
                     " starts: " + start_names[best_start] + " (" + best_termination + ")" + note;
    return result;
  }

 private:
  int max_iterations_ = 100;
  int starts_ = 0;
  double normal_weight_ = 10.0;
};

}  // namespace

REACHGRASP_PLUGIN(ik, ceres,
                  "bounded nonlinear least squares on the hand's forward kinematics (Ceres, active-set "
                  "Levenberg-Marquardt), multi-start",
                  CeresIk)
