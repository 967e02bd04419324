#pragma once
// The search for a force-closure grasp reachable by a hand (DESIGN §1.6; paper §3.3).

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/independent_contact_regions.hpp"

namespace reachgrasp {

class ForceClosureTest;
class BoxSampler;
class GraspProblem;

// What a search has done so far, for a progress display in another thread.
struct SearchProgress {
  std::atomic<std::size_t> starts{0}, icrs{0}, evaluations{0};
};

// The [search] section of an experiment file.
struct SearchOptions {
  std::uint64_t seed = 1;               // drives all randomness of a run
  double quality_ratio = 0.5;           // ρ/ε0 of every ICRS, in (0, 1]
  ReachCriterion reach;                 // when a configuration executes a grasp (DESIGN §1.5)
  std::size_t max_iterations = 1000;    // ICRS computed, in all, >= 1
  std::size_t max_evaluations = 100000; // reachability costs evaluated (IK solves), >= 1
  double max_seconds = 60.0;            // wall time of the search (s), > 0
  std::size_t max_starts = 10;          // starting FC grasps (graspable regions explored), >= 1
  std::size_t start_candidates = 100;   // random FC grasps drawn to pick a start from (best ε), >= 1
  // How a start is picked when none is given (DESIGN §1.6 step 1): the best-margin
  // candidate (random), or, by default on a 3-D object, the candidate the hand reaches
  // best once closed onto the surface (hand: of the hand_starts best-margin candidates,
  // each is solved, its fingertips are moved to the surface vertices nearest to them and
  // solved again, up to 4 times; the force-closure grasp of least merit met this way is
  // the start).
  enum class StartChoice { random, hand };
  StartChoice start_choice = StartChoice::random;
  std::size_t hand_starts = 8;          // start_choice hand: candidates the hand is closed onto, >= 1
  // Finger assignments tried at each start (DESIGN §1.6 step 2), >= 1: a hand with more
  // distinct assignments than this (five fingers: 120) tries those whose best starting
  // posture, fitted to the assigned contacts by the hand (Hand::starting_postures, no IK),
  // leaves its fingertips nearest them; 24 (4!): every assignment of up to four fingers.
  std::size_t max_assignments = 24;
  // A start whose walk has computed this many ICRS in a row without evaluating a grasp of
  // lower merit than its best so far is abandoned, and the search restarts (DESIGN §1.6
  // step 4, on stagnation instead of exhaustion); 0: never (the paper's walk).
  std::size_t restart_after = 0;
  std::optional<Grasp> start;           // the first start, in finger order (to reproduce a figure)
  // Not from the experiment file: a flag (set e.g. on SIGINT) that stops the search early
  // with status `interrupted`; the IK calls poll it too. load_experiment takes it from the
  // stop token it is given.
  const std::atomic<bool>* interrupt = nullptr;
  SearchProgress* progress = nullptr;  // not from the file either: updated as the search goes, if given

  // The first field out of range (the criterion's included): its key and what is expected
  // (as Plugin::validate()), never a message to take apart.
  std::optional<OptionProblem> problem() const;
};

enum class SearchStatus {
  found,             // a reachable FC grasp
  exhausted,         // every graspable region started from was explored or abandoned (max_starts or no start left)
  iteration_limit,   // max_iterations ICRS computed
  evaluation_limit,  // max_evaluations costs evaluated
  time_limit,        // max_seconds elapsed
  no_start,          // no force-closure grasp to start from was found
  interrupted,       // SearchOptions::interrupt was set
  plugin_error,      // a plugin threw or broke its contract outside the IK (the message names it)
};
const char* to_string(SearchStatus status);

// One ICRS of the walk, in generation order (what the paper's figures show).
struct IcrsRecord {
  IndependentContactRegions regions;  // seed (finger order), box, ε0, ρ
  double seed_cost = 0.0;             // R of the seed
  double seed_violation = 0.0;        // ReachReport::violation of the seed (its merit is the sum)
  std::size_t start = 0;              // which start (0-based) it belongs to
  std::size_t assignment = 0;         // index into Hand::distinct_assignments()
};

// One phase's wall time.
struct PhaseTiming {
  std::string phase;
  double seconds = 0.0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::no_start;
  std::string message;

  // The reachable grasp when found; otherwise the cheapest grasp evaluated (if any).
  bool has_grasp = false;
  Grasp grasp;                 // contacts in finger order
  std::vector<std::size_t> assignment;  // finger i took contact assignment[i] of its start
  GraspQuality quality;        // FC status and ε of `grasp`
  IkResult ik;                 // IK of `grasp`; ik.cost is R
  HandConfiguration hand;      // the hand's report of ik.variables

  std::vector<Grasp> starts;   // the starting FC grasps, in order (finger order)
  std::optional<IkResult> first_start_ik;  // the hand at the first start (figures)
  std::vector<IcrsRecord> icrs;
  std::size_t iterations = 0;   // ICRS computed
  std::size_t evaluations = 0;  // reachability costs evaluated (IK calls)
  std::size_t ik_solves = 0;    // local IK solves run by those calls (IkResult::starts summed)
  std::size_t fc_calls = 0;     // FC tests of start selection: the framework's of each candidate, the fc_test's of each start
  std::size_t incompatible = 0; // grasps skipped: fingertips cannot touch those contacts at once
  std::size_t assignments = 0;  // the hand's distinct finger assignments ...
  std::size_t assignments_tried = 0;  // ... and how many each start tried (max_assignments at most)
  std::vector<PhaseTiming> timing;  // seconds per phase, "search" is the whole call
};

// Runs the search of DESIGN §1.6 on a problem, with one plugin of each kind. All
// arguments must outlive the call; none is modified. Never throws for numerical trouble
// or a plugin's fault: those become a status.
SearchResult search_reachable_grasp(const GraspProblem& problem, const Hand& hand, const ForceClosureTest& fc_test,
                                    const BoxSampler& sampler, const IkSolver& ik, const SearchOptions& options);

// The contact targets of a grasp in finger order: points and inward normals.
ContactTargets contact_targets(const ContactSurface& surface, const Grasp& grasp);

// The hand's report of configuration q with its collision bodies added (for result.json
// and figures).
HandConfiguration describe_configuration(const Hand& hand, const Eigen::VectorXd& q);

}  // namespace reachgrasp
