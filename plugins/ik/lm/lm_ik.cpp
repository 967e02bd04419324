// Generic inverse kinematics by a small projected Levenberg–Marquardt on Eigen alone: the
// solver for the walk's hot path. It minimises the same residuals as the Ceres and NLopt
// plugins (those of the request's Reachability: the authors' targets as the objective,
// the other checks as hinges) and is checked against them in the IK conformance suite.
//
// One iteration, at x with residuals r and Jacobian J:
// - only the live rows enter: the objective rows and the hinges that are active (a hinge
//   that holds has a zero residual and a zero Jacobian row), so the normal equations cost
//   what the active constraints cost, not what all of them would;
// - g = Jᵀr; a variable on a bound whose −g points out of the box is held, as is one with
//   equal bounds;
// - the free variables take the Marquardt step (JᵀJ + λ diag(JᵀJ)) δ = −g over them, and
//   x + δ is projected into the box;
// - the step is accepted when the cost ½‖r‖² falls by a positive fraction of what the
//   linear model predicts for the projected step; λ follows Nielsen's update.
// With the option watch_hinges, a trial step that is rejected and has made hinges active
// that were not (a link driven into the object or into another finger, which the model of
// the active rows could not see) is not followed by a larger λ: those hinges join the model,
// each linearised at the trial point (its residual and Jacobian row there, continued back
// to the current point; a row of the normal equations in the step, a hinge in the predicted
// decrease), and the step is recomputed at the same λ; λ grows only after a
// rejected step that made no new hinge active. The watched hinges are dropped at the next
// accepted step. On targets the SAH cannot reach (ex3) this takes less than half the trial
// steps, to local minima whose cost is about 16 % higher; on by default.
//
// A start ends at the cost goal (Reachability::squared_residual_goal: R <=
// reach_tolerance / 2 and each finger distance <= finger_tolerance / 2), at a point that
// meets the whole criterion (Reachability::evaluate, asked after each accepted step whose
// finger distances are within their tolerances: the penalties of a grasp the hand can
// execute often balance above the cost goal, and the walk needs no better), at convergence
// (the projected gradient, the step or the relative decrease of the cost below its
// tolerance; λ beyond any useful value), when it has stalled (at its rate of the last
// iterations it could not reach the goal in a hundred times its remaining budget), when
// the hand's kinematics fail, or when its iterations are spent. Each trial step counts as
// an iteration.
//
// Multi-start as in reachgrasp::MultiStartIkSolver (the options max_iterations / starts).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/multi_start_ik.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using reachgrasp::Hand;
using reachgrasp::Reachability;

constexpr double kFunctionTolerance = 1e-6;    // relative decrease of the cost (Ceres' default)
constexpr double kParameterTolerance = 1e-12;  // relative step
constexpr double kGradientTolerance = 1e-14;   // projected gradient, absolute
constexpr double kMaxDamping = 1e16;

constexpr int kWindow = 8;           // iterations over which the rate of progress is measured
constexpr double kPatience = 100.0;  // how much a start may still speed up

// Whether a start that took the cost from `before` to `now` over the last kWindow
// iterations would need, at that geometric rate, more than kPatience times its
// `remaining` iterations to bring ‖r‖² down to `goal`: it cannot reach the goal in its
// budget unless it speeds up a hundredfold. A start within a factor 4 of its goal always
// goes on. This is what ends most starts on targets the hand cannot reach.
bool stalled(double before, double now, double goal, int remaining) {
  if (2.0 * now <= 4.0 * goal) return false;
  const double decrease = before > now ? std::log(before / now) : 0.0;  // per kWindow iterations
  return std::log(2.0 * now / goal) * kWindow > kPatience * decrease * remaining;
}

// A configuration with its residuals and Jacobian.
struct Point {
  VectorXd x, r;
  MatrixXd jacobian;
  double cost = 0.0;  // ½ ‖r‖²
};

class LmIk final : public reachgrasp::MultiStartIkSolver {
 public:
  LmIk() : MultiStartIkSolver(300, "Levenberg-Marquardt trial steps per start, at most (>= 1)") {
    options_.add("watch_hinges", &watch_hinges_,
                 "after a rejected step that made hinges active, recompute it at the same damping with those "
                 "hinges in the model (linearised at the trial point) instead of raising the damping: fewer steps "
                 "on targets the hand cannot reach, to costlier local minima");
  }

 protected:
  LocalResult solve_from(const Hand& hand, const reachgrasp::IkRequest& request, const VectorXd& start,
                         const Bounds& bounds) const override {
    const Reachability& reach = *request.reachability;
    const auto n = static_cast<Index>(hand.variable_count());
    const Index m = reach.residual_count(), objective = reach.objective_count();
    const double goal = reach.squared_residual_goal(hand.finger_count());
    // The rows an iteration reads: the objective's, and the hinges that are active (a hinge
    // that holds has a zero residual and a zero Jacobian row).
    const auto is_live = [objective](const VectorXd& r, Index row) { return row < objective || r[row] != 0.0; };
    reachgrasp::ReachWorkspace workspace;
    const auto evaluate = [&](Point& point) {
      try {
        reach.residuals(request.targets, point.x, point.r, &point.jacobian, workspace);
      } catch (...) {
        return false;
      }
      point.cost = 0.5 * point.r.squaredNorm();
      // Reachability checks the residuals; of the Jacobian only the live rows are read.
      if (!point.jacobian.topRows(objective).allFinite()) return false;
      for (Index row = objective; row < m; ++row)
        if (is_live(point.r, row) && !point.jacobian.row(row).allFinite()) return false;
      return true;
    };

    LocalResult local;
    Point current{start, VectorXd(m), MatrixXd(), 0.0}, trial{start, VectorXd(m), MatrixXd(), 0.0};
    if (!evaluate(current)) {
      local.variables = start;
      local.termination = "the hand's kinematics failed at the start";
      return local;
    }
    std::vector<Index> live;
    live.reserve(static_cast<std::size_t>(m));
    MatrixXd rows(m, n), normal(n, n), system;
    VectorXd gradient(n), residual_rows(m), step, direction(n);
    std::vector<Index> free;
    free.reserve(static_cast<std::size_t>(n));
    Eigen::LLT<MatrixXd> factor;
    double damping = 1e-3, growth = 2.0;
    // The watched hinges (those a rejected step made active): their rows are added to
    // `normal`, which only the step reads; the step's gradient with them is kept apart
    // from `gradient`, as the predicted decrease reads the live rows' alone.
    VectorXd watched_gradient(n);
    std::vector<Index> watched;
    // Row w: the Jacobian row of hinge watched[w] at its trial point; its residual there,
    // continued back to the current point.
    MatrixXd watched_rows(watch_hinges_ ? m : 0, n);
    VectorXd watched_offsets(watch_hinges_ ? m : 0);
    // A watched hinge's linear model at `delta` from the current point.
    const auto watched_value = [&](std::size_t w, const VectorXd& delta) {
      const auto i = static_cast<Index>(w);
      return watched_offsets[i] + watched_rows.row(i).dot(delta);
    };
    // After a rejected trial step (`direction` from current to trial): the hinges it made
    // active join the model. Whether there were any.
    const auto watch_new_hinges = [&] {
      bool added = false;
      for (Index row = objective; row < m; ++row) {
        if (current.r[row] != 0.0 || trial.r[row] == 0.0) continue;
        if (std::find(watched.begin(), watched.end(), row) != watched.end()) continue;
        if (watched.empty()) watched_gradient = gradient;
        const auto w = static_cast<Index>(watched.size());
        watched.push_back(row);
        watched_rows.row(w) = trial.jacobian.row(row);
        watched_offsets[w] = trial.r[row] - watched_rows.row(w).dot(direction);
        normal.noalias() += watched_rows.row(w).transpose() * watched_rows.row(w);
        watched_gradient.noalias() += watched_offsets[w] * watched_rows.row(w).transpose();
        added = true;
      }
      return added;
    };
    // The cost at the last kWindow iterations: the rate the start is making progress at.
    std::array<double, kWindow> history{};
    bool rebuild = true;
    const auto finish = [&](const char* why) {
      local.termination = why;
      local.variables = current.x;
      return local;
    };
    for (;;) {
      if (2.0 * current.cost <= goal) return finish("goal");
      if (rebuild) {  // the current point is new: is it already a solution? Then its normal equations.
        // The distance check from the residuals first: only then is the whole criterion
        // worth evaluating.
        if (reach.residuals_meet_distances(current.r)) {
          local.grade = reach.evaluate(request.targets, current.x, workspace);
          if (local.grade->reachable()) return finish("reachable");
          local.grade.reset();
        }
        live.clear();
        for (Index row = 0; row < m; ++row)
          if (is_live(current.r, row)) live.push_back(row);
        const auto k = static_cast<Index>(live.size());
        for (Index i = 0; i < k; ++i) {
          rows.row(i) = current.jacobian.row(live[static_cast<std::size_t>(i)]);
          residual_rows[i] = current.r[live[static_cast<std::size_t>(i)]];
        }
        normal.setZero();
        normal.selfadjointView<Eigen::Lower>().rankUpdate(rows.topRows(k).transpose());
        normal.triangularView<Eigen::StrictlyUpper>() = normal.transpose();
        gradient.noalias() = rows.topRows(k).transpose() * residual_rows.head(k);
        free.clear();
        double projected = 0.0;
        for (Index j = 0; j < n; ++j) {
          const bool at_lower = current.x[j] <= bounds.lower[j], at_upper = current.x[j] >= bounds.upper[j];
          if ((at_lower && at_upper) || (at_lower && gradient[j] > 0.0) || (at_upper && gradient[j] < 0.0)) continue;
          free.push_back(j);
          projected = std::max(projected, std::abs(gradient[j]));
        }
        if (free.empty() || projected <= kGradientTolerance) return finish("CONVERGENCE");
        rebuild = false;
        watched.clear();
      }
      if (local.iterations >= max_iterations()) return finish("NO_CONVERGENCE");
      if (request.stop_requested()) return finish("stopped");
      if (local.iterations >= kWindow &&
          stalled(history[local.iterations % kWindow], current.cost, goal, max_iterations() - local.iterations))
        return finish("stalled");
      history[local.iterations % kWindow] = current.cost;
      ++local.iterations;

      // The damped step over the free variables; a free variable on a bound that the step
      // would leave the box by is held too, and the step recomputed (at most n passes).
      bool solved = false;
      for (;;) {
        const auto f = static_cast<Index>(free.size());
        system.resize(f, f);
        step.resize(f);
        double largest = 0.0;
        for (Index a = 0; a < f; ++a) largest = std::max(largest, normal(free[a], free[a]));
        for (Index a = 0; a < f; ++a) {
          for (Index b = 0; b < f; ++b) system(a, b) = normal(free[a], free[b]);
          system(a, a) += damping * std::max(normal(free[a], free[a]), 1e-12 * largest + 1e-300);
          step[a] = -(watched.empty() ? gradient : watched_gradient)[free[a]];
        }
        factor.compute(system);
        if (factor.info() != Eigen::Success) break;
        step = factor.solve(step);
        std::size_t kept = 0;
        for (Index a = 0; a < f; ++a) {
          const Index j = free[a];
          const bool outward = (current.x[j] <= bounds.lower[j] && step[a] < 0.0) ||
                               (current.x[j] >= bounds.upper[j] && step[a] > 0.0);
          if (!outward) free[kept++] = j;
        }
        if (kept == free.size()) {
          solved = true;
          break;
        }
        free.resize(kept);
        if (free.empty()) return finish("CONVERGENCE");
      }
      bool accepted = false;
      if (solved) {
        trial.x = current.x;
        for (std::size_t a = 0; a < free.size(); ++a) trial.x[free[a]] += step[static_cast<Index>(a)];
        trial.x = trial.x.cwiseMax(bounds.lower).cwiseMin(bounds.upper);
        direction = trial.x - current.x;
        if (direction.norm() <= kParameterTolerance * (current.x.norm() + kParameterTolerance))
          return finish("CONVERGENCE");
        const auto k = static_cast<Index>(live.size());
        double predicted = -gradient.dot(direction) - 0.5 * (rows.topRows(k) * direction).squaredNorm();
        for (std::size_t w = 0; w < watched.size(); ++w) {  // hinges: only their positive part
          const double value = std::max(0.0, watched_value(w, direction));
          predicted -= 0.5 * value * value;
        }
        if (predicted > 0.0 && evaluate(trial)) {
          const double ratio = (current.cost - trial.cost) / predicted;
          if (ratio > 1e-4) {
            const double decrease = current.cost - trial.cost;
            std::swap(current, trial);
            accepted = rebuild = true;
            damping *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3));
            growth = 2.0;
            if (decrease <= kFunctionTolerance * (current.cost + decrease) && 2.0 * current.cost > goal)
              return finish("CONVERGENCE");
          } else if (watch_hinges_ && watch_new_hinges()) {
            continue;  // the same damping, the model now with the hinges this step met
          }
        }
      }
      if (!accepted) {
        damping *= growth;
        growth *= 2.0;
        if (damping > kMaxDamping) return finish("CONVERGENCE");
      }
    }
  }

 private:
  bool watch_hinges_ = true;
};

}  // namespace

REACHGRASP_PLUGIN(ik, lm,
                  "bounded least squares on the hand's forward kinematics: a small projected "
                  "Levenberg-Marquardt (Eigen), multi-start; the fast generic solver",
                  LmIk)
