// Generic inverse kinematics by bounded minimisation with NLopt.
//
// The objective is the sum of squared residuals f = ‖r‖² of the request's Reachability:
// per finger the 3 position errors q_i − p_i (fingertip minus contact, object units),
// then one hinge per other check of the criterion (normal angle, fingertip depth,
// clearances), zero exactly when that check holds with a margin; its gradient is 2 Jᵀ r
// from the hand's analytic Jacobians. The variables keep the hand's bounds. The
// algorithm is any of NLopt's local, deterministic, bound-respecting ones, by name
// (`algorithm`). Multi-start (reachgrasp::MultiStartIkSolver, shared with the Ceres
// solver, as are the options max_iterations / starts): the warm start (clamped into the
// bounds), then the hand's starting postures. It stops at the first start whose
// configuration is reachable as the framework grades it (Reachability::evaluate) and
// otherwise returns the configuration of smallest merit (R + violation) over the starts.
// Each start also stops (stopval) once f is below a value that guarantees R <=
// reach_tolerance / 2 and every finger distance <= finger_tolerance / 2. `iterations`
// counts objective evaluations over every start. NLopt's exceptions (roundoff-limited,
// forced stop, failures) end a start, never the solve: the best point evaluated in that
// start is kept.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlopt.hpp>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/multi_start_ik.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::ContactTargets;
using reachgrasp::Hand;
using reachgrasp::Reachability;

// The algorithms offered: local (a multi-start does the globalising), deterministic (no
// shared random state), respecting bounds, needing no subsidiary optimizer. Left out:
// the global G* ones, LN_PRAXIS (random), LN_NEWUOA (no bounds), the AUGLAG / MLSL
// wrappers, LD_LBFGS_NOCEDAL (not built into NLopt), LN_NEWUOA_BOUND (solved 13 of 50
// easy two-finger round trips here, at ~70 µs an evaluation).
constexpr std::array<std::string_view, 14> kAlgorithms = {
    "LD_SLSQP",   "LD_MMA",   "LD_CCSAQ",    "LD_LBFGS",  "LD_TNEWTON_PRECOND_RESTART",
    "LD_TNEWTON_PRECOND",     "LD_TNEWTON_RESTART",      "LD_TNEWTON",
    "LD_VAR1",    "LD_VAR2",  "LN_BOBYQA",   "LN_COBYLA", "LN_NELDERMEAD", "LN_SBPLX"};

// The NLopt algorithm of `name` if it is offered and this NLopt has it.
std::optional<nlopt::algorithm> algorithm_named(const std::string& name) {
  if (std::find(kAlgorithms.begin(), kAlgorithms.end(), name) == kAlgorithms.end()) return std::nullopt;
  const int id = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
  if (id < 0 || id >= static_cast<int>(NLOPT_NUM_ALGORITHMS)) return std::nullopt;
  return static_cast<nlopt::algorithm>(id);
}

std::string algorithm_list() {
  std::string list;
  for (const std::string_view name : kAlgorithms)
    if (algorithm_named(std::string(name))) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

// The objective of one start, and what it has seen (not shared between calls).
struct Objective {
  const Reachability& reachability;
  const reachgrasp::IkRequest& request;
  const ContactTargets& targets;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  Eigen::Index variables;

  Eigen::VectorXd q;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;
  reachgrasp::ReachWorkspace workspace;
  int evaluations = 0;                                      // this start
  double best_value = std::numeric_limits<double>::infinity();  // this start
  Eigen::VectorXd best_q;                                   // this start
  std::string error;                                        // why this start was stopped, if it was

  // f(x) = ‖r‖² and, when gradient != nullptr, 2 Jᵀ r.
  double evaluate(const double* x, double* gradient) {
    if (request.stop_requested()) throw std::runtime_error("stopped");
    ++evaluations;
    for (Eigen::Index k = 0; k < variables; ++k) q[k] = std::clamp(x[k], lower[k], upper[k]);
    reachability.residuals(targets, q, residuals, gradient != nullptr ? &jacobian : nullptr, workspace);
    const double value = residuals.squaredNorm();
    if (!std::isfinite(value)) throw std::domain_error("the forward kinematics gave a non-finite fingertip");
    if (gradient != nullptr)
      Eigen::Map<Eigen::VectorXd>(gradient, variables) = 2.0 * jacobian.transpose() * residuals;
    if (value < best_value) {
      best_value = value;
      best_q = q;
    }
    return value;
  }

  // NLopt's C callback: exceptions must not cross it; they stop the start gracefully.
  static double callback(unsigned n, const double* x, double* gradient, void* data) {
    auto* self = static_cast<Objective*>(data);
    try {
      if (static_cast<Eigen::Index>(n) != self->variables) throw std::logic_error("dimension mismatch");
      return self->evaluate(x, gradient);
    } catch (const std::exception& error) {
      self->error = error.what();
    } catch (...) {
      self->error = "unknown exception in the objective";
    }
    throw nlopt::forced_stop();  // the wrapper turns this into nlopt_force_stop
  }
};

class NloptIk final : public reachgrasp::MultiStartIkSolver {
 public:
  NloptIk() : MultiStartIkSolver(1000, "objective evaluations per start, at most (>= 1)") {
    options_
        .add<std::string>("algorithm", &algorithm_, "NLopt algorithm name, one of: " + algorithm_list(),
                          [](const std::string& name) -> std::optional<std::string> {
                            if (algorithm_named(name)) return std::nullopt;
                            const int id = static_cast<int>(nlopt_algorithm_from_string(name.c_str()));
                            const std::string why =
                                id >= 0 ? "'" + name +
                                              "' is an NLopt algorithm this solver does not offer (global, "
                                              "stochastic, without bounds, needing a subsidiary optimizer, or "
                                              "unreliable here)"
                                        : "unknown NLopt algorithm '" + name + "'";
                            return why + "; expected one of: " + algorithm_list();
                          })
        .add("xtol_rel", &xtol_rel_,
             "stop a start when a step changes every variable by less than this, relatively (>= 0)",
             reachgrasp::at_least(0.0))
        .add("ftol_rel", &ftol_rel_,
             "stop a start when a step changes the objective by less than this, relatively (>= 0)",
             reachgrasp::at_least(0.0));
  }
  std::string capabilities() const override {
    return MultiStartIkSolver::capabilities() + "; the LN_ algorithms use no Jacobian";
  }

 protected:
  std::string message_prefix() const override { return algorithm_ + ", "; }

  LocalResult solve_from(const Hand& hand, const reachgrasp::IkRequest& request, const Eigen::VectorXd& start,
                         const Bounds& bounds) const override {
    const std::optional<nlopt::algorithm> algorithm = algorithm_named(algorithm_);
    if (!algorithm) throw std::invalid_argument("unknown NLopt algorithm '" + algorithm_ + "'");
    const auto variables = static_cast<Eigen::Index>(hand.variable_count());
    const ContactTargets& targets = request.targets;
    const Eigen::VectorXd& lower = bounds.lower;
    const Eigen::VectorXd& upper = bounds.upper;
    const Reachability& reachability = *request.reachability;
    const Eigen::Index residual_count = reachability.residual_count();
    Objective objective{reachability, request, targets, lower, upper, variables};
    objective.q.resize(variables);
    objective.residuals.resize(residual_count);
    objective.jacobian.resize(residual_count, variables);

    nlopt::opt optimizer(*algorithm, static_cast<unsigned>(variables));
    optimizer.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + variables));
    optimizer.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + variables));
    optimizer.set_min_objective(&Objective::callback, &objective);
    optimizer.set_maxeval(max_iterations());
    optimizer.set_xtol_rel(xtol_rel_);
    optimizer.set_ftol_rel(ftol_rel_);
    optimizer.set_stopval(reachability.squared_residual_goal(hand.finger_count()));

    std::vector<double> x(start.data(), start.data() + variables);
    LocalResult local;
    try {
      double value = 0.0;
      local.termination = nlopt_result_to_string(static_cast<nlopt_result>(optimizer.optimize(x, value)));
    } catch (const nlopt::roundoff_limited&) {
      local.termination = "ROUNDOFF_LIMITED";
    } catch (const nlopt::forced_stop&) {
      local.termination = "FORCED_STOP" + (objective.error.empty() ? std::string() : ": " + objective.error);
    } catch (const std::exception& error) {
      local.termination = std::string("FAILURE: ") + error.what();
    }
    local.iterations = objective.evaluations;
    // The best point evaluated in this start (NLopt's x may be a later, worse one).
    local.variables = objective.best_q.size() == variables ? objective.best_q : start;
    return local;
  }

 private:
  std::string algorithm_ = "LD_SLSQP";
  double xtol_rel_ = 1e-10;
  double ftol_rel_ = 1e-14;
};

}  // namespace

REACHGRASP_PLUGIN(ik, nlopt, "bounded minimisation of the squared fingertip errors and constraint hinges (NLopt, any local algorithm), multi-start",
                  NloptIk)
