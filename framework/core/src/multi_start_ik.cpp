#include "reachgrasp/multi_start_ik.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/program_options/options_description.hpp>

#include "reachgrasp/options.hpp"

namespace reachgrasp {

MultiStartIkSolver::MultiStartIkSolver(int max_iterations, std::string max_iterations_description)
    : max_iterations_(max_iterations) {
  options_
      .add<int>("max_iterations", &max_iterations_, std::move(max_iterations_description),
                [](int v) -> std::optional<std::string> {
                  if (v >= 1) return std::nullopt;
                  return "expected an integer >= 1";
                })
      .add<int>("starts", &starts_, "how many of the hand's starting postures to try after the warm start (>= 0; 0: all)",
                [](int v) -> std::optional<std::string> {
                  if (v >= 0) return std::nullopt;
                  return "expected an integer >= 0 (0: all)";
                });
}

std::string MultiStartIkSolver::capabilities() const {
  return "any hand exposing variables, bounds and Jacobians (fingertip positions; normals and collision bodies "
         "if it has them)";
}

Capability MultiStartIkSolver::supports(const Hand& hand) const {
  if (hand.variable_count() == 0 || hand.finger_count() == 0)
    return Capability::no(std::string("hand '") + hand.name() + "' has no variables or no fingers");
  return Capability::yes();
}

IkResult MultiStartIkSolver::do_solve(const Hand& hand, const IkRequest& request) const {
  const auto variables = static_cast<Eigen::Index>(hand.variable_count());
  Bounds bounds;
  hand.variable_bounds(bounds.lower, bounds.upper);
  if (bounds.lower.size() != variables || bounds.upper.size() != variables)
    throw std::logic_error("the hand's bounds do not have variable_count() entries");
  const auto clamp = [&](Eigen::VectorXd q) {
    for (Eigen::Index k = 0; k < variables; ++k) q[k] = std::clamp(q[k], bounds.lower[k], bounds.upper[k]);
    return q;
  };

  // The starts, in order: the warm start, then the hand's postures (up to `starts`),
  // asked of the hand only once the warm start has not reached the targets.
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
  const auto add_postures = [&] {
    std::vector<Eigen::VectorXd> postures = hand.starting_postures(request.targets);
    const std::size_t take =
        starts_ == 0 ? postures.size() : std::min(postures.size(), static_cast<std::size_t>(starts_));
    for (std::size_t k = 0; k < take; ++k) {
      if (postures[k].size() != variables) throw std::logic_error("a starting posture has the wrong size");
      starts.push_back(clamp(std::move(postures[k])));
      start_names.push_back("hand posture " + std::to_string(k));
    }
  };

  IkResult result;
  result.status = IkStatus::approximate;  // the framework re-grades it
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_start = 0, tried = 0;
  std::string best_termination;
  ReachWorkspace workspace;
  // Solves from starts [first, starts.size()) in turn; true once one is reachable.
  const auto solve_starts = [&](std::size_t first) {
    for (std::size_t s = first; s < starts.size(); ++s) {
      if (request.stop_requested() && tried > 0) return false;  // keep the best so far
      ++tried;
      LocalResult local = solve_from(hand, request, starts[s], bounds);
      result.iterations += local.iterations;
      const ReachReport grade =
          local.grade ? *local.grade : request.reachability->evaluate(request.targets, local.variables, workspace);
      const double merit = grade.cost + grade.violation;
      if (grade.reachable() || merit < best || result.variables.size() == 0) {
        best = merit;
        best_start = s;
        result.variables = std::move(local.variables);
        best_termination = std::move(local.termination);
      }
      if (grade.reachable()) return true;
    }
    return false;
  };
  if (!solve_starts(0) && !(request.stop_requested() && tried > 0)) {
    const std::size_t first_posture = starts.size();
    add_postures();
    solve_starts(first_posture);
  }
  result.starts = static_cast<int>(tried);
  if (starts.empty() || !std::isfinite(best)) {
    result.status = IkStatus::failed;
    result.message = starts.empty() ? "no start: no warm start and the hand gave no starting posture"
                                    : "no start gave a finite cost" +
                                          (best_termination.empty() ? "" : " (" + best_termination + ")");
    return result;
  }
  result.message = message_prefix() + "best of " + std::to_string(tried) + " of " + std::to_string(starts.size()) +
                   " starts: " + start_names[best_start] + " (" + best_termination + ")" + note;
  return result;
}

}  // namespace reachgrasp
