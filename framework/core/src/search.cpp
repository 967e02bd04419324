#include "reachgrasp/search.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <unordered_set>

#include "reachgrasp/error.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/planar_hull.hpp"
#include "reachgrasp/problem.hpp"
#include "reachgrasp/reachability.hpp"
#include "reachgrasp/sampler.hpp"
#include "reachgrasp/wrench.hpp"

namespace reachgrasp {

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::found: return "found";
    case SearchStatus::exhausted: return "exhausted";
    case SearchStatus::iteration_limit: return "iteration_limit";
    case SearchStatus::evaluation_limit: return "evaluation_limit";
    case SearchStatus::time_limit: return "time_limit";
    case SearchStatus::no_start: return "no_start";
    case SearchStatus::interrupted: return "interrupted";
    case SearchStatus::plugin_error: return "plugin_error";
  }
  return "unknown";
}

std::optional<OptionProblem> SearchOptions::problem() const {
  if (!(quality_ratio > 0.0 && quality_ratio <= 1.0)) return OptionProblem{"quality_ratio", "expected a number in (0, 1]"};
  if (auto found = reach.problem()) return found;
  if (max_iterations == 0) return OptionProblem{"max_iterations", "expected an integer >= 1"};
  if (max_evaluations == 0) return OptionProblem{"max_evaluations", "expected an integer >= 1"};
  if (!(max_seconds > 0.0)) return OptionProblem{"max_seconds", "expected a number > 0"};
  if (max_starts == 0) return OptionProblem{"max_starts", "expected an integer >= 1"};
  if (start_candidates == 0) return OptionProblem{"start_candidates", "expected an integer >= 1"};
  if (hand_starts == 0) return OptionProblem{"hand_starts", "expected an integer >= 1"};
  if (max_assignments == 0) return OptionProblem{"max_assignments", "expected an integer >= 1"};
  return std::nullopt;
}

namespace {

// contact_targets into `targets`, reusing its storage.
void fill_contact_targets(const ContactSurface& surface, const Grasp& grasp, ContactTargets& targets) {
  surface.gather(grasp, targets.points, targets.normals);
}

}  // namespace

ContactTargets contact_targets(const ContactSurface& surface, const Grasp& grasp) {
  ContactTargets targets;
  fill_contact_targets(surface, grasp, targets);
  return targets;
}

HandConfiguration describe_configuration(const Hand& hand, const Eigen::VectorXd& q) {
  HandConfiguration configuration = hand.describe(q);
  configuration.bodies = hand.collision_bodies();
  if (!configuration.bodies.empty()) {
    BodyPoses poses;
    hand.body_poses(q, poses, false);
    configuration.body_poses = std::move(poses.poses);
  }
  return configuration;
}

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kNoBox = static_cast<std::size_t>(-1);

// The explored boxes, indexed for membership: per finger and contact, a row with one bit
// per box whose region for that finger holds the contact. A grasp lies in box b iff bit b
// is set in the rows of all its (finger, contact) pairs, so a test against every box is
// an AND of n rows of ⌈boxes / 64⌉ words instead of a loop over the boxes. Each row's
// words are contiguous (rows of `stride_` words, which doubles as boxes are added).
class BoxIndex {
 public:
  BoxIndex(std::size_t fingers, std::size_t ring) : fingers_(fingers), ring_(ring) {}

  std::size_t size() const { return count_; }
  void add(const RegionSet& box) {
    const std::size_t b = count_++;
    if (b / 64 == stride_) grow();
    const std::uint64_t bit = std::uint64_t{1} << (b % 64);
    for (std::size_t i = 0; i < fingers_; ++i) {
      const ContactRegion& region = box.region(i);
      for (std::size_t offset = 0; offset < region.size(); ++offset)
        bits_[(i * ring_ + region.at(offset)) * stride_ + b / 64] |= bit;
    }
  }
  // Whether a box in [first, end) other than `skip` holds the grasp whose finger i takes
  // contact grasp[order[i]] (order: a permutation, or null for the identity).
  bool contains(const Grasp& grasp, const std::vector<std::size_t>* order, std::size_t first, std::size_t end,
                std::size_t skip = static_cast<std::size_t>(-1)) const {
    end = std::min(end, count_);
    if (first >= end) return false;
    std::array<const std::uint64_t*, kMaxFingers> rows;
    for (std::size_t i = 0; i < fingers_; ++i) rows[i] = &bits_[(i * ring_ + grasp[order ? (*order)[i] : i]) * stride_];
    for (std::size_t w = first / 64; w * 64 < end; ++w) {
      std::uint64_t bits = ~std::uint64_t{0};
      if (w == first / 64) bits &= ~std::uint64_t{0} << (first % 64);
      if (end < (w + 1) * 64) bits &= (std::uint64_t{1} << (end % 64)) - 1;
      if (skip / 64 == w) bits &= ~(std::uint64_t{1} << (skip % 64));
      for (std::size_t i = 0; i < fingers_; ++i) bits &= rows[i][w];
      if (bits != 0) return true;
    }
    return false;
  }

 private:
  void grow() {
    const std::size_t stride = std::max<std::size_t>(1, 2 * stride_);
    std::vector<std::uint64_t> bits(fingers_ * ring_ * stride, 0);
    for (std::size_t row = 0; row < fingers_ * ring_; ++row)
      std::copy_n(bits_.begin() + static_cast<std::ptrdiff_t>(row * stride_), stride_,
                  bits.begin() + static_cast<std::ptrdiff_t>(row * stride));
    bits_.swap(bits);
    stride_ = stride;
  }

  std::size_t fingers_, ring_, count_ = 0;
  std::size_t stride_ = 0;           // words per row
  std::vector<std::uint64_t> bits_;  // row (finger i, contact c) at (i * ring + c) * stride_
};

// Ends the walk early: a limit was reached or a reachable grasp found.
struct StopSearch {
  SearchStatus status;
};

// Accumulates the wall time of one phase while in scope.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& seconds) : seconds_(seconds), begin_(Clock::now()) {}
  ~PhaseTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - begin_).count(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& seconds_;
  Clock::time_point begin_;
};

// A node of the list L: a grasp to expand, ordered by merit (R plus the violation of
// the other checks, IkResult::merit), then by queueing order.
struct Node {
  double merit;
  std::size_t order;
  Grasp grasp;
  std::size_t parent_box;  // index of the box whose vertex it is (none for a start)
  bool operator>(const Node& other) const {
    return merit != other.merit ? merit > other.merit : order > other.order;
  }
};

class Search {
 public:
  Search(const GraspProblem& problem, const Hand& hand, const ForceClosureTest& fc_test, const BoxSampler& sampler,
         const IkSolver& ik, const SearchOptions& options)
      : problem_(problem), surface_(problem.surface()), planar_(problem.planar()), hand_(hand), fc_test_(fc_test),
        sampler_(sampler), ik_(ik), options_(options), reachability_(hand, problem.solid(), options.reach, problem.support()),
        random_(options.seed),
        assignments_(hand.distinct_assignments()), began_(Clock::now()),
        stop_(options.interrupt, began_ + std::chrono::duration_cast<Clock::duration>(
                                              std::chrono::duration<double>(std::min(options.max_seconds, 1e9)))),
        boxes_(hand.finger_count(), problem.size()) {
    reachability_.check_kinematics();  // a hand of broken kinematics: plugin_error, before any IK
    result_.assignments = assignments_.size();
    std::vector<std::size_t> permutation(hand.finger_count());
    std::iota(permutation.begin(), permutation.end(), std::size_t{0});
    do all_permutations_.push_back(permutation);
    while (std::next_permutation(permutation.begin(), permutation.end()));
  }

  SearchResult run() {
    try {
      for (std::size_t start = 0; start < options_.max_starts; ++start) explore_from_start(start);
      result_.status = SearchStatus::exhausted;
      result_.message = "explored the graspable region of " + std::to_string(result_.starts.size()) +
                        " start(s) without finding a reachable grasp" + abandoned_note();
    } catch (const StopSearch& stop) {
      result_.status = stop.status;
    } catch (const PluginError& error) {
      result_.status = SearchStatus::plugin_error;
      result_.message = error.what();
    }
    if (result_.status != SearchStatus::found && best_.has_value()) report_grasp(*best_, best_assignment_);
    result_.timing = {{"start_selection", start_seconds_}, {"icrs", icrs_seconds_}, {"sampling", sampling_seconds_},
                      {"cost", cost_seconds_}, {"search", seconds_since_begin()}};
    return std::move(result_);
  }

 private:
  double seconds_since_begin() const { return std::chrono::duration<double>(Clock::now() - began_).count(); }

  std::string abandoned_note() const {
    if (abandoned_starts_ == 0) return "";
    return " (" + std::to_string(abandoned_starts_) + " of them abandoned after restart_after = " +
           std::to_string(options_.restart_after) + " ICRS without a lower merit)";
  }

  // Ends the search once its stop token (the one the IK polls) asks to.
  void check_time() {
    if (!stop_.stop_requested()) return;
    if (options_.interrupt && options_.interrupt->load()) {
      result_.message = "interrupted";
      throw StopSearch{SearchStatus::interrupted};
    }
    result_.message = "stopped after max_seconds = " + std::to_string(options_.max_seconds) + " s";
    throw StopSearch{SearchStatus::time_limit};
  }

  // The IK of a grasp (finger order), evaluated once per grasp: its cost R, its checks
  // and its merit. Contacts the fingertips cannot touch at once get no IK: a failed
  // result (never reachable, never a warm start) with the reason. A grasp not known to be
  // force closure (`force_closure` false: met while closing the hand) is never the
  // cheapest the search reports.
  const IkResult& cost(const Grasp& grasp, const Eigen::VectorXd* warm_start, bool force_closure = true) {
    if (auto known = costs_.find(grasp); known != costs_.end()) return known->second;
    IkRequest request{contact_targets(surface_, grasp), warm_start, &reachability_, &stop_};
    std::string why;
    if (!reachability_.contacts_compatible(request.targets, &why)) {
      ++result_.incompatible;
      IkResult skipped;
      skipped.cost = std::numeric_limits<double>::infinity();
      skipped.reach.violation = skipped.cost;
      skipped.starts = 0;
      skipped.message = "not evaluated: " + why;
      return costs_.emplace(grasp, std::move(skipped)).first->second;
    }
    if (result_.evaluations >= options_.max_evaluations) {
      result_.message = "stopped after max_evaluations = " + std::to_string(options_.max_evaluations);
      throw StopSearch{SearchStatus::evaluation_limit};
    }
    PhaseTimer timer(cost_seconds_);
    ++result_.evaluations;
    report_progress();
    const IkResult& ik = costs_.emplace(grasp, ik_.solve(hand_, request)).first->second;
    result_.ik_solves += static_cast<std::size_t>(ik.starts);
    if (ik.merit() < start_best_merit_) start_best_merit_ = ik.merit(), icrs_without_progress_ = 0;
    if (force_closure && (!best_ || ik.merit() < costs_.at(*best_).merit())) {
      best_ = grasp;
      best_assignment_ = current_assignment_;
    }
    if (!reachable(ik)) check_time();  // after each IK (one stopped early ends the search here)
    return ik;
  }

  bool reachable(const IkResult& ik) const { return ik.status == IkStatus::solved; }

  [[noreturn]] void found(const Grasp& grasp) {
    report_grasp(grasp, current_assignment_);
    result_.message = "reachable grasp " + grasp.to_string() + " with R = " + std::to_string(result_.ik.cost);
    throw StopSearch{SearchStatus::found};
  }

  void report_grasp(const Grasp& grasp, std::size_t assignment) {
    result_.has_grasp = true;
    result_.grasp = grasp;
    result_.assignment = assignments_[assignment];
    result_.ik = costs_.at(grasp);
    result_.quality = problem_.quality(grasp);
    // A failed IK has no configuration to describe.
    result_.hand = result_.ik.status == IkStatus::failed ? HandConfiguration{}
                                                         : describe_configuration(hand_, result_.ik.variables);
  }

  // Whether some finger ordering of `grasp` lies in one of the explored boxes
  // [first, end).
  bool covered(const Grasp& grasp, std::size_t first, std::size_t end) const {
    for (const auto& permutation : all_permutations_)
      if (boxes_.contains(grasp, &permutation, first, end)) return true;
    return false;
  }

  // DESIGN §1.6 step 1 (and step 4, restarts): the best-ε FC grasp among
  // start_candidates random FC grasps outside every explored box whose contacts the
  // fingertips can touch at once (distinct points; sphere tips that do not intersect).
  //
  // On a contour, FC and ε of a candidate come from the framework's exact planar hull
  // (PlanarHull, a microsecond: the ICRS needs that verdict of its seed anyway), asked only
  // of the draws that certainly_not_force_closure and the boxes leave; the selected fc_test
  // confirms the chosen start, and a start it refuses is dropped for the next best. In 3-D
  // (where the exact hull takes milliseconds) the selected fc_test judges each candidate
  // and its margin stands for ε (`lp` and `simplex`: the LP's d*; `qhull`: ε). The
  // random FC grasps drawn for one start that were not chosen stay in a pool for the
  // next: a restart first drops those that the boxes explored since lie in, then draws
  // only as many new ones as it lacks. The pool's grasps are independent uniform draws
  // among the FC grasps outside the boxes, as fresh ones would be, so the choice has the
  // same law as drawing start_candidates anew.
  std::optional<Grasp> pick_start() {
    PhaseTimer timer(start_seconds_);
    std::erase_if(pool_, [&](const Candidate& c) { return covered(c.grasp, pool_boxes_, boxes_.size()); });
    pool_boxes_ = boxes_.size();

    const std::size_t fingers = hand_.finger_count();
    if (planar_ && fingers == 2 && !pairs_) pairs_.emplace(planar_->wrenches());
    if (pairs_ && pairs_->size() == 0) return std::nullopt;  // no two cones span the forces
    std::uniform_int_distribution<std::size_t> contact(0, problem_.size() - 1);
    std::uniform_int_distribution<std::size_t> position(0, pairs_ ? pairs_->positions() - 1 : 0),
        offset(0, pairs_ ? pairs_->most_partners() - 1 : 0);
    const std::size_t max_draws = 200 * options_.start_candidates + 10000;
    std::size_t draw = 0;
    GraspWrenches w;
    ContactTargets targets;
    for (;;) {
      for (; draw < max_draws && pool_.size() < options_.start_candidates; ++draw) {
        if (draw % 256 == 0) check_time();
        Grasp grasp;
        if (pairs_) {  // a uniform slot of the table; an empty one counts as a draw
          std::optional<Grasp> pair = pairs_->at(position(random_), offset(random_));
          if (!pair) continue;
          grasp = *pair;
        } else {
          for (std::size_t i = 0; i < fingers; ++i) grasp.push_back(contact(random_));
        }
        // FC, outside the explored boxes, with contacts the fingertips can touch at once:
        // the cheapest tests first (the certificate: for two fingers the line between
        // them, else certainly_not_force_closure after the boxes' bit rows), the hull last.
        ++result_.fc_calls;
        if (pairs_ && !pairs_->may_close(grasp)) continue;
        if (covered(grasp, 0, boxes_.size())) continue;
        if (planar_) {
          planar_->wrenches().grasp_wrenches(grasp, w);
          if (!pairs_ && certainly_not_force_closure(w)) continue;
        }
        fill_contact_targets(surface_, grasp, targets);
        if (!reachability_.contacts_compatible(targets)) continue;
        if (!planar_) {
          const FcResult fc = problem_.evaluate(fc_test_, grasp);
          if (fc.status == FcStatus::force_closure) pool_.push_back({grasp, fc.margin});
          continue;
        }
        const GraspQuality quality = hull_quality(PlanarHull(w));
        if (quality.status != FcStatus::force_closure) continue;
        pool_.push_back({grasp, quality.epsilon});
      }
      if (pool_.empty()) return std::nullopt;
      if (options_.start_choice == SearchOptions::StartChoice::hand && !planar_) return close_hand_onto_best();
      // The best ε (the first drawn on ties); the pool never holds more than start_candidates.
      const auto best = std::max_element(pool_.begin(), pool_.end(), [](const Candidate& a, const Candidate& b) {
        return a.epsilon < b.epsilon;
      });
      const Grasp chosen = best->grasp;
      pool_.erase(best);
      if (!planar_) return chosen;  // the fc_test's own verdict
      ++result_.fc_calls;
      if (problem_.evaluate(fc_test_, chosen).status == FcStatus::force_closure) return chosen;
    }
  }

  // start_choice hand: the hand closed onto the hand_starts best-margin candidates of the
  // pool (they leave it), each in turn solved, its fingertips moved to the surface vertices
  // nearest to them (outside the boxes, touchable at once) and solved again, until they
  // stay or after kClosings solves. The force-closure grasp of least merit met is the
  // start; the others met on the way are never the search's grasp.
  static constexpr int kClosings = 4;
  Grasp close_hand_onto_best() {
    std::sort(pool_.begin(), pool_.end(), [](const Candidate& a, const Candidate& b) { return a.epsilon > b.epsilon; });
    const std::size_t seeds = std::min(options_.hand_starts, pool_.size());
    std::optional<Grasp> best;
    double best_merit = std::numeric_limits<double>::infinity();
    FingertipKinematics kinematics;
    ContactTargets targets;
    current_assignment_ = 0;
    for (std::size_t s = 0; s < seeds; ++s) {
      Grasp grasp = pool_[s].grasp;
      Eigen::VectorXd warm;
      for (int closing = 0; closing < kClosings; ++closing) {
        const bool force_closure = closing == 0 || is_force_closure(grasp);
        const IkResult& ik = cost(grasp, warm.size() ? &warm : nullptr, force_closure);
        if (force_closure && ik.merit() < best_merit) best = grasp, best_merit = ik.merit();
        if ((force_closure && reachable(ik)) || ik.variables.size() != static_cast<Eigen::Index>(hand_.variable_count()))
          break;
        hand_.forward_kinematics(ik.variables, kinematics, false);
        Grasp touched;
        for (Eigen::Index i = 0; i < kinematics.positions.cols(); ++i)
          touched.push_back(surface_.nearest(kinematics.positions.col(i)));
        fill_contact_targets(surface_, touched, targets);
        if (touched == grasp || covered(touched, 0, boxes_.size()) || !reachability_.contacts_compatible(targets)) break;
        warm = ik.variables;
        grasp = touched;
      }
      if (best_merit == 0.0) break;
    }
    if (!best) best = pool_.front().grasp;  // no merit finite: the best-margin candidate
    pool_.erase(pool_.begin(), pool_.begin() + static_cast<std::ptrdiff_t>(seeds));
    return *best;
  }

  bool is_force_closure(const Grasp& grasp) {
    ++result_.fc_calls;
    return problem_.evaluate(fc_test_, grasp).status == FcStatus::force_closure;
  }

  void explore_from_start(std::size_t start) {
    std::optional<Grasp> g0;
    if (start == 0 && options_.start) {
      g0 = options_.start;
      ++result_.fc_calls;
      const FcResult fc = problem_.evaluate(fc_test_, *g0);
      if (fc.status != FcStatus::force_closure) {
        result_.message = "the given start " + g0->to_string() + " is not force closure (" + to_string(fc.status) +
                          (fc.message.empty() ? "" : ": " + fc.message) + ")";
        throw StopSearch{SearchStatus::no_start};
      }
      std::string why;
      if (!reachability_.contacts_compatible(contact_targets(surface_, *g0), &why)) {
        result_.message = "the given start " + g0->to_string() + " cannot be touched by the fingertips at once: " + why;
        throw StopSearch{SearchStatus::no_start};
      }
    } else {
      g0 = pick_start();
    }
    if (!g0) {
      if (start == 0) {
        result_.message = "no force-closure grasp found among random grasps to start from";
        throw StopSearch{SearchStatus::no_start};
      }
      result_.message = "no force-closure start left outside the " + std::to_string(boxes_.size()) +
                        " boxes explored" + abandoned_note();
      throw StopSearch{SearchStatus::exhausted};
    }
    result_.starts.push_back(*g0);
    report_progress();
    start_best_merit_ = std::numeric_limits<double>::infinity();
    icrs_without_progress_ = 0;

    // DESIGN §1.6 step 2: every distinct finger assignment tried, cheapest first. An
    // assignment that reaches the start ends the search at once (the rest need no IK).
    std::vector<std::pair<double, std::size_t>> order;
    for (const std::size_t a : assignments_to_try(*g0)) {
      current_assignment_ = a;
      const Grasp assigned = g0->permuted(assignments_[a]);
      const IkResult& ik = cost(assigned, nullptr);
      if (start == 0 && a == 0) result_.first_start_ik = ik;
      if (reachable(ik)) found(assigned);
      order.emplace_back(ik.merit(), a);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    if (start == 0) result_.first_start_ik = costs_.at(g0->permuted(assignments_[order.front().second]));
    for (const auto& [seed_cost, a] : order) {
      current_assignment_ = a;
      if (!walk(g0->permuted(assignments_[a]), start)) {
        ++abandoned_starts_;
        return;
      }
    }
  }

  // The assignments of `start` to try (indices into assignments_): all of them, or, beyond
  // max_assignments, the max_assignments whose best starting posture leaves the fingertips
  // nearest the assigned contacts (the sum of squared distances; ties in the hand's order).
  std::vector<std::size_t> assignments_to_try(const Grasp& start) {
    std::vector<std::size_t> tried(assignments_.size());
    std::iota(tried.begin(), tried.end(), std::size_t{0});
    if (assignments_.size() > options_.max_assignments) {
      std::vector<double> misfit(assignments_.size());
      FingertipKinematics kinematics;
      ContactTargets targets;
      for (std::size_t a = 0; a < assignments_.size(); ++a) {
        fill_contact_targets(surface_, start.permuted(assignments_[a]), targets);
        hand_.forward_kinematics(hand_.starting_postures(targets).front(), kinematics, false);
        misfit[a] = (kinematics.positions - targets.points).squaredNorm();
      }
      std::stable_sort(tried.begin(), tried.end(), [&](std::size_t x, std::size_t y) { return misfit[x] < misfit[y]; });
      tried.resize(options_.max_assignments);
    }
    result_.assignments_tried = tried.size();
    return tried;
  }

  // DESIGN §1.6 steps 2-3 from one grasp in finger order. False when the walk stagnated
  // (restart_after): the start is abandoned.
  bool walk(const Grasp& g0, std::size_t start) {
    if (reachable(cost(g0, nullptr))) found(g0);
    std::priority_queue<Node, std::vector<Node>, std::greater<>> list;
    std::unordered_set<Grasp, GraspHash> queued{g0};
    std::size_t order = 0;
    list.push({costs_.at(g0).merit(), order++, g0, kNoBox});
    std::vector<Grasp> candidates;
    while (!list.empty()) {
      if (result_.iterations >= options_.max_iterations) {
        result_.message = "stopped after max_iterations = " + std::to_string(options_.max_iterations) + " ICRS";
        throw StopSearch{SearchStatus::iteration_limit};
      }
      check_time();
      const Node node = list.top();
      list.pop();
      // A vertex inside a box other than its own stands for ground already covered
      // (DESIGN §1.6): boxes computed since it was queued may have covered it.
      if (covered_by_other_box(node.grasp, node.parent_box)) continue;
      ++result_.iterations;
      IndependentContactRegions regions = [&] {
        PhaseTimer timer(icrs_seconds_);
        return problem_.regions(node.grasp, options_.quality_ratio);
      }();
      if (regions.status != FcStatus::force_closure) continue;  // a vertex FC only within rounding
      const RegionSet box = regions.box;
      const IkResult& node_ik = costs_.at(node.grasp);
      result_.icrs.push_back({std::move(regions), node_ik.cost, node_ik.reach.violation, start, current_assignment_});
      report_progress();
      const std::size_t box_index = boxes_.size();
      boxes_.add(box);
      // Candidates start from the configuration of the grasp they came from (a reference
      // into the memo, which never moves its elements).
      const IkResult& parent_ik = costs_.at(node.grasp);
      const Eigen::VectorXd* parent = parent_ik.status == IkStatus::failed ? nullptr : &parent_ik.variables;

      {
        PhaseTimer timer(sampling_seconds_);
        sampler_.sample(box, random_, candidates);
      }
      for (const Grasp& sample : candidates)
        if (reachable(cost(sample, parent))) found(sample);

      box.representatives(candidates);
      for (const Grasp& vertex : candidates) {
        const IkResult& ik = cost(vertex, parent);
        if (reachable(ik)) found(vertex);
        if (queued.count(vertex) || covered_by_other_box(vertex, box_index)) continue;
        queued.insert(vertex);
        list.push({ik.merit(), order++, vertex, box_index});
      }
      if (options_.restart_after > 0 && ++icrs_without_progress_ >= options_.restart_after) return false;
    }
    return true;
  }

  // Whether `grasp` lies in an explored box other than box `own`.
  bool covered_by_other_box(const Grasp& grasp, std::size_t own) const {
    return boxes_.contains(grasp, nullptr, 0, boxes_.size(), own);
  }

  const GraspProblem& problem_;
  const ContactSurface& surface_;
  const PlanarProblem* planar_;  // null in 3-D
  const Hand& hand_;
  const ForceClosureTest& fc_test_;
  const BoxSampler& sampler_;
  const IkSolver& ik_;
  void report_progress() const {
    if (SearchProgress* progress = options_.progress) {
      progress->starts.store(result_.starts.size(), std::memory_order_relaxed);
      progress->icrs.store(result_.icrs.size(), std::memory_order_relaxed);
      progress->evaluations.store(result_.evaluations, std::memory_order_relaxed);
    }
  }

  const SearchOptions& options_;
  Reachability reachability_;
  RandomEngine random_;
  std::vector<std::vector<std::size_t>> assignments_;
  std::vector<std::vector<std::size_t>> all_permutations_;
  Clock::time_point began_;
  StopToken stop_;  // what every IK call polls: the interrupt and max_seconds

  SearchResult result_;
  std::unordered_map<Grasp, IkResult, GraspHash> costs_;
  BoxIndex boxes_;  // the boxes explored so far, in generation order
  // Start candidates not chosen yet (DESIGN §1.6 step 4): FC, compatible, in draw order,
  // outside the boxes [0, pool_boxes_).
  struct Candidate {
    Grasp grasp;
    double epsilon;
  };
  std::vector<Candidate> pool_;
  std::size_t pool_boxes_ = 0;
  std::optional<TwoFingerPairs> pairs_;  // two fingers: where start draws come from, built at the first
  std::optional<Grasp> best_;
  std::size_t best_assignment_ = 0;
  std::size_t current_assignment_ = 0;
  // The current start's lowest merit, the ICRS computed since, and the starts abandoned.
  double start_best_merit_ = std::numeric_limits<double>::infinity();
  std::size_t icrs_without_progress_ = 0, abandoned_starts_ = 0;
  double start_seconds_ = 0, icrs_seconds_ = 0, sampling_seconds_ = 0, cost_seconds_ = 0;
};

}  // namespace

SearchResult search_reachable_grasp(const GraspProblem& problem, const Hand& hand, const ForceClosureTest& fc_test,
                                    const BoxSampler& sampler, const IkSolver& ik, const SearchOptions& options) {
  try {
    // Its members ask the hand for its assignments and collision bodies.
    Search search(problem, hand, fc_test, sampler, ik, options);
    return search.run();  // which turns the plugins' errors during the walk into its status
  } catch (const PluginError& error) {
    SearchResult result;
    result.status = SearchStatus::plugin_error;
    result.message = error.what();
    result.timing = {{"search", 0.0}};
    return result;
  }
}

}  // namespace reachgrasp
