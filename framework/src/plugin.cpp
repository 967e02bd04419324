// Out-of-line parts of the plugin interfaces: virtual destructors (the key functions
// that anchor their type information in the framework library), defaults, and the
// public non-virtual entry points that validate, time and catch.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <boost/program_options/options_description.hpp>

#include "reachgrasp/error.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin.hpp"
#include "reachgrasp/sampler.hpp"

namespace po = boost::program_options;

namespace reachgrasp {

const PluginDescriptor Plugin::kUnnamed{kPluginAbiVersion, "", "unnamed", ""};

Plugin::~Plugin() = default;
void Plugin::declare_options(po::options_description&) {}
std::optional<OptionProblem> Plugin::validate() const { return std::nullopt; }
std::string Plugin::capabilities() const { return {}; }

void set_plugin_descriptor(Plugin& plugin, const PluginDescriptor& descriptor) {
  plugin.descriptor_ = &descriptor;
}

// --- Hand --------------------------------------------------------------------
Hand::~Hand() = default;

std::vector<std::vector<std::size_t>> Hand::distinct_assignments() const {
  std::vector<std::size_t> permutation(finger_count());
  std::iota(permutation.begin(), permutation.end(), std::size_t{0});
  std::vector<std::vector<std::size_t>> all;
  do all.push_back(permutation);
  while (std::next_permutation(permutation.begin(), permutation.end()));
  return all;
}

void Hand::body_poses(const Eigen::VectorXd&, BodyPoses&, bool) const {
  throw std::logic_error(std::string("hand '") + name() + "' has no collision bodies");
}

const char* to_string(BodyShape shape) {
  switch (shape) {
    case BodyShape::sphere: return "sphere";
    case BodyShape::capsule: return "capsule";
    case BodyShape::box: return "box";
  }
  return "unknown";
}

Eigen::VectorXd Hand::closed_form_ik(const ContactTargets&) const {
  throw std::logic_error(std::string("hand '") + name() + "' has no closed-form inverse kinematics");
}

// --- ForceClosureTest ----------------------------------------------------------
ForceClosureTest::~ForceClosureTest() = default;

Capability ForceClosureTest::supports(std::size_t, std::size_t, std::size_t) const { return Capability::yes(); }

FcResult ForceClosureTest::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches,
                                    std::size_t wrenches_per_contact) const {
  if (wrenches_per_contact == 0 || wrenches.cols() % static_cast<Eigen::Index>(wrenches_per_contact) != 0)
    return {FcStatus::degenerate, 0.0, "wrench count is not a multiple of the wrenches per contact"};
  if (!wrenches.allFinite()) return {FcStatus::degenerate, 0.0, "non-finite wrenches"};
  try {
    return do_evaluate(wrenches, wrenches_per_contact);
  } catch (const std::exception& error) {
    return {FcStatus::degenerate, 0.0, std::string(name()) + ": " + error.what()};
  } catch (...) {
    return {FcStatus::degenerate, 0.0, std::string(name()) + ": unknown exception"};
  }
}

// --- BoxSampler ------------------------------------------------------------------
BoxSampler::~BoxSampler() = default;

void BoxSampler::declare_options(po::options_description& options) {
  options.add_options()("samples", option(&samples_),
                        "B, grasps tested in each box before its vertices (>= 0)");
}

std::optional<OptionProblem> BoxSampler::validate() const {
  if (samples_ > 1000000) return OptionProblem{"samples", "expected at most 1000000"};
  return std::nullopt;
}

void BoxSampler::sample(const GraspBox& box, RandomEngine& random, std::vector<Grasp>& out) const {
  out.clear();
  if (samples_ == 0 || box.finger_count() == 0) return;
  const std::string who = std::string("sampler '") + name() + "': sample: ";
  try {
    do_sample(box, random, out);
  } catch (const std::exception& error) {
    throw PluginError(who + error.what());
  } catch (...) {
    throw PluginError(who + "unknown exception");
  }
  const auto wanted = static_cast<std::size_t>(std::min<double>(static_cast<double>(samples_), box.grasp_count()));
  if (out.size() > wanted) out.resize(wanted);
  // A sampler outside its box would break the search's guarantee (samples are FC
  // because they are in the box): refuse it loudly rather than test a wrong grasp.
  for (const Grasp& grasp : out) {
    if (box.contains(grasp)) continue;
    std::string regions;
    for (const CircularInterval& region : box.regions())
      regions += (regions.empty() ? "[" : " x [") + std::to_string(region.lo()) + ", " + std::to_string(region.hi()) + "]";
    throw PluginError(who + "returned " + grasp.to_string() + ", outside its box " + regions);
  }
}

// --- IkSolver ---------------------------------------------------------------------
const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::solved: return "solved";
    case IkStatus::approximate: return "approximate";
    case IkStatus::failed: return "failed";
  }
  return "unknown";
}

IkSolver::~IkSolver() = default;

Capability IkSolver::supports(const Hand&) const { return Capability::yes(); }

IkResult IkSolver::solve(const Hand& hand, const IkRequest& request) const {
  const auto fingers = static_cast<Eigen::Index>(hand.finger_count());
  IkResult result;
  const auto fail = [&](std::string message) {
    result.status = IkStatus::failed;
    result.message = std::move(message);
    result.cost = std::numeric_limits<double>::infinity();
    result.reach = ReachReport{};
    result.reach.finger_count = static_cast<std::size_t>(fingers);
    result.reach.violation = std::numeric_limits<double>::infinity();
    return result;
  };
  if (request.reachability == nullptr) return fail("no reachability criterion in the request");
  if (&request.reachability->hand() != &hand) return fail("the request's reachability criterion is for another hand");
  if (request.targets.points.cols() != fingers || request.targets.normals.cols() != fingers)
    return fail("expected " + std::to_string(fingers) + " contact targets");
  try {
    result = do_solve(hand, request);
    if (result.status == IkStatus::failed) return fail(result.message);
    if (result.variables.size() != static_cast<Eigen::Index>(hand.variable_count()) || !result.variables.allFinite())
      return fail(std::string(name()) + ": returned no valid configuration");
    result.reach = request.reachability->evaluate(request.targets, result.variables);
  } catch (const std::exception& error) {
    return fail(std::string(name()) + ": " + error.what());
  } catch (...) {
    return fail(std::string(name()) + ": unknown exception");
  }
  if (!std::isfinite(result.reach.cost)) return fail(std::string(name()) + ": the hand's kinematics is not finite there");
  result.cost = result.reach.cost;
  result.status = result.reach.reachable() ? IkStatus::solved : IkStatus::approximate;
  return result;
}

}  // namespace reachgrasp
