#pragma once
// result.json and the `check` report (DESIGN §3).

#include <string>
#include <utility>
#include <vector>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/search.hpp"

namespace reachgrasp {

// The layout of result.json, its "schema_version". 1: the unversioned layout's fields,
// plus schema_version, object.dimension (2: points and normals are [x, y]; 3: [x, y, z])
// and, for a region that is not an interval of a contour, {"members": [...],
// "representatives": [...]} in place of [lo, hi]. 2: a 3-D object (dimension 3) has
// object.faces (its mesh's triangles, indices into points, counter-clockwise seen from
// outside), object.tangents (each point's unit tangent t: its cone's edge j is along
// n + μ (cos θ_j t + sin θ_j (n × t)), θ_j = 2πj/m), contact.cone_edges (m), and no
// object.thickness (the mesh is the solid). 3: config's values are typed (numbers and
// booleans as JSON numbers and booleans; an infinite number as its text), not all strings.
// 4: object.repairs (a mesh file's repairs, one sentence each), where it was repaired.
// 5: environment.plane (normal, offset, clearance, excluded_contacts per finger) where the
// object stands on a support plane; the reach reports' check "environment" and
// hand.environment_clearance; object.file_vertices (each point's vertex number in the
// file) where a mesh file was decimated; warnings (what may be wrong though nothing refused
// it, one sentence each). 6: contact.torsion (soft fingers' γ, 3-D objects), a found 3-D
// grasp's grip (the least grip against the [task] weight in ±x, ±y, ±z), and
// search.assignments (distinct, tried).
// 7: a found 3-D grasp with an articulated hand: grasp.variables (q), grasp.motion
// (pregrasp, squeeze, press, retreat, joints), joint torques in grip.directions;
// "overrides" (the --set list); "validation" where [validate] names a plugin.
inline constexpr int kResultSchemaVersion = 7;

// The result.json document of a run (pretty-printed, keys sorted, deterministic for
// the same input apart from "timing"). `timing` is added to the search's own phases.
// `validation`: a [validate] plugin's judgement of the grasp, written as "validation"
// (validation_json).
std::string result_json(const Experiment& experiment, const SearchResult& result,
                        const std::vector<PhaseTiming>& timing, const HoldReport* validation = nullptr);
// What `reachgrasp validate` needs of a result.json: the experiment as it ran (its file and
// --set overrides) and the grasp found (contacts in finger order, the hand's q).
struct RecordedGrasp {
  std::string experiment;
  std::vector<std::string> overrides;
  Grasp grasp;
  Eigen::VectorXd variables;
};
// InputError naming `where` (the file) for a document that is not a result.json with a
// found grasp of schema 7 or later.
RecordedGrasp read_recorded_grasp(const std::string& text, const std::string& where);
// The result.json text with "validation" set (validation_json), pretty-printed as written.
std::string with_validation(const std::string& text, const std::string& validator, const HoldReport& report);

// result.json's "validation" (one-line JSON): the plugin, status (held, dropped, failed),
// message, and per direction its name, load (N), held, shift (mm) and turn (degrees).
std::string validation_json(const std::string& validator, const HoldReport& report);

// The effective configuration as one-line JSON: {"section": {"key": "value", ...}, ...},
// every key of every section, defaults included (result.json's "config").
std::string effective_configuration_json(const Experiment& experiment);
// One value of the configuration as result.json's config holds it (JSON text): numbers
// and booleans typed, an infinite number and everything else as a string.
std::string config_value_json(const std::string& value, ConfigEntry::Type type);

// What `reachgrasp hand` reports. `json` (hand.json): the plugin, fingers, variables (name
// with unit, lower, upper), the plugin's model notes, the [hand] keys in effect, and the
// hand described (grasp.hand's layout, plus each fingertip's outward normal where it has
// one, `fingertip_normals`) at rest, its variables at 0 held in their bounds, and at each
// starting posture for targets at the fingertips at rest ("rest", "postures": {"q",
// "hand"}); pretty-printed. `text`: the same for a terminal, postures counted.
struct HandReport {
  std::string json, text;
};
HandReport hand_report(const LoadedHand& loaded);

// What `reachgrasp check` reports about one grasp (finger order): a one-line JSON
// object with force_closure, epsilon, cost and the IK status.
struct GraspCheck {
  Grasp grasp;
  FcResult fc;           // the experiment's FC test
  GraspQuality quality;  // ε from the hull
  bool contacts_compatible = true;  // fingertips can touch these contacts at once
  std::string contacts_message;     // ... and if not, why
  IkResult ik;           // the experiment's IK solver, graded by the full criterion
  HandConfiguration hand;
};
GraspCheck check_grasp(const Experiment& experiment, const Grasp& grasp);
std::string check_json(const Experiment& experiment, const GraspCheck& check);

// What `reachgrasp check --contacts CONTACTS` prints: CONTACTS ("i,j,...", finger order)
// parsed and checked against the hand and the object (InputError naming
// "--contacts CONTACTS"), then the check_json of that grasp.
std::string check_contacts_json(const Experiment& experiment, const std::string& contacts);

}  // namespace reachgrasp
