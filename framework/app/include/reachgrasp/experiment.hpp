#pragma once
// Experiment files: INI sections [object] [contact] [hand] [fc_test] [sampler] [ik]
// [search] [output], read with Boost.Program_options (DESIGN §3).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/object_spec.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/problem.hpp"
#include "reachgrasp/sampler.hpp"
#include "reachgrasp/search.hpp"
#include "reachgrasp/validator.hpp"

namespace reachgrasp {

// The [output] section.
// The [task] section: what a found grasp must hold (issue 32): the object's weight, at its
// centre (the object frame's origin), in each of ±x, ±y, ±z.
struct TaskOptions {
  double mass = 0.1;      // kg, >= 0
  double gravity = 9.81;  // m/s², >= 0: the weight m g is in N, its torques in N·mm
  // The grasp as a motion (plan_motion): the squeeze's least normal force at every contact
  // as a multiple of the largest any contact needs in the least grip against the weight (of
  // the weight over μ where a direction cannot be held), the hand's servo stiffness it is
  // planned for (and simulated with), and how far the pregrasp holds each fingertip out
  // (object units).
  double squeeze = 2.0;            // > 0
  double stiffness = 5.0;          // N·m/rad, > 0
  double slide_stiffness = 5000.0;  // N/m, > 0
  double pregrasp = 20.0;          // >= 0

  double weight() const { return mass * gravity; }
};

struct OutputOptions {
  bool figure = true;  // write figure.svg beside result.json
  bool view = true;    // a 3-D object: write view.html (viewer.hpp) too, where three.js is installed
};

// One key of the effective configuration: its value (defaults included), the type the
// key declares (result.json and bench.db write numbers and booleans as such), and origin.
struct ConfigEntry {
  enum class Type { text, integer, real, boolean };
  std::string section;
  std::string key;
  std::string value;
  std::string origin;  // "FILE:LINE", "--set", or "default"
  Type type = Type::text;
};

// The authors' distance target for a hand with fingertip bodies (mm): each fingertip, and
// each sphere centre against p − r n, within this of its target; the default
// finger_tolerance of such a hand, and n times it its reach_tolerance.
inline constexpr double kAuthorsFingerTolerance = 1.5;
// [environment] clearance's default (mm, object units): a fingertip touching a contact
// keeps this far above the support plane.
inline constexpr double kDefaultSupportClearance = 1.0;
// restart_after's default with start = hand (a 3-D object's default): a walk that goes this
// many ICRS without a lower merit gives way to the next hand-closed start.
inline constexpr std::size_t kHandStartRestartAfter = 5;

// A parsed and validated experiment, with its plugins loaded and its object built.
struct Experiment {
  std::filesystem::path file;
  ObjectSpec object_spec;
  // The object of [object] with its wrenches for [contact] friction (Coulomb μ, finite,
  // >= 0; in 3-D, cones of `edges` edges): a planar one (PlanarProblem, its solid the prism
  // of [object] thickness) or a 3-D mesh (SpatialProblem). Built once, shared read-only.
  std::shared_ptr<const GraspProblem> problem;
  // What was repaired in a mesh file to make it bound a solid (repair_mesh), one sentence
  // each: result.json's object.repairs, and a warning of the command.
  std::vector<std::string> object_repairs;
  // A decimated mesh file's: point k is the file's vertex object_file_vertices[k]
  // (result.json's object.file_vertices); empty where point k is vertex k.
  std::vector<std::uint32_t> object_file_vertices;
  // What may be wrong though nothing refuses it (a hand and an object ten times apart in
  // size), one sentence each naming the file: a warning of the command, result.json's
  // warnings.
  std::vector<std::string> warnings;
  SearchOptions search;
  TaskOptions task;
  OutputOptions output;
  PluginPtr<Hand> hand;
  PluginPtr<ForceClosureTest> fc_test;
  PluginPtr<BoxSampler> sampler;
  PluginPtr<IkSolver> ik;
  PluginPtr<Validator> validator;  // [validate] plugin: judges a found grasp; null without one
  std::vector<ConfigEntry> config;  // every key of every section, in section order

  // "FILE:LINE: [section] key = value" for messages about a key, or "FILE: [section] key".
  std::string where(const std::string& section, const std::string& key) const;
};

// Reads an experiment file, applies `overrides` ("section.key=value", from --set),
// loads the plugins, validates every value and builds the object. Unknown sections or
// keys, values of the wrong type or out of range, plugin combinations a plugin declares
// it cannot handle: InputError naming the file, line, key and what was expected. Reading
// the object polls `stop` (Interrupted when it asks), and the search and check of the
// experiment watch its interrupt flag (SearchOptions::interrupt).
Experiment load_experiment(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                           const PluginLoader& loader, const StopToken& stop = {});

// A hand alone, as `reachgrasp hand` shows it: the [hand] section of an experiment file
// (its other sections unread), or a hand file (hands/*/hand.ini: a [hand] section's keys
// without a header, included as an experiment's `[hand] include` would, its plugin urdf
// unless it names one), with `overrides` ("hand.key=value"). InputError as load_experiment.
struct LoadedHand {
  PluginPtr<Hand> hand;
  std::vector<ConfigEntry> config;  // the [hand] keys in effect
};
LoadedHand load_hand(const std::filesystem::path& file, const std::vector<std::string>& overrides,
                     const PluginLoader& loader);

// Sets a plugin's options from `values` (key -> text) as the experiment reader sets a
// section's (the defaults of the keys not given, then validate(), then configure() with
// `context`): for plugins made outside an experiment (tests, programs). The problem of an
// unknown key, a value of the wrong type, a value validate() refuses or a file
// configure() refuses, or none.
std::optional<OptionProblem> configure_plugin_options(Plugin& plugin, const std::map<std::string, std::string>& values,
                                                      const PluginContext& context = {});

// Runs the search of an experiment (DESIGN §1.6) with its object and plugins.
SearchResult run_search(const Experiment& experiment, SearchProgress* progress = nullptr);

// The experiment file's section of a plugin kind: the kind's name, but [validate] for a
// validator.
inline std::string plugin_section(const std::string& kind) { return kind == Validator::kKind ? "validate" : kind; }

// Parses contact indices "i,j,..." (non-negative integers); InputError naming `where`.
Grasp parse_contacts(const std::string& text, const std::string& where);

// Checks a grasp against a hand and an object: one contact per finger, each < points.
void check_contacts(const Grasp& grasp, std::size_t fingers, std::size_t points, const std::string& where);

}  // namespace reachgrasp
