#include "reachgrasp/result.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "reachgrasp/convex_body.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/grip.hpp"
#include "reachgrasp/hold.hpp"
#include "reachgrasp/mesh.hpp"
#include "reachgrasp/reachability.hpp"

using nlohmann::json;

namespace reachgrasp {
namespace {

// Non-finite numbers (the cost of a failed IK, ε of a flat hull) are null in JSON.
json number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json vector_json(const Eigen::Ref<const Eigen::VectorXd>& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number(v[i]));
  return out;
}

json hand_json(const HandConfiguration& hand) {
  json out;
  out["joints"] = hand.joints;
  out["joint_names"] = hand.joint_names;
  if (!hand.coupled_joints.empty()) {
    out["coupled_joints"] = hand.coupled_joints;
    out["coupled_joint_names"] = hand.coupled_joint_names;
  }
  out["fingertips"] = json::array();
  for (const Eigen::Vector3d& tip : hand.fingertips) out["fingertips"].push_back(vector_json(tip));
  if (hand.wrist) {
    json rows = json::array();
    for (int r = 0; r < 4; ++r) rows.push_back(vector_json(hand.wrist->row(r).transpose()));
    out["wrist"] = rows;
  }
  for (const auto& [key, values] : hand.extras) out[key] = values;
  if (!hand.bodies.empty()) {
    json& bodies = out["bodies"] = json::array();
    for (std::size_t k = 0; k < hand.bodies.size() && k < hand.body_poses.size(); ++k) {
      const CollisionBody& body = hand.bodies[k];
      const BodyPose& pose = hand.body_poses[k];
      json entry = {{"name", body.name}, {"shape", to_string(body.shape)}, {"finger", body.finger},
                    {"fingertip", body.fingertip}, {"a", vector_json(pose.a)}};
      if (body.shape == BodyShape::capsule) entry["b"] = vector_json(pose.b);
      const bool oriented = body.shape == BodyShape::box || body.shape == BodyShape::convex;
      if (oriented) {
        json rows = json::array();
        for (int r = 0; r < 3; ++r) rows.push_back(vector_json(pose.rotation.row(r).transpose()));
        entry["rotation"] = rows;
      } else {
        entry["radius"] = body.radius;
      }
      if (body.shape == BodyShape::box) entry["half_extents"] = vector_json(body.half_extents);
      if (body.shape == BodyShape::convex) {  // body frame: a vertex v is at a + rotation · v
        json vertices = json::array(), edges = json::array();
        for (const Eigen::Vector3d& v : body.convex->vertices()) vertices.push_back(vector_json(v));
        for (const ConvexBody::EdgeIndices& edge : body.convex->edges()) edges.push_back({edge[0], edge[1]});
        entry["vertices"] = vertices;
        entry["edges"] = edges;
      }
      bodies.push_back(std::move(entry));
    }
  }
  return out;
}

// A found 3-D grasp's least grip against the task's weight in each of ±x, ±y, ±z
// (least_grip: forces in N on the object, torsion in N·mm about each inward normal).
// With a plan, each direction's joint torques (torque_json) too.
json grip_json(const GraspProblem& problem, const Grasp& grasp, const TaskOptions& task, const Hand& hand,
               const HoldPlan* plan) {
  const double weight = task.weight();
  json out = {{"mass", task.mass}, {"weight", weight}};
  json& directions = out["directions"] = json::array();
  double worst = 0.0;
  bool all = true;
  for (const auto& [load, g] : weight_grips(problem.surface(), grasp, problem.friction(), weight)) {
    json entry = {{"load", vector_json(load.head<3>())}, {"feasible", g.feasible}};
    if (g.feasible) {
      entry["grip"] = g.grip;
      json& forces = entry["forces"] = json::array();
      for (Eigen::Index i = 0; i < g.forces.cols(); ++i) forces.push_back(vector_json(g.forces.col(i)));
      entry["torsion"] = vector_json(g.torsion);
      if (plan) {
        const Eigen::VectorXd torques = joint_torques(hand, plan->tree, plan->motion.grasp, g.forces);
        bool within = true;
        for (std::size_t j = 0; j < plan->tree.joints.size(); ++j)
          within = within && std::abs(torques[static_cast<Eigen::Index>(j)]) <= plan->tree.joints[j].effort;
        entry["torques"] = vector_json(torques);
        entry["within_effort"] = within;
      }
      worst = std::max(worst, g.grip);
    }
    all = all && g.feasible;
    directions.push_back(std::move(entry));
  }
  out["grip"] = all ? json(worst) : json(nullptr);  // the least grip that holds every direction
  return out;
}

// The grasp as a motion: the configurations of the pregrasp and the squeeze as grasp.hand
// reports joints, how far each fingertip presses and retreats, and the tree's joints (the
// order of the grip's torques) with their efforts.
json motion_json(const Hand& hand, const TaskOptions& task, const HoldPlan& plan) {
  const GraspMotion& motion = plan.motion;
  const auto joints_of = [&](const Eigen::VectorXd& q) {
    const HandConfiguration c = hand.describe(q);
    return json{{"variables", vector_json(q)}, {"joints", c.joints}, {"coupled_joints", c.coupled_joints}};
  };
  json joints = json::array();
  bool within = true;
  for (std::size_t j = 0; j < plan.tree.joints.size(); ++j) {
    const ArticulatedJoint& joint = plan.tree.joints[j];
    joints.push_back({{"name", joint.name}, {"actuated", joint.actuated}, {"effort", number(joint.effort)}});
    within = within && std::abs(motion.torques[static_cast<Eigen::Index>(j)]) <= joint.effort;
  }
  json forces = json::array();
  for (Eigen::Index i = 0; i < motion.forces.cols(); ++i) forces.push_back(vector_json(motion.forces.col(i)));
  return {{"pregrasp_distance", task.pregrasp},
          {"pregrasp", joints_of(motion.pregrasp)},
          {"retreat", motion.retreat},
          {"squeeze", joints_of(motion.squeeze)},
          {"squeeze_feasible", motion.feasible},
          {"squeeze_forces", forces},
          {"squeeze_torques", vector_json(motion.torques)},
          {"squeeze_within_effort", within},
          {"pressing", motion.pressing},
          {"joints", joints}};
}

json ik_json(const IkResult& ik) {
  json distances = json::array();
  for (std::size_t i = 0; i < ik.reach.finger_count; ++i) distances.push_back(number(ik.reach.fingers[i].distance));
  return {{"status", to_string(ik.status)},
          {"cost", number(ik.cost)},
          {"finger_distance", distances},
          {"iterations", ik.iterations},
          {"starts", ik.starts},
          {"message", ik.message}};
}

// Every check of the reachability criterion on its own (DESIGN §1.5).
json reach_json(const ReachReport& reach, const std::vector<std::string>& finger_names) {
  json out;
  out["reachable"] = reach.reachable();
  out["failed"] = reach.failures();
  out["violation"] = number(reach.violation);
  out["checks"] = {{"distance", to_string(reach.distance)},
                   {"normal", to_string(reach.normal)},
                   {"penetration", to_string(reach.penetration)},
                   {"fingertip_collision", to_string(reach.fingertip_collision)},
                   {"hand_object", to_string(reach.hand_object)},
                   {"hand_self", to_string(reach.hand_self)},
                   {"environment", to_string(reach.environment)}};
  json& fingers = out["fingers"] = json::array();
  for (std::size_t i = 0; i < reach.finger_count; ++i) {
    const FingerReach& f = reach.fingers[i];
    fingers.push_back({{"name", i < finger_names.size() ? finger_names[i] : std::to_string(i)},
                       {"distance", number(f.distance)},
                       {"normal_angle_deg", number(f.normal_angle_deg)},
                       {"centre_distance", number(f.centre_distance)},
                       {"penetration", number(f.penetration)},
                       {"object_clearance", number(f.object_clearance)},
                       {"finger_clearance", number(f.finger_clearance)}});
  }
  const bool collision_free = reach.fingertip_collision != CheckStatus::fail &&
                              reach.hand_object != CheckStatus::fail && reach.hand_self != CheckStatus::fail &&
                              reach.environment != CheckStatus::fail;
  double smallest = std::numeric_limits<double>::infinity();
  for (double clearance : {reach.hand_object_clearance, reach.hand_self_clearance})
    if (!std::isnan(clearance)) smallest = std::min(smallest, clearance);
  out["hand"] = {{"collision_free", collision_free},
                 {"smallest_clearance", number(smallest)},
                 {"object_clearance", number(reach.hand_object_clearance)},
                 {"palm_clearance", number(reach.palm_clearance)},
                 {"self_clearance", number(reach.hand_self_clearance)},
                 {"environment_clearance", number(reach.environment_clearance)}};
  return out;
}

// Text that is not UTF-8 (a file name from the command line) is written with U+FFFD in
// place of the bytes JSON cannot hold, rather than failing after the search.
std::string dump_json(const json& doc, int indent = -1) {
  return doc.dump(indent, ' ', false, json::error_handler_t::replace);
}

// A configuration value as JSON, by the type its key declares: JSON has no infinity, so
// an infinite number stays text ("inf").
json typed_value(const std::string& text, ConfigEntry::Type type) {
  switch (type) {
    case ConfigEntry::Type::integer: return text.front() == '-' ? json(std::stoll(text)) : json(std::stoull(text));
    case ConfigEntry::Type::real: {
      double number = 0.0;  // format_number's text: read back exactly
      std::from_chars(text.data(), text.data() + text.size(), number);
      return std::isfinite(number) ? json(number) : json(text);
    }
    case ConfigEntry::Type::boolean: return text == "true";
    case ConfigEntry::Type::text: break;
  }
  return text;
}

// The --set overrides of the run ("section.key=value"), from which `validate` loads the
// experiment again as it ran.
std::vector<std::string> overrides_of(const Experiment& experiment) {
  std::vector<std::string> out;
  for (const ConfigEntry& entry : experiment.config)
    if (entry.origin.rfind("--set ", 0) == 0) out.push_back(entry.origin.substr(6));
  return out;
}

json config_json(const Experiment& experiment) {
  json out = json::object();
  for (const ConfigEntry& entry : experiment.config) out[entry.section][entry.key] = typed_value(entry.value, entry.type);
  return out;
}

// A contour region as [lo, hi]; any other as its members and representatives.
json regions_json(const RegionSet& box) {
  json out = json::array();
  for (const ContactRegion& region : box.regions()) {
    if (const CircularInterval* interval = region.interval()) {
      out.push_back({interval->lo(), interval->hi()});
      continue;
    }
    json members = json::array();
    for (std::size_t i = 0; i < region.size(); ++i) members.push_back(region.at(i));
    const std::span<const std::size_t> representatives = region.representatives();
    out.push_back({{"members", members},
                   {"representatives", std::vector<std::size_t>(representatives.begin(), representatives.end())}});
  }
  return out;
}

}  // namespace

std::string effective_configuration_json(const Experiment& experiment) { return dump_json(config_json(experiment)); }

std::string config_value_json(const std::string& value, ConfigEntry::Type type) {
  return dump_json(typed_value(value, type));
}

std::string validation_json(const std::string& validator, const HoldReport& report) {
  json directions = json::array();
  for (const HoldDirection& d : report.directions)
    directions.push_back({{"name", d.name}, {"load", vector_json(d.load)}, {"held", d.held},
                          {"shift", number(d.shift)}, {"turn", number(d.turn)},
                          {"penetration", number(d.penetration)}});
  return dump_json({{"plugin", validator}, {"status", to_string(report.status)}, {"message", report.message},
                    {"scene", report.scene}, {"start_penetration", number(report.start_penetration)},
                    {"directions", directions}});
}

RecordedGrasp read_recorded_grasp(const std::string& text, const std::string& where) {
  const json doc = json::parse(text, nullptr, false);
  const auto fail = [&](const std::string& why) { throw InputError(where + ": " + why); };
  if (doc.is_discarded() || !doc.is_object()) fail("not a JSON document");
  const json* version = doc.contains("schema_version") ? &doc["schema_version"] : nullptr;
  if (!version || !version->is_number_integer() || version->get<int>() < 7)
    fail("not a result.json of schema_version 7 or later (written by reachgrasp run)");
  if (doc.value("status", "") != "found") fail("status is not found: there is no grasp to validate");
  RecordedGrasp out;
  try {
    out.experiment = doc.at("experiment").get<std::string>();
    out.overrides = doc.at("overrides").get<std::vector<std::string>>();
    out.grasp = Grasp(doc.at("grasp").at("contacts").get<std::vector<std::size_t>>());
    const std::vector<double> q = doc.at("grasp").at("variables").get<std::vector<double>>();
    out.variables = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
  } catch (const json::exception& error) {
    fail(std::string("experiment, overrides, grasp.contacts or grasp.variables missing or malformed (") +
         error.what() + ")");
  }
  return out;
}

std::string with_validation(const std::string& text, const std::string& validator, const HoldReport& report) {
  json doc = json::parse(text);
  doc["validation"] = json::parse(validation_json(validator, report));
  return dump_json(doc, 1) + "\n";
}

std::string result_json(const Experiment& experiment, const SearchResult& result,
                        const std::vector<PhaseTiming>& timing, const HoldReport* validation) {
  const GraspProblem& problem = *experiment.problem;
  json doc;
  doc["schema_version"] = kResultSchemaVersion;
  doc["status"] = result.status == SearchStatus::found         ? "found"
                  : result.status == SearchStatus::interrupted ? "interrupted"
                                                               : "not_found";
  doc["message"] = result.message;
  doc["experiment"] = experiment.file.string();
  if (!experiment.warnings.empty()) doc["warnings"] = experiment.warnings;

  json& obj = doc["object"];
  obj["description"] = problem.description();
  obj["torque_scale"] = problem.torque_scale();
  if (!experiment.object_repairs.empty()) obj["repairs"] = experiment.object_repairs;
  if (!experiment.object_file_vertices.empty()) obj["file_vertices"] = experiment.object_file_vertices;
  if (const PlanarProblem* planar = problem.planar()) obj["thickness"] = planar->solid()->thickness();
  // A contour's points and normals as [x, y]; any other surface's as [x, y, z].
  const ContactSurface& surface = problem.surface();
  const Eigen::Index coordinates = surface.is_contour() ? 2 : 3;
  obj["dimension"] = coordinates;
  obj["points"] = json::array();
  obj["normals"] = json::array();
  for (std::size_t k = 0; k < surface.size(); ++k) {
    const auto point = surface.point(k).head(coordinates), normal = surface.normal(k).head(coordinates);
    obj["points"].push_back(std::vector<double>(point.begin(), point.end()));
    obj["normals"].push_back(std::vector<double>(normal.begin(), normal.end()));
  }
  if (const TriangleMesh* mesh = problem.mesh()) {  // the points are its vertices
    json& faces = obj["faces"] = json::array();
    for (const auto& face : mesh->faces) faces.push_back(face);
    // The frames the cones are linearised in: edge j of contact k is along
    // n + μ (cos θ_j t + sin θ_j (n × t)), θ_j = 2πj/m.
    json& tangents = obj["tangents"] = json::array();
    for (std::size_t k = 0; k < surface.size(); ++k) tangents.push_back(vector_json(surface.tangent(k)));
  }
  doc["contact"]["friction"] = problem.friction().mu;
  if (!problem.planar()) {
    doc["contact"]["cone_edges"] = problem.friction().edges;
    doc["contact"]["torsion"] = problem.friction().torsion;
  }
  if (const SupportPlane* plane = problem.support()) {
    // The plane {x : normal·x + offset = 0} in the object frame, and how many contact
    // candidates each finger's fingertip cannot touch above it.
    const Reachability reachability(*experiment.hand, problem.solid(), experiment.search.reach, plane);
    json excluded = json::array();
    for (std::size_t i = 0; i < experiment.hand->finger_count(); ++i) {
      std::size_t count = 0;
      for (std::size_t k = 0; k < surface.size(); ++k)
        count += reachability.support_margin(i, surface.point(k), surface.normal(k)) < 0.0;
      excluded.push_back(count);
    }
    doc["environment"]["plane"] = {{"normal", vector_json(plane->normal())},
                                   {"offset", plane->offset()},
                                   {"clearance", plane->clearance()},
                                   {"excluded_contacts", excluded}};
  }

  if (result.has_grasp) {
    json& grasp = doc["grasp"];
    grasp["contacts"] = result.grasp.to_vector();
    grasp["fingers"] = experiment.hand->finger_names();
    grasp["assignment"] = result.assignment;
    grasp["cost"] = number(result.ik.cost);
    grasp["reachable"] = result.ik.status == IkStatus::solved;
    grasp["reach"] = reach_json(result.ik.reach, experiment.hand->finger_names());
    grasp["epsilon"] = number(result.quality.epsilon);
    grasp["force_closure"] = result.quality.status == FcStatus::force_closure;
    grasp["ik"] = ik_json(result.ik);
    grasp["hand"] = hand_json(result.hand);
    grasp["variables"] = vector_json(result.ik.variables);
    const std::optional<HoldPlan> plan = plan_hold(experiment, result.grasp, result.ik.variables);
    if (plan) grasp["motion"] = motion_json(*experiment.hand, experiment.task, *plan);
    if (!problem.planar())
      grasp["grip"] = grip_json(problem, result.grasp, experiment.task, *experiment.hand, plan ? &*plan : nullptr);
  } else {
    doc["grasp"] = nullptr;
  }

  json& search = doc["search"];
  search["termination"] = to_string(result.status);
  search["iterations"] = result.iterations;
  search["evaluations"] = result.evaluations;
  search["ik_solves"] = result.ik_solves;
  search["fc_calls"] = result.fc_calls;
  search["incompatible"] = result.incompatible;
  search["assignments"] = {{"distinct", result.assignments}, {"tried", result.assignments_tried}};
  search["starts"] = json::array();
  for (const Grasp& start : result.starts) search["starts"].push_back(start.to_vector());
  search["icrs"] = json::array();
  for (const IcrsRecord& record : result.icrs)
    search["icrs"].push_back({{"seed", record.regions.seed.to_vector()},
                              {"regions", regions_json(record.regions.box)},
                              {"seed_cost", number(record.seed_cost)},
                              {"seed_violation", number(record.seed_violation)},
                              {"seed_epsilon", number(record.regions.seed_quality)},
                              {"guaranteed_epsilon", number(record.regions.guaranteed_quality)},
                              {"start", record.start},
                              {"assignment", record.assignment}});

  json& times = doc["timing"];
  for (const PhaseTiming& phase : result.timing) times[phase.phase] = phase.seconds;
  for (const PhaseTiming& phase : timing) times[phase.phase] = phase.seconds;
  doc["config"] = config_json(experiment);
  doc["overrides"] = overrides_of(experiment);
  if (validation && experiment.validator)
    doc["validation"] = json::parse(validation_json(experiment.validator->name(), *validation));
  return dump_json(doc, 1) + "\n";
}

GraspCheck check_grasp(const Experiment& experiment, const Grasp& grasp) {
  const GraspProblem& problem = *experiment.problem;
  GraspCheck check;
  check.grasp = grasp;
  check.fc = problem.evaluate(*experiment.fc_test, grasp);
  check.quality = problem.quality(grasp);
  const Reachability reachability(*experiment.hand, problem.solid(), experiment.search.reach, problem.support());
  reachability.check_kinematics();  // a hand of broken kinematics is bad input, not an IK failure
  const ContactTargets targets = contact_targets(problem.surface(), grasp);
  std::string why;
  check.contacts_compatible = reachability.contacts_compatible(targets, &why);
  check.contacts_message = why;
  const StopToken stop(experiment.search.interrupt, StopToken::Clock::time_point::max());
  check.ik = experiment.ik->solve(*experiment.hand, {targets, nullptr, &reachability, &stop});
  if (check.ik.status != IkStatus::failed) check.hand = describe_configuration(*experiment.hand, check.ik.variables);
  return check;
}

namespace {

// hand.json's document (hand_report).
json hand_document(const LoadedHand& loaded) {
  const Hand& hand = *loaded.hand;
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  json doc;
  doc["plugin"] = hand.name();
  doc["fingers"] = hand.finger_names();
  doc["notes"] = hand.model_notes();
  json& variables = doc["variables"] = json::array();
  const std::vector<std::string> names = hand.variable_names();
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    variables.push_back({{"name", names[j]}, {"lower", number(lower[k])}, {"upper", number(upper[k])}});
  }
  json& config = doc["config"] = json::object();
  for (const ConfigEntry& entry : loaded.config) config[entry.key] = typed_value(entry.value, entry.type);
  FingertipKinematics kinematics;
  const auto described = [&](const Eigen::VectorXd& q) {
    json out = {{"q", vector_json(q)}, {"hand", hand_json(hand.describe(q))}};
    if (hand.has_fingertip_normals()) {
      hand.forward_kinematics(q, kinematics, false);
      json& normals = out["hand"]["fingertip_normals"] = json::array();
      for (Eigen::Index i = 0; i < kinematics.normals.cols(); ++i)
        normals.push_back(vector_json(kinematics.normals.col(i)));
    }
    return out;
  };
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(lower.size()).cwiseMax(lower).cwiseMin(upper);
  doc["rest"] = described(rest);
  hand.forward_kinematics(rest, kinematics, false);
  const ContactTargets targets{kinematics.positions, hand.has_fingertip_normals()
                                                         ? FingerPoints(-kinematics.normals)
                                                         : FingerPoints::Zero(3, kinematics.positions.cols())};
  json& postures = doc["postures"] = json::array();
  for (const Eigen::VectorXd& q : hand.starting_postures(targets)) postures.push_back(described(q));
  return doc;
}

// The terminal's account of hand.json's document (hand_report).
std::string hand_text(const json& doc) {
  const auto point = [](const json& v) {
    std::ostringstream out;
    const auto coordinate = [&](int k) { return format_number(v[k].get<double>() + 0.0); };  // + 0: no "-0"
    out << "(" << coordinate(0) << ", " << coordinate(1) << ", " << coordinate(2) << ")";
    return out.str();
  };
  const auto bound = [](const json& v, const char* infinite) {
    return v.is_null() ? std::string(infinite) : format_number(v.get<double>());
  };
  const std::vector<std::string> fingers = doc["fingers"];
  std::ostringstream text;
  text << "hand: " << doc["plugin"].get<std::string>() << ", " << fingers.size() << " fingers:";
  for (const std::string& finger : fingers) text << " " << finger;
  text << "\n";
  for (const json& note : doc["notes"]) text << "  " << note.get<std::string>() << "\n";
  const json& variables = doc["variables"];
  text << "variables (" << variables.size() << "):\n";
  for (std::size_t j = 0; j < variables.size(); ++j)
    text << "  " << std::setw(3) << j << "  " << std::left << std::setw(36) << variables[j]["name"].get<std::string>()
         << std::right << " " << bound(variables[j]["lower"], "-inf") << " .. " << bound(variables[j]["upper"], "inf")
         << "\n";
  const json& rest = doc["rest"]["hand"];
  text << "at rest (variables at 0 within their bounds), object frame:\n";
  for (std::size_t i = 0; i < fingers.size(); ++i) {
    text << "  fingertip " << fingers[i] << " at " << point(rest["fingertips"][i]);
    if (rest.contains("fingertip_normals")) text << ", outward normal " << point(rest["fingertip_normals"][i]);
    text << "\n";
  }
  for (const json& body : rest.value("bodies", json::array())) {
    const int finger = body["finger"];
    text << "  body " << body["name"].get<std::string>() << ": " << body["shape"].get<std::string>() << " of "
         << (finger < 0 ? std::string("the palm") : fingers[static_cast<std::size_t>(finger)])
         << (body["fingertip"].get<bool>() ? " (its fingertip)" : "") << " at " << point(body["a"]);
    if (body.contains("radius")) text << ", radius " << format_number(body["radius"].get<double>());
    if (body.contains("half_extents")) text << ", half extents " << point(body["half_extents"]);
    if (body.contains("vertices")) text << ", " << body["vertices"].size() << " hull vertices";
    text << "\n";
  }
  text << doc["postures"].size() << " starting postures (in hand.json and hand.html with --out)\n";
  return text.str();
}

}  // namespace

HandReport hand_report(const LoadedHand& loaded) {
  const json doc = hand_document(loaded);
  return {dump_json(doc, 2), hand_text(doc)};
}

std::string check_json(const Experiment& experiment, const GraspCheck& check) {
  json doc;
  doc["contacts"] = check.grasp.to_vector();
  doc["fingers"] = experiment.hand->finger_names();
  doc["force_closure"] = check.fc.status == FcStatus::force_closure;
  doc["fc_status"] = to_string(check.fc.status);
  doc["fc_margin"] = number(check.fc.margin);
  doc["fc_message"] = check.fc.message;
  doc["epsilon"] = number(check.quality.epsilon);
  doc["cost"] = number(check.ik.cost);
  doc["reachable"] = check.ik.status == IkStatus::solved;
  doc["ik_status"] = to_string(check.ik.status);
  doc["ik"] = ik_json(check.ik);
  doc["reach"] = reach_json(check.ik.reach, experiment.hand->finger_names());
  doc["contacts_compatible"] = check.contacts_compatible;
  if (!check.contacts_compatible) doc["contacts_message"] = check.contacts_message;
  doc["hand"] = hand_json(check.hand);
  return dump_json(doc) + "\n";
}

std::string check_contacts_json(const Experiment& experiment, const std::string& contacts) {
  const std::string where = "--contacts " + contacts;
  const Grasp grasp = parse_contacts(contacts, where);
  check_contacts(grasp, experiment.hand->finger_count(), experiment.problem->size(), where);
  return check_json(experiment, check_grasp(experiment, grasp));
}

}  // namespace reachgrasp
