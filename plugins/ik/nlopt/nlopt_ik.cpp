// Generic inverse kinematics by bounded minimisation with NLopt.
//
// The objective is the sum of squared residuals f = ‖r‖², with per finger i the 3
// position errors q_i − p_i (fingertip minus contact, object units) and, when the hand
// has fingertip normals, the 3 normal errors w (ν_i − n_i) (outward fingertip normal
// minus inward surface normal, weighted by `normal_weight`); its gradient is 2 Jᵀ r from
// the hand's analytic Jacobian. The variables keep the hand's bounds. The algorithm is
// any of NLopt's local, deterministic, bound-respecting ones, by name (`algorithm`).
// Multi-start: the warm start (clamped into the bounds), then the hand's starting
// postures. It stops at the first start whose fingertips reach their targets as the
// framework grades it (R = Σ ‖p_i − q_i‖ from the positions only, IkRequest::reached)
// and otherwise returns the configuration of smallest R over the starts. Each start also
// stops (stopval) once f is below a value that guarantees R <= tolerance / 2 and every
// finger distance <= finger_tolerance / 2. `iterations` counts objective evaluations
// over every start. NLopt's exceptions (roundoff-limited, forced stop, failures) end a
// start, never the solve: the best point evaluated in that start is kept.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <boost/program_options/options_description.hpp>
#include <nlopt.hpp>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace po = boost::program_options;

namespace {

using reachgrasp::ContactTargets;
using reachgrasp::FingertipKinematics;
using reachgrasp::Hand;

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

// The objective of one solve, and what one start has seen (not shared between calls).
struct Objective {
  const Hand& hand;
  const ContactTargets& targets;
  const Eigen::VectorXd& lower;
  const Eigen::VectorXd& upper;
  double normal_weight;
  bool with_normals;
  Eigen::Index fingers;
  Eigen::Index variables;

  Eigen::VectorXd q;
  Eigen::VectorXd residuals;
  Eigen::MatrixXd jacobian;
  FingertipKinematics kinematics;
  int evaluations = 0;                                      // this start
  double best_value = std::numeric_limits<double>::infinity();  // this start
  Eigen::VectorXd best_q;                                   // this start
  std::string error;                                        // why this start was stopped, if it was

  void reset() {
    evaluations = 0;
    best_value = std::numeric_limits<double>::infinity();
    best_q.resize(0);
    error.clear();
  }

  // f(x) = ‖r‖² and, when gradient != nullptr, 2 Jᵀ r.
  double evaluate(const double* x, double* gradient) {
    ++evaluations;
    for (Eigen::Index k = 0; k < variables; ++k) q[k] = std::clamp(x[k], lower[k], upper[k]);
    hand.forward_kinematics(q, kinematics, gradient != nullptr);
    const Eigen::Index p = 3 * fingers;
    if (kinematics.positions.cols() != fingers) throw std::logic_error("the hand gave the wrong number of fingertips");
    Eigen::Map<Eigen::Matrix3Xd>(residuals.data(), 3, fingers) = kinematics.positions - targets.points;
    if (with_normals) {
      if (kinematics.normals.cols() != fingers || targets.normals.cols() != fingers)
        throw std::logic_error("the hand or the targets gave no normal per finger");
      Eigen::Map<Eigen::Matrix3Xd>(residuals.data() + p, 3, fingers) =
          normal_weight * (kinematics.normals - targets.normals);
    }
    const double value = residuals.squaredNorm();
    if (!std::isfinite(value)) throw std::domain_error("the forward kinematics gave a non-finite fingertip");
    if (gradient != nullptr) {
      if (kinematics.position_jacobian.rows() != p || kinematics.position_jacobian.cols() != variables)
        throw std::logic_error("the hand's position Jacobian has the wrong size");
      jacobian.topRows(p) = kinematics.position_jacobian;
      if (with_normals) {
        if (kinematics.normal_jacobian.rows() != p || kinematics.normal_jacobian.cols() != variables)
          throw std::logic_error("the hand's normal Jacobian has the wrong size");
        jacobian.bottomRows(p) = normal_weight * kinematics.normal_jacobian;
      }
      Eigen::Map<Eigen::VectorXd>(gradient, variables) = 2.0 * jacobian.transpose() * residuals;
    }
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

class NloptIk final : public reachgrasp::IkSolver {
 public:
  void declare_options(po::options_description& options) override {
    options.add_options()
        ("algorithm", reachgrasp::option(&algorithm_),
         ("NLopt algorithm name, one of: " + algorithm_list()).c_str())
        ("max_iterations", reachgrasp::option(&max_iterations_),
         "objective evaluations per start, at most (>= 1)")
        ("starts", reachgrasp::option(&starts_),
         "how many of the hand's starting postures to try after the warm start (>= 0; 0: all)")
        ("normal_weight", reachgrasp::option(&normal_weight_),
         "weight of the fingertip-normal residuals (object units per unit normal error, >= 0)")
        ("xtol_rel", reachgrasp::option(&xtol_rel_),
         "stop a start when a step changes every variable by less than this, relatively (>= 0)")
        ("ftol_rel", reachgrasp::option(&ftol_rel_),
         "stop a start when a step changes the objective by less than this, relatively (>= 0)");
  }
  std::optional<reachgrasp::OptionProblem> validate() const override {
    if (!algorithm_named(algorithm_)) {
      const int id = static_cast<int>(nlopt_algorithm_from_string(algorithm_.c_str()));
      const std::string why = id >= 0 ? "'" + algorithm_ +
                                            "' is an NLopt algorithm this solver does not offer (global, "
                                            "stochastic, without bounds, needing a subsidiary optimizer, or "
                                            "unreliable here)"
                                      : "unknown NLopt algorithm '" + algorithm_ + "'";
      return reachgrasp::OptionProblem{"algorithm", why + "; expected one of: " + algorithm_list()};
    }
    if (max_iterations_ < 1) return reachgrasp::OptionProblem{"max_iterations", "expected an integer >= 1"};
    if (starts_ < 0) return reachgrasp::OptionProblem{"starts", "expected an integer >= 0 (0: all)"};
    if (!(std::isfinite(normal_weight_) && normal_weight_ >= 0.0))
      return reachgrasp::OptionProblem{"normal_weight", "expected a finite number >= 0"};
    if (!(std::isfinite(xtol_rel_) && xtol_rel_ >= 0.0))
      return reachgrasp::OptionProblem{"xtol_rel", "expected a finite number >= 0"};
    if (!(std::isfinite(ftol_rel_) && ftol_rel_ >= 0.0))
      return reachgrasp::OptionProblem{"ftol_rel", "expected a finite number >= 0"};
    return std::nullopt;
  }
  std::string capabilities() const override {
    return "any hand exposing variables, bounds and fingertip Jacobians (positions, and normals if it has them); "
           "the LN_ algorithms use no Jacobian";
  }
  reachgrasp::Capability supports(const Hand& hand) const override {
    if (hand.variable_count() == 0 || hand.finger_count() == 0)
      return reachgrasp::Capability::no(std::string("hand '") + hand.name() + "' has no variables or no fingers");
    return reachgrasp::Capability::yes();
  }

 protected:
  reachgrasp::IkResult do_solve(const Hand& hand, const reachgrasp::IkRequest& request) const override {
    const std::optional<nlopt::algorithm> algorithm = algorithm_named(algorithm_);
    if (!algorithm) throw std::invalid_argument("unknown NLopt algorithm '" + algorithm_ + "'");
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

    const Eigen::Index fingers = targets.points.cols();
    const bool with_normals = hand.has_fingertip_normals();
    const Eigen::Index residual_count = (with_normals ? 6 : 3) * fingers;
    Objective objective{hand, targets, lower, upper, normal_weight_, with_normals, fingers, variables};
    objective.q.resize(variables);
    objective.residuals.resize(residual_count);
    objective.jacobian.resize(residual_count, variables);

    nlopt::opt optimizer(*algorithm, static_cast<unsigned>(variables));
    optimizer.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + variables));
    optimizer.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + variables));
    optimizer.set_min_objective(&Objective::callback, &objective);
    optimizer.set_maxeval(max_iterations_);
    optimizer.set_xtol_rel(xtol_rel_);
    optimizer.set_ftol_rel(ftol_rel_);
    // R <= sqrt(n) ‖r‖ and every finger distance <= ‖r‖: below this f = ‖r‖², R <= tolerance / 2
    // and every distance <= finger_tolerance / 2.
    optimizer.set_stopval(std::min(request.tolerance * request.tolerance / (4.0 * static_cast<double>(fingers)),
                                   0.25 * request.finger_tolerance * request.finger_tolerance));

    reachgrasp::IkResult result;
    result.status = reachgrasp::IkStatus::approximate;  // the framework re-grades it from FK
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_start = 0, tried = 0;
    std::string best_termination;
    std::vector<double> x(static_cast<std::size_t>(variables));
    for (std::size_t s = 0; s < starts.size(); ++s) {
      std::copy(starts[s].data(), starts[s].data() + variables, x.begin());
      objective.reset();
      std::string termination;
      try {
        double value = 0.0;
        termination = nlopt_result_to_string(static_cast<nlopt_result>(optimizer.optimize(x, value)));
      } catch (const nlopt::roundoff_limited&) {
        termination = "ROUNDOFF_LIMITED";
      } catch (const nlopt::forced_stop&) {
        termination = "FORCED_STOP" + (objective.error.empty() ? std::string() : ": " + objective.error);
      } catch (const std::exception& error) {
        termination = std::string("FAILURE: ") + error.what();
      }
      result.iterations += objective.evaluations;
      ++tried;
      // The best point evaluated in this start (NLopt's x may be a later, worse one).
      Eigen::VectorXd point = objective.best_q.size() == variables ? objective.best_q : starts[s];
      const Grade grade = grade_of(hand, request, point);
      if (grade.reached || grade.cost < best || result.variables.size() == 0) {
        best = grade.cost;
        best_start = s;
        result.variables = std::move(point);
        best_termination = std::move(termination);
      }
      if (grade.reached) break;
    }
    if (starts.empty() || !std::isfinite(best)) {
      result.status = reachgrasp::IkStatus::failed;
      result.message = starts.empty() ? "no start: no warm start and the hand gave no starting posture"
                                      : "no start gave a finite cost" +
                                            (best_termination.empty() ? "" : " (" + best_termination + ")");
      return result;
    }
    result.message = algorithm_ + ", best of " + std::to_string(tried) + " of " + std::to_string(starts.size()) +
                     " starts: " + start_names[best_start] + " (" + best_termination + ")" + note;
    return result;
  }

 private:
  std::string algorithm_ = "LD_SLSQP";
  int max_iterations_ = 1000;
  int starts_ = 0;
  double normal_weight_ = 10.0;
  double xtol_rel_ = 1e-10;
  double ftol_rel_ = 1e-14;
};

}  // namespace

REACHGRASP_PLUGIN(ik, nlopt, "bounded minimisation of the squared fingertip errors (NLopt, any local algorithm), multi-start",
                  NloptIk)
