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
#include "reachgrasp/plugin_call.hpp"

namespace po = boost::program_options;

namespace reachgrasp {

const PluginDescriptor Plugin::kUnnamed{kPluginAbiVersion, "", "unnamed", ""};

Plugin::~Plugin() = default;
void Plugin::declare_options(po::options_description& options) { options_.declare(options); }
std::optional<OptionProblem> Plugin::validate() const { return options_.problem(); }
std::optional<OptionProblem> Plugin::configure(const PluginContext&) { return std::nullopt; }

void OptionTable::declare(po::options_description& options) const {
  for (const Entry& entry : entries_) entry.declare(options);
}

std::optional<OptionProblem> OptionTable::problem() const {
  for (const Entry& entry : entries_)
    if (std::optional<OptionProblem> problem = entry.check()) return problem;
  return std::nullopt;
}
std::string Plugin::capabilities() const { return {}; }

void set_plugin_descriptor(Plugin& plugin, const PluginDescriptor& descriptor) {
  plugin.descriptor_ = &descriptor;
}

// --- Hand --------------------------------------------------------------------
Hand::~Hand() = default;

namespace {

// Calls a hook of `hand` (plugin_call.hpp).
template <typename Hook>
auto guarded(const Hand& hand, const char* entry, const Hook& hook) -> decltype(hook()) {
  return detail::call_plugin(Hand::kKind, hand, entry, hook);
}

// An entry point's output that breaks the contract of hand.hpp.
[[noreturn]] void broken(const Hand& hand, const char* entry, const std::string& why) {
  throw PluginError(detail::plugin_entry(Hand::kKind, hand, entry) + why);
}

std::string count(Eigen::Index n) { return std::to_string(n); }

}  // namespace

std::size_t Hand::finger_count() const {
  const std::size_t n = guarded(*this, "finger_count", [&] { return do_finger_count(); });
  if (n < 1 || n > kMaxFingers)
    broken(*this, "finger_count", "returned " + std::to_string(n) + ", expected 1.." + std::to_string(kMaxFingers));
  return n;
}

std::vector<std::string> Hand::finger_names() const {
  std::vector<std::string> names = guarded(*this, "finger_names", [&] { return do_finger_names(); });
  if (names.size() != finger_count())
    broken(*this, "finger_names",
           std::to_string(names.size()) + " names for " + std::to_string(finger_count()) + " fingers");
  return names;
}

std::vector<std::vector<std::size_t>> Hand::distinct_assignments() const {
  auto assignments = guarded(*this, "distinct_assignments", [&] { return do_distinct_assignments(); });
  if (assignments.empty()) broken(*this, "distinct_assignments", "returned none");
  const std::size_t n = finger_count();
  for (const std::vector<std::size_t>& a : assignments) {
    std::vector<std::size_t> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
      if (sorted[i] != i) sorted.clear();
    if (sorted.size() != n)
      broken(*this, "distinct_assignments",
             "an assignment is not a permutation of the " + std::to_string(n) + " fingers");
  }
  return assignments;
}

std::vector<std::vector<std::size_t>> Hand::do_distinct_assignments() const {
  std::vector<std::size_t> permutation(finger_count());
  std::iota(permutation.begin(), permutation.end(), std::size_t{0});
  std::vector<std::vector<std::size_t>> all;
  do all.push_back(permutation);
  while (std::next_permutation(permutation.begin(), permutation.end()));
  return all;
}

std::size_t Hand::variable_count() const {
  const std::size_t n = guarded(*this, "variable_count", [&] { return do_variable_count(); });
  if (n < 1) broken(*this, "variable_count", "returned 0");
  return n;
}

void Hand::variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const {
  guarded(*this, "variable_bounds", [&] { do_variable_bounds(lower, upper); });
  const auto n = static_cast<Eigen::Index>(variable_count());
  if (lower.size() != n || upper.size() != n)
    broken(
        *this, "variable_bounds",
        "bounds of sizes " + count(lower.size()) + " and " + count(upper.size()) + " for " + count(n) + " variables");
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(lower[j] <= upper[j])) broken(*this, "variable_bounds", "variable " + count(j) + " has lower > upper or NaN");
}

std::vector<std::string> Hand::variable_names() const {
  std::vector<std::string> names = guarded(*this, "variable_names", [&] { return do_variable_names(); });
  if (names.size() != variable_count())
    broken(*this, "variable_names",
           std::to_string(names.size()) + " names for " + std::to_string(variable_count()) + " variables");
  return names;
}

std::vector<std::string> Hand::do_variable_names() const {
  std::vector<std::string> names;
  for (std::size_t j = 0; j < variable_count(); ++j) names.push_back("q[" + std::to_string(j) + "]");
  return names;
}

std::vector<std::string> Hand::model_notes() const {
  return guarded(*this, "model_notes", [&] { return do_model_notes(); });
}

std::vector<std::string> Hand::warnings() const {
  return guarded(*this, "warnings", [&] { return do_warnings(); });
}

std::vector<Eigen::VectorXd> Hand::starting_postures(const ContactTargets& targets) const {
  std::vector<Eigen::VectorXd> postures =
      guarded(*this, "starting_postures", [&] { return do_starting_postures(targets); });
  if (postures.empty()) broken(*this, "starting_postures", "returned none");
  const auto n = static_cast<Eigen::Index>(variable_count());
  for (const Eigen::VectorXd& q : postures)
    if (q.size() != n || !q.allFinite())
      broken(*this, "starting_postures",
             "a posture of size " + count(q.size()) + " (expected " + count(n) + ") or not finite");
  return postures;
}

bool Hand::has_fingertip_normals() const {
  return guarded(*this, "has_fingertip_normals", [&] { return do_has_fingertip_normals(); });
}

void Hand::forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const {
  guarded(*this, "forward_kinematics", [&] { do_forward_kinematics(q, out, with_jacobian); });
  const auto n = static_cast<Eigen::Index>(finger_count());
  const bool normals = has_fingertip_normals();
  if (out.positions.cols() != n || (normals && out.normals.cols() != n))
    broken(*this, "forward_kinematics",
           count(out.positions.cols()) + " fingertips" +
               (normals ? " and " + count(out.normals.cols()) + " normals" : "") + " for " + count(n) + " fingers");
  if (!with_jacobian) return;
  const auto variables = static_cast<Eigen::Index>(variable_count());
  const auto wrong = [&](const Eigen::MatrixXd& j) { return j.rows() != 3 * n || j.cols() != variables; };
  if (wrong(out.position_jacobian) || (normals && wrong(out.normal_jacobian)))
    broken(*this, "forward_kinematics", "a Jacobian is not " + count(3 * n) + " x " + count(variables));
}

bool Hand::has_closed_form() const {
  return guarded(*this, "has_closed_form", [&] { return do_has_closed_form(); });
}

Eigen::VectorXd Hand::closed_form_ik(const ContactTargets& targets) const {
  Eigen::VectorXd q = guarded(*this, "closed_form_ik", [&] { return do_closed_form_ik(targets); });
  if (q.size() != static_cast<Eigen::Index>(variable_count()) || !q.allFinite())
    broken(*this, "closed_form_ik",
           "a configuration of size " + count(q.size()) + " (expected " + std::to_string(variable_count()) +
               ") or not finite");
  return q;
}

Eigen::VectorXd Hand::do_closed_form_ik(const ContactTargets&) const {
  throw std::logic_error("the hand has no closed-form inverse kinematics");
}

HandConfiguration Hand::describe(const Eigen::VectorXd& q) const {
  HandConfiguration configuration = guarded(*this, "describe", [&] { return do_describe(q); });
  if (configuration.joint_names.size() != configuration.joints.size() ||
      configuration.fingertips.size() != finger_count())
    broken(*this, "describe",
           std::to_string(configuration.joint_names.size()) + " joint names for " +
               std::to_string(configuration.joints.size()) + " joints, " +
               std::to_string(configuration.fingertips.size()) + " fingertips for " + std::to_string(finger_count()) +
               " fingers");
  return configuration;
}

std::vector<CollisionBody> Hand::collision_bodies() const {
  std::vector<CollisionBody> bodies = guarded(*this, "collision_bodies", [&] { return do_collision_bodies(); });
  if (bodies.empty()) return bodies;
  const auto fingers = static_cast<int>(finger_count());
  std::vector<int> tips(static_cast<std::size_t>(fingers), 0);
  const auto fail = [&](const CollisionBody& body, const std::string& why) {
    broken(*this, "collision_bodies", "body '" + body.name + "' " + why);
  };
  for (const CollisionBody& body : bodies) {
    if (body.finger >= fingers || body.finger < -1) fail(body, "belongs to no finger of the hand");
    if (!(body.radius >= 0.0) || !std::isfinite(body.radius) ||
        (body.shape == BodyShape::box && !(body.half_extents.minCoeff() > 0.0 && body.half_extents.allFinite())))
      fail(body, "has a negative or non-finite radius, or an empty box");
    if ((body.shape == BodyShape::convex) != (body.convex != nullptr))
      fail(body, body.convex ? "has a convex polytope but is not of shape convex" : "is convex but has no polytope");
    if (body.fingertip && (body.finger < 0 || body.shape != BodyShape::sphere))
      fail(body, "is a fingertip but not a sphere of a finger");
    if (body.fingertip) ++tips[static_cast<std::size_t>(body.finger)];
  }
  for (int i = 0; i < fingers; ++i)
    if (tips[static_cast<std::size_t>(i)] != 1)
      broken(*this, "collision_bodies",
             "finger " + std::to_string(i) + " has " + std::to_string(tips[static_cast<std::size_t>(i)]) +
                 " fingertip bodies, expected 1");
  return bodies;
}

void Hand::body_poses(const Eigen::VectorXd& q, BodyPoses& out, bool with_jacobian) const {
  guarded(*this, "body_poses", [&] { do_body_poses(q, out, with_jacobian); });
  if (with_jacobian && (out.jacobian.rows() != 6 * static_cast<Eigen::Index>(out.poses.size()) ||
                        out.jacobian.cols() != static_cast<Eigen::Index>(variable_count())))
    broken(*this, "body_poses",
           "the Jacobian is not " + count(6 * static_cast<Eigen::Index>(out.poses.size())) + " x " +
               std::to_string(variable_count()));
}

std::optional<Articulation> Hand::articulation() const {
  std::optional<Articulation> tree = guarded(*this, "articulation", [&] { return do_articulation(); });
  if (!tree) return tree;
  const std::size_t bodies = collision_bodies().size(), variables = variable_count();
  std::vector<int> held(bodies, 0);
  for (std::size_t l = 0; l < tree->links.size(); ++l) {
    const ArticulatedLink& link = tree->links[l];
    const bool sized = link.body_a.size() == link.bodies.size() && link.body_b.size() == link.bodies.size() &&
                       link.body_rotation.size() == link.bodies.size();
    if ((l == 0) != (link.parent < 0) || link.parent >= static_cast<int>(l) || !sized ||
        link.joint >= static_cast<int>(tree->joints.size()) || (l == 0 && link.joint >= 0))
      broken(*this, "articulation", "link '" + link.name + "': not after its parent, or its bodies unposed");
    for (const std::size_t b : link.bodies)
      if (b >= bodies || held[b]++) broken(*this, "articulation", "link '" + link.name + "' holds no body or one twice");
  }
  if (std::count(held.begin(), held.end(), 1) != static_cast<std::ptrdiff_t>(bodies))
    broken(*this, "articulation", "a collision body is on no link");
  for (const ArticulatedJoint& joint : tree->joints)
    if (joint.variable >= variables || !(joint.lower <= joint.upper) || !(joint.effort >= 0.0))
      broken(*this, "articulation", "joint '" + joint.name + "': no variable of the hand, or bad limits");
  return tree;
}

void Hand::do_body_poses(const Eigen::VectorXd&, BodyPoses&, bool) const {
  throw std::logic_error("the hand has no collision bodies");
}

const char* to_string(BodyShape shape) {
  switch (shape) {
    case BodyShape::sphere:
      return "sphere";
    case BodyShape::capsule:
      return "capsule";
    case BodyShape::box:
      return "box";
    case BodyShape::convex:
      return "convex";
  }
  return "unknown";
}

// --- ForceClosureTest ----------------------------------------------------------
ForceClosureTest::~ForceClosureTest() = default;

Capability ForceClosureTest::supports(std::size_t, std::size_t, std::size_t) const { return Capability::yes(); }

FcResult ForceClosureTest::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t wrenches_per_contact,
                                    const GraspContacts* contacts) const {
  if (wrenches_per_contact == 0 || wrenches.cols() % static_cast<Eigen::Index>(wrenches_per_contact) != 0)
    return {FcStatus::degenerate, 0.0, "wrench count is not a multiple of the wrenches per contact"};
  if (!wrenches.allFinite()) return {FcStatus::degenerate, 0.0, "non-finite wrenches"};
  if (contacts && (contacts->points.cols() * static_cast<Eigen::Index>(wrenches_per_contact) != wrenches.cols() ||
                   contacts->normals.cols() != contacts->points.cols()))
    return {FcStatus::degenerate, 0.0, "the contacts do not match the wrenches (one contact per wrenches_per_contact)"};
  if (contacts && !(contacts->points.allFinite() && contacts->normals.allFinite() &&
                    std::isfinite(contacts->friction) && contacts->friction >= 0 && contacts->torque_scale > 0))
    return {FcStatus::degenerate, 0.0, "non-finite contacts, or a friction < 0 or a torque scale <= 0"};
  // Built only for a message: evaluate is on the search's hot path.
  const auto who = [&] { return std::string("fc_test '") + name() + "': evaluate: "; };
  FcResult result;
  try {
    const auto contact_count = static_cast<std::size_t>(wrenches.cols()) / wrenches_per_contact;
    if (const Capability capability =
            supports(contact_count, wrenches_per_contact, static_cast<std::size_t>(wrenches.rows()));
        !capability.supported)
      return {FcStatus::degenerate, 0.0, who() + capability.reason};
    result = do_evaluate(wrenches, wrenches_per_contact, contacts);
  } catch (const std::exception& error) {
    return {FcStatus::degenerate, 0.0, who() + error.what()};
  } catch (...) {
    return {FcStatus::degenerate, 0.0, who() + "unknown exception"};
  }
  if (result.status == FcStatus::force_closure && !(result.margin > 0.0 && std::isfinite(result.margin)))
    return {FcStatus::degenerate, 0.0, who() + "force closure with a margin that is not finite and > 0"};
  return result;
}

// --- BoxSampler ------------------------------------------------------------------
BoxSampler::BoxSampler() {
  options_.add<std::size_t>("samples", &samples_, "B, grasps tested in each box before its vertices (>= 0)",
                            [](std::size_t b) -> std::optional<std::string> {
                              if (b <= 1000000) return std::nullopt;
                              return "expected at most 1000000";
                            });
}

BoxSampler::~BoxSampler() = default;

void BoxSampler::sample(const RegionSet& box, RandomEngine& random, std::vector<Grasp>& out) const {
  out.clear();
  if (samples_ == 0 || box.finger_count() == 0) return;
  detail::call_plugin(kKind, *this, "sample", [&] { do_sample(box, random, out); });
  const auto wanted = static_cast<std::size_t>(std::min<double>(static_cast<double>(samples_), box.grasp_count()));
  if (out.size() > wanted) out.resize(wanted);
  // A sampler outside its box would break the search's guarantee (samples are FC
  // because they are in the box): refuse it loudly rather than test a wrong grasp.
  for (const Grasp& grasp : out) {
    if (box.contains(grasp)) continue;
    std::string regions;
    for (const ContactRegion& region : box.regions()) {
      regions += regions.empty() ? "[" : " x [";
      if (const CircularInterval* interval = region.interval())
        regions += std::to_string(interval->lo()) + ", " + std::to_string(interval->hi()) + "]";
      else
        regions += std::to_string(region.size()) + " contacts]";
    }
    throw PluginError(detail::plugin_entry(kKind, *this, "sample") + "returned " + grasp.to_string() +
                      ", outside its box " + regions);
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
  const auto who = [&] { return std::string("ik '") + name() + "': solve: "; };
  std::size_t fingers = 0;
  IkResult result;
  const auto fail = [&](std::string message) {
    result.status = IkStatus::failed;
    result.message = std::move(message);
    result.cost = std::numeric_limits<double>::infinity();
    result.reach = ReachReport{};
    result.reach.finger_count = fingers;
    result.reach.violation = std::numeric_limits<double>::infinity();
    return result;
  };
  // Everything the hand or the solver does is inside: a PluginError of the hand names it.
  try {
    fingers = hand.finger_count();
    if (request.reachability == nullptr) return fail(who() + "no reachability criterion in the request");
    if (&request.reachability->hand() != &hand)
      return fail(who() + "the request's reachability criterion is for another hand");
    const auto n = static_cast<Eigen::Index>(fingers);
    if (request.targets.points.cols() != n || request.targets.normals.cols() != n)
      return fail(who() + "expected " + std::to_string(fingers) + " contact targets");
    result = do_solve(hand, request);
    if (result.status == IkStatus::failed) return fail(result.message);
    if (result.variables.size() != static_cast<Eigen::Index>(hand.variable_count()) || !result.variables.allFinite())
      return fail(who() + "returned no valid configuration (of the wrong size or not finite)");
    result.reach = request.reachability->evaluate(request.targets, result.variables);
  } catch (const std::exception& error) {
    return fail(who() + error.what());
  } catch (...) {
    return fail(who() + "unknown exception");
  }
  if (!std::isfinite(result.reach.cost))
    return fail(who() + "hand '" + hand.name() + "': forward_kinematics is not finite at the solution");
  result.cost = result.reach.cost;
  result.status = result.reach.reachable() ? IkStatus::solved : IkStatus::approximate;
  return result;
}

}  // namespace reachgrasp
