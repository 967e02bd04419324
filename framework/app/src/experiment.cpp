#include "reachgrasp/experiment.hpp"
#include "reachgrasp/did_you_mean.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <boost/program_options.hpp>

#include "reachgrasp/axis_text.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/format.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/wrench.hpp"
#include "reachgrasp/plugin_call.hpp"
#include "reachgrasp/spatial_problem.hpp"
#include "beside.hpp"
#include "option_text.hpp"
#include "text.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace reachgrasp {
namespace {

using text::trim;

const std::array<const char*, 11> kSections = {"object", "contact", "environment", "hand",     "fc_test", "sampler",
                                               "ik",     "search",  "task",        "validate", "output"};

bool is_section(const std::string& name) {
  return std::find(kSections.begin(), kSections.end(), name) != kSections.end();
}

// "(did you mean ...) (sections: ...)" for a section that is not one.
std::string known_sections(const std::string& unknown) {
  std::string list;
  for (const char* s : kSections) list += (list.empty() ? "" : ", ") + std::string(s);
  return did_you_mean(unknown, {std::begin(kSections), std::end(kSections)}) + " (sections: " + list + ")";
}

// One key of the file or of a --set (origin "FILE:LINE" or "--set ...").
using RawEntry = text::KeyValue;

void check_section(const std::string& section, const std::string& origin) {
  if (!is_section(section)) throw InputError(origin + ": unknown section [" + section + "]" + known_sections(section));
}

// An experiment file's lines (its sections checked as read) as entries: none outside a
// section, none set twice.
std::vector<RawEntry> checked_entries(std::vector<RawEntry> lines) {
  std::vector<RawEntry> entries;
  for (RawEntry& line : lines) {
    if (line.section.empty())
      throw InputError(line.origin + ": key outside any section: '" + line.key + " = " + line.value + "'");
    for (const RawEntry& previous : entries)
      if (previous.section == line.section && previous.key == line.key)
        throw InputError(line.origin + ": [" + line.section + "] " + line.key + " is set twice (first at " +
                         previous.origin + ")");
    entries.push_back(std::move(line));
  }
  return entries;
}

// The INI layer: sections, `key = value` lines, `#` and `;` comments. Values are kept
// as text; Boost.Program_options gives them their types per section below.
std::vector<RawEntry> read_entries(const fs::path& file) {
  return checked_entries(
      text::read_key_values(text::read_text_file(file, "experiment file", 1 << 20), file.string(), check_section));
}

void apply_override(const std::string& text, std::vector<RawEntry>& entries) {
  const std::string origin = "--set " + text;
  const auto equals = text.find('=');
  const auto dot = text.find('.');
  if (equals == std::string::npos || dot == std::string::npos || dot > equals)
    throw InputError(origin + ": expected --set section.key=value");
  RawEntry entry{trim(text.substr(0, dot)), trim(text.substr(dot + 1, equals - dot - 1)),
                 trim(text.substr(equals + 1)), origin};
  if (!is_section(entry.section))
    throw InputError(origin + ": unknown section '" + entry.section + "'" + known_sections(entry.section));
  if (entry.key.empty()) throw InputError(origin + ": missing key");
  for (RawEntry& existing : entries)
    if (existing.section == entry.section && existing.key == entry.key) {
      existing = std::move(entry);
      return;
    }
  entries.push_back(std::move(entry));
}

bool is_plugin_section(const std::string& section) {
  return section == "hand" || section == "fc_test" || section == "sampler" || section == "ik" ||
         section == "validate";
}

// Directories of the keys read from include files, by section (PluginContext).
using IncludeDirectories = std::map<std::string, std::map<std::string, std::string>>;

// A plugin section's `include = FILE` (relative to the experiment file): FILE's
// `key = value` lines (no sections) join the section's keys, except those the section
// or a --set gives itself. The include entry is replaced by them; `config` records it.
void expand_includes(std::vector<RawEntry>& entries, const fs::path& experiment, IncludeDirectories& directories,
                     std::vector<ConfigEntry>& config) {
  std::vector<RawEntry> included;
  for (auto entry = entries.begin(); entry != entries.end();) {
    if (entry->key != "include") {
      ++entry;
      continue;
    }
    if (!is_plugin_section(entry->section))
      throw InputError(entry->origin + ": [" + entry->section + "] include: only plugin sections ([hand], [fc_test], "
                       "[sampler], [ik]) take an include file");
    const fs::path file = fs::path(entry->value).is_absolute() ? fs::path(entry->value)
                                                               : experiment.parent_path() / entry->value;
    const auto refuse_section = [&](const std::string& section, const std::string& origin) {
      throw InputError(origin + ": [" + section + "]: an include file holds the keys of one section, without headers");
    };
    std::vector<RawEntry> lines;
    try {
      lines = text::read_key_values(text::read_text_file(file, "include file", 1 << 20), file.string(), refuse_section);
    } catch (const InputError& error) {
      throw InputError(entry->origin + ": [" + entry->section + "] include = " + entry->value + ": " + error.what());
    }
    for (RawEntry& line : lines) {
      if (line.key == "include") throw InputError(line.origin + ": an include file cannot include another");
      const auto given = [&](const RawEntry& e) { return e.section == entry->section && e.key == line.key; };
      if (std::any_of(entries.begin(), entries.end(), given) || std::any_of(included.begin(), included.end(), given))
        continue;
      line.section = entry->section;
      directories[line.section][line.key] = file.parent_path().string();
      included.push_back(std::move(line));
    }
    config.push_back({entry->section, "include", entry->value, entry->origin});
    entry = entries.erase(entry);
  }
  entries.insert(entries.end(), included.begin(), included.end());
}

template <class T>
bool holds(const po::value_semantic* semantic) {
  return dynamic_cast<const po::typed_value<T>*>(semantic) != nullptr;
}

std::string expected_value(const po::value_semantic* semantic) {
  if (holds<double>(semantic)) return "a number";
  if (holds<int>(semantic) || holds<long>(semantic)) return "an integer";
  if (holds<unsigned>(semantic) || holds<unsigned long>(semantic) || holds<unsigned long long>(semantic))
    return "a non-negative integer";
  if (holds<bool>(semantic)) return "true or false";
  return "a valid value";
}

bool is_unsigned(const po::value_semantic* semantic) {
  return holds<unsigned>(semantic) || holds<unsigned long>(semantic) || holds<unsigned long long>(semantic);
}

// "(did you mean ...) (known keys: ...)" for a key that is not one of `options`.
std::string known_keys(const std::string& unknown, const po::options_description& options) {
  std::vector<std::string> keys;
  std::string list;
  for (const auto& option : options.options()) {
    keys.push_back(option->long_name());
    list += (list.empty() ? "" : ", ") + keys.back();
  }
  return did_you_mean(unknown, keys) + " (known keys: " + list + ")";
}

// Why `value` cannot be stored for `key` (an unknown key, a value of the wrong type), or
// nothing once it is stored into `values`.
struct StoreProblem {
  bool unknown_key = false;
  std::string message;  // "unknown key 'k' (known keys: ...)" or "expected ..."
};
std::optional<StoreProblem> store_value(const po::options_description& options, const std::string& key,
                                        const std::string& value, po::variables_map& values) {
  const po::option_description* description = options.find_nothrow(key, false);
  if (description == nullptr)
    return StoreProblem{true, "unknown key '" + key + "'" + known_keys(key, options)};
  const po::value_semantic* semantic = description->semantic().get();
  // lexical_cast reads "-1" as a huge unsigned value; refuse it here.
  if (is_unsigned(semantic) && value.find('-') != std::string::npos)
    return StoreProblem{false, "expected " + expected_value(semantic)};
  po::parsed_options parsed(&options);
  parsed.options.emplace_back(key, std::vector<std::string>{value});
  try {
    po::store(parsed, values);
  } catch (const po::error&) {
    return StoreProblem{false, "expected " + expected_value(semantic)};
  }
  return std::nullopt;
}

// Gives the entries of one section their types through `options` (whose values are
// bound to fields), applies the defaults, and records the effective configuration.
// Returns the keys that were set explicitly.
std::set<std::string> store_section(const std::string& section, const po::options_description& options,
                                    const std::vector<RawEntry>& entries, std::vector<ConfigEntry>& config) {
  po::variables_map values;
  std::set<std::string> given;
  std::map<std::string, std::string> origins;
  for (const RawEntry& entry : entries) {
    if (entry.section != section) continue;
    if (const std::optional<StoreProblem> problem = store_value(options, entry.key, entry.value, values))
      throw InputError(entry.origin + ": [" + section + "] " +
                       (problem->unknown_key ? "" : entry.key + " = " + entry.value + ": ") + problem->message);
    given.insert(entry.key);
    origins[entry.key] = entry.origin;
  }
  po::store(po::parsed_options(&options), values);  // the defaults of keys not given
  po::notify(values);
  for (const auto& option : options.options()) {
    const std::string& key = option->long_name();
    if (!values.count(key)) continue;
    const auto [text, type] = any_to_text(values[key].value());
    config.push_back({section, key, text, origins.count(key) ? origins[key] : std::string("default"), type});
  }
  return given;
}

std::string location_of(const std::vector<ConfigEntry>& config, const std::string& file, const std::string& section,
                        const std::string& key) {
  for (const ConfigEntry& entry : config)
    if (entry.section == section && entry.key == key) {
      const std::string origin = entry.origin == "default" ? file : entry.origin;
      return origin + ": [" + section + "] " + key + " = " + entry.value;
    }
  return file + ": [" + section + "] " + key;
}

// After a plugin's options are stored: its validate(), then its configure().
std::optional<OptionProblem> validate_and_configure(Plugin& plugin, const PluginContext& context) {
  const char* kind = plugin.descriptor().kind;
  if (auto problem = detail::call_plugin(kind, plugin, "validate", [&] { return plugin.validate(); })) return problem;
  return detail::call_plugin(kind, plugin, "configure", [&] { return plugin.configure(context); });
}

// Loads the plugin named by the section's `plugin` key (or the default) and stores the
// section's other keys into the plugin's own options.
template <class Interface>
PluginPtr<Interface> configure_plugin(const std::string& section, const char* default_name,
                                      const std::vector<RawEntry>& entries, const std::string& file,
                                      const IncludeDirectories& includes, const PluginLoader& loader,
                                      std::vector<ConfigEntry>& config) {
  std::string name = default_name ? default_name : "";
  std::string origin = file;
  for (const RawEntry& entry : entries)
    if (entry.section == section && entry.key == "plugin") {
      name = entry.value;
      origin = entry.origin;
    }
  const auto list_available = [&] {
    std::string list;
    for (const std::string& n : loader.available(Interface::kKind)) list += (list.empty() ? "" : ", ") + n;
    return list.empty() ? std::string("none found") : list;
  };
  if (name.empty())
    throw InputError(origin + ": [" + section + "] plugin is required (available: " + list_available() + ")");
  PluginPtr<Interface> plugin;
  try {
    plugin = loader.load<Interface>(name);
  } catch (const InputError& error) {
    throw InputError(origin + ": [" + section + "] plugin = " + name + ": " + error.what());
  }
  std::string plugin_name;
  po::options_description options("[" + section + "] " + name);
  options.add_options()("plugin", po::value(&plugin_name)->default_value(name), "the plugin of this section");
  // What the plugin's own option code throws names it, as its other entry points do.
  detail::call_plugin(Interface::kKind, *plugin, "declare_options", [&] { plugin->declare_options(options); });
  store_section(section, options, entries, config);
  PluginContext context{fs::path(file).parent_path().string(), {}};
  if (const auto found = includes.find(section); found != includes.end()) context.include_directories = found->second;
  if (const auto problem = validate_and_configure(*plugin, context))
    throw InputError(location_of(config, file, section, problem->key) + ": " + problem->message);
  return plugin;
}

// The hand's span (the largest distance between its bodies' reference points, at the
// origin of its variables held in their bounds) against the object's size (its bounding
// box's diagonal): ten times apart or more, a unit is likely wrong, which nothing else can
// tell ([hand] scale, [object] unit or scale). A hand without bodies has no size.
std::optional<std::string> size_mismatch(const Hand& hand, const GraspProblem& problem) {
  if (hand.collision_bodies().empty()) return std::nullopt;
  Eigen::VectorXd lower, upper;
  hand.variable_bounds(lower, upper);
  BodyPoses poses;
  try {
    hand.body_poses(Eigen::VectorXd::Zero(lower.size()).cwiseMax(lower).cwiseMin(upper), poses, false);
  } catch (const PluginError&) {
    return std::nullopt;  // the search names a hand that breaks its contract
  }
  double span = 0.0;
  for (const BodyPose& a : poses.poses)
    for (const BodyPose& b : poses.poses)
      span = std::max({span, (a.a - b.a).norm(), (a.a - b.b).norm(), (a.b - b.b).norm()});
  const Eigen::Matrix3Xd& points = problem.surface().points();
  const double size = (points.rowwise().maxCoeff() - points.rowwise().minCoeff()).norm();
  if (!(span > 0.0 && size > 0.0) || (span < 10.0 * size && size < 10.0 * span)) return std::nullopt;
  const auto rounded = [](double value) {
    std::ostringstream text;
    text << std::setprecision(3) << value;
    return text.str();
  };
  return "the hand spans " + rounded(span) + " object units and the object " + rounded(size) + " (" +
         rounded(std::max(span, size) / std::min(span, size)) +
         " times apart): are [hand] scale and [object] unit and scale right?";
}

void require(bool ok, const std::vector<ConfigEntry>& config, const std::string& file, const std::string& section,
             const std::string& key, const std::string& expected) {
  if (!ok) throw InputError(location_of(config, file, section, key) + ": expected " + expected);
}

}  // namespace

LoadedHand load_hand(const fs::path& file, const std::vector<std::string>& overrides, const PluginLoader& loader) {
  const std::string name = file.string();
  bool sections = false;
  std::vector<RawEntry> lines = text::read_key_values(
      text::read_text_file(file, "hand or experiment file", 1 << 20), name,
      [&](const std::string& section, const std::string& origin) {
        check_section(section, origin);
        sections = true;
      });
  std::vector<RawEntry> entries;
  if (sections) {
    entries = checked_entries(std::move(lines));
  } else {  // a hand file: what an experiment's [hand] include = FILE gives
    const std::string origin = name + " (a hand file)";
    entries.push_back({"hand", "include", file.filename().string(), origin});
    if (std::none_of(lines.begin(), lines.end(), [](const RawEntry& line) { return line.key == "plugin"; }))
      entries.push_back({"hand", "plugin", "urdf", origin});
  }
  for (const std::string& text : overrides) apply_override(text, entries);
  LoadedHand loaded;
  IncludeDirectories includes;
  expand_includes(entries, file, includes, loaded.config);
  loaded.hand = configure_plugin<Hand>("hand", nullptr, entries, name, includes, loader, loaded.config);
  return loaded;
}

std::optional<OptionProblem> configure_plugin_options(Plugin& plugin, const std::map<std::string, std::string>& values,
                                                      const PluginContext& context) {
  po::options_description options;
  detail::call_plugin(plugin.descriptor().kind, plugin, "declare_options", [&] { plugin.declare_options(options); });
  po::variables_map stored;
  for (const auto& [key, value] : values)
    if (std::optional<StoreProblem> problem = store_value(options, key, value, stored))
      return OptionProblem{key, std::move(problem->message)};
  po::store(po::parsed_options(&options), stored);  // the defaults of keys not given
  po::notify(stored);
  return validate_and_configure(plugin, context);
}

std::string Experiment::where(const std::string& section, const std::string& key) const {
  return location_of(config, file.string(), section, key);
}

SearchResult run_search(const Experiment& experiment, SearchProgress* progress) {
  SearchOptions options = experiment.search;
  options.progress = progress;
  return search_reachable_grasp(*experiment.problem, *experiment.hand, *experiment.fc_test, *experiment.sampler,
                                *experiment.ik, options);
}

Grasp parse_contacts(const std::string& text, const std::string& where) {
  Grasp grasp;
  if (const std::string whole = trim(text); !whole.empty() && whole.back() == ',')  // getline drops the empty last item
    throw InputError(where + ": expected contact indices 'i,j,...' (non-negative integers), got '" + text +
                     "' (a trailing comma)");
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    item = trim(item);
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || error != std::errc() || end != item.data() + item.size())
      throw InputError(where + ": expected contact indices 'i,j,...' (non-negative integers), got '" + text + "'");
    if (grasp.size() == kMaxFingers)
      throw InputError(where + ": more than " + std::to_string(kMaxFingers) + " contacts");
    if (value > std::numeric_limits<std::uint32_t>::max())
      throw InputError(where + ": contact " + item + " is out of range");
    grasp.push_back(value);
  }
  if (grasp.size() == 0) throw InputError(where + ": expected contact indices 'i,j,...', got nothing");
  return grasp;
}

void check_contacts(const Grasp& grasp, std::size_t fingers, std::size_t points, const std::string& where) {
  if (grasp.size() != fingers)
    throw InputError(where + ": expected " + std::to_string(fingers) + " contacts (one per finger), got " +
                     std::to_string(grasp.size()));
  for (std::size_t i = 0; i < grasp.size(); ++i)
    if (grasp[i] >= points)
      throw InputError(where + ": contact " + std::to_string(grasp[i]) + " is out of range: the object has " +
                       std::to_string(points) + " points (0.." + std::to_string(points - 1) + ")");
}

Experiment load_experiment(const fs::path& file, const std::vector<std::string>& overrides, const PluginLoader& loader,
                           const StopToken& stop) {
  std::vector<RawEntry> entries = read_entries(file);
  for (const std::string& text : overrides) apply_override(text, entries);
  const std::string name = file.string();

  Experiment experiment;
  experiment.file = file;
  std::vector<ConfigEntry>& config = experiment.config;
  IncludeDirectories includes;
  expand_includes(entries, file, includes, config);

  // [object]
  ObjectSpec& spec = experiment.object_spec;
  std::string object_file;
  {
    po::options_description options("[object]");
    options.add_options()
        ("shape", po::value(&spec.shape)->default_value(""),
         "planar: rectangle | trapezium | ellipse | star | polygon | point_file; 3-D: sphere | box | cylinder | superquadric | mesh")
        ("points", option(&spec.points), "boundary points after resampling; 3-D: contact candidates, at least (a mesh file: subdivided up to, decimated down to; >= 8)")
        ("width", option(&spec.width), "rectangle, box: extent along x")
        ("height", option(&spec.height), "rectangle, trapezium, box: extent along y")
        ("depth", option(&spec.depth), "box: extent along z")
        ("radius", option(&spec.radius), "sphere, cylinder: radius")
        ("length", option(&spec.length), "cylinder: extent along its axis z")
        ("c", option(&spec.c), "superquadric: semi-axis along z")
        ("e1", option(&spec.e1), "superquadric: exponent along z, in (0, 2]")
        ("e2", option(&spec.e2), "superquadric: exponent round z, in (0, 2]")
        ("unit", option(&spec.unit), "mesh: the file's length unit, m | cm | mm | in (objects are in mm)")
        ("repair", option(&spec.repair), "mesh: re-wind faces wound inward or inconsistently and close small holes (false: refuse such a mesh)")
        ("solid", option(&spec.solid), "mesh: what the hand must not enter, mesh (the mesh itself, concavities free) | hull (its convex hull)")
        ("max_hole", option(&spec.max_hole), "mesh: longest hole closed, its length round as a fraction of the bounding-box diagonal (>= 0)")
        ("bottom", option(&spec.bottom), "trapezium: bottom edge length")
        ("top", option(&spec.top), "trapezium: top edge length")
        ("a", option(&spec.a), "ellipse, superquadric: semi-axis along x")
        ("b", option(&spec.b), "ellipse, superquadric: semi-axis along y")
        ("scale", option(&spec.scale), "star: scale of r(phi); mesh: object units per file unit, after unit")
        ("p", option(&spec.p), "star: r(phi) = p / (1 + eps cos(m phi))")
        ("eps", option(&spec.eps), "star: eccentricity, 0 <= eps < 1")
        ("m", option(&spec.m), "star: number of lobes")
        ("file", po::value(&object_file)->default_value(""), "polygon, point_file, mesh: data file, relative to the experiment file")
        ("thickness", option(&spec.thickness), "every planar shape: the object is a prism this thick, centred on the contact plane (> 0)");
    spec.given_keys = store_section("object", options, entries, config);
    spec.origin = name;
    if (!object_file.empty()) spec.file = fs::path(object_file).is_absolute() ? fs::path(object_file)
                                                                               : file.parent_path() / object_file;
    require(!spec.shape.empty(), config, name, "object", "shape",
            "a shape: rectangle, trapezium, ellipse, star, polygon, point_file, sphere, box, cylinder, superquadric or mesh");
  }
  const bool spatial = is_spatial_shape(spec.shape);
  // [contact]
  FrictionModel friction;
  {
    po::options_description options("[contact]");
    options.add_options()
        ("friction", option(&friction.mu), "Coulomb friction coefficient mu (>= 0; 0 is frictionless)")
        ("edges", option(&friction.edges), "3-D objects: edges m of the linearised friction cone (>= 3)")
        ("torsion", option(&friction.torsion), "3-D objects: soft-finger contacts, |torque about the normal| <= torsion * normal force (object units, >= 0; 0: point contacts)");
    const std::set<std::string> given = store_section("contact", options, entries, config);
    require(std::isfinite(friction.mu) && friction.mu >= 0.0, config, name, "contact", "friction",
            "a finite friction coefficient >= 0");
    require(!given.count("edges") || spatial, config, name, "contact", "edges",
            "no edges key for a planar object (its friction cone has two edges)");
    require(friction.edges >= 3 && friction.edges <= 64, config, name, "contact", "edges",
            "a number of cone edges in 3..64");
    require(!given.count("torsion") || spatial, config, name, "contact", "torsion",
            "no torsion key for a planar object (its contacts turn it about no normal)");
    require(std::isfinite(friction.torsion) && friction.torsion >= 0.0, config, name, "contact", "torsion",
            "a finite torsional friction length >= 0");
  }
  // [environment]
  std::string plane = "none";
  double gap = 0.0, clearance = kDefaultSupportClearance;
  {
    po::options_description options("[environment]");
    options.add_options()
        ("plane", po::value(&plane)->default_value(plane), "3-D objects: the support plane the object stands on, none or its upward normal in the object's frame (z, -y, ... or 'x y z')")
        ("gap", option(&gap), "the plane's distance below the object's lowest point (object units, >= 0; 0: the object stands on it)")
        ("clearance", option(&clearance), "a fingertip touching a contact is at least this high above the plane (object units, >= 0)");
    store_section("environment", options, entries, config);
    require(plane == "none" || (spatial && parse_axis(plane)), config, name, "environment", "plane",
            spatial ? "none or an axis (x, -y, ...) or three finite numbers not all zero"
                    : "none for a planar object (a support plane is for 3-D objects)");
    require(std::isfinite(gap) && gap >= 0.0, config, name, "environment", "gap", "a finite distance >= 0");
    require(std::isfinite(clearance) && clearance >= 0.0, config, name, "environment", "clearance",
            "a finite height >= 0");
  }
  // Plugins. The defaults suit the problem: an exact FC test fast in its dimension (the
  // planar hull's facets; in R^6 the simplex method's LP), and the hand's own closed-form
  // IK where it has one, else the fast generic solver.
  experiment.hand = configure_plugin<Hand>("hand", nullptr, entries, name, includes, loader, config);
  // Two point contacts never resist a torque about the line through them.
  require(!spatial || friction.soft() || experiment.hand->finger_count() > 2, config, name, "contact", "torsion",
          "torsion > 0 (soft fingers) for a hand of " + std::to_string(experiment.hand->finger_count()) +
              " fingers on a 3-D object: point contacts of fewer than 3 fingers are never force closure in 3-D");
  experiment.fc_test = configure_plugin<ForceClosureTest>("fc_test", spatial ? "simplex" : "facet_enumeration", entries,
                                                          name, includes, loader, config);
  experiment.sampler = configure_plugin<BoxSampler>("sampler", "grid", entries, name, includes, loader, config);
  experiment.ik = configure_plugin<IkSolver>("ik", experiment.hand->has_closed_form() ? "closed_form" : "lm", entries,
                                             name, includes, loader, config);
  // [search]
  SearchOptions& search = experiment.search;
  search.interrupt = stop.interrupt();
  std::set<std::string> search_given;
  // A hand with fingertip bodies is judged by the authors' targets by default: each
  // fingertip within 1.5 mm of its contact (object units: mm), R <= 1.5 mm a finger.
  if (!experiment.hand->collision_bodies().empty()) {
    search.reach.finger_tolerance = kAuthorsFingerTolerance;
    search.reach.reach_tolerance = kAuthorsFingerTolerance * static_cast<double>(experiment.hand->finger_count());
  }
  std::string start;
  {
    po::options_description options("[search]");
    options.add_options()
        ("seed", option(&search.seed), "seed of all randomness of the run")
        ("quality_ratio", option(&search.quality_ratio), "rho / epsilon0 of each ICRS, in (0, 1]")
        ("reach_tolerance", option(&search.reach.reach_tolerance), "reachable when R <= this (object units)")
        ("finger_tolerance", option(&search.reach.finger_tolerance), "... and every fingertip within this of its contact (object units; inf: no bound)")
        ("normal_tolerance", option(&search.reach.normal_tolerance_deg), "... and every fingertip normal within this of the inward surface normal (degrees, (0, 180])")
        ("penetration_tolerance", option(&search.reach.penetration_tolerance), "... and no fingertip deeper than this in the object (object units)")
        ("check_normal", option(&search.reach.check_normal), "apply the normal check (2)")
        ("check_penetration", option(&search.reach.check_penetration), "apply the fingertip penetration check (3)")
        ("check_fingertip_collision", option(&search.reach.check_fingertip_collision), "apply the fingertip-fingertip check (4)")
        ("check_hand_object", option(&search.reach.check_hand_object), "apply the links and palm against the object check (5)")
        ("check_hand_self", option(&search.reach.check_hand_self), "apply the finger against finger check (6)")
        ("check_environment", option(&search.reach.check_environment), "apply the bodies above the support plane check (7)")
        ("max_iterations", option(&search.max_iterations), "ICRS computed, at most")
        ("max_evaluations", option(&search.max_evaluations), "reachability costs evaluated, at most")
        ("max_seconds", option(&search.max_seconds), "wall time of the search (s), at most")
        ("max_starts", option(&search.max_starts), "starting FC grasps, at most")
        ("start_candidates", option(&search.start_candidates), "random FC grasps to pick each start from")
        ("restart_after", option(&search.restart_after), "restart once a start's walk has computed this many ICRS without a lower merit (0: never)")
        ("hand_starts", option(&search.hand_starts), "start = hand: best-margin candidates the hand is closed onto")
        ("max_assignments", option(&search.max_assignments), "finger assignments tried at each start: beyond this many, those whose best starting posture fits the contacts best (>= 1)")
        ("start", po::value(&start)->default_value(spatial ? "hand" : "random"),
         "first start 'i,j,...' in finger order, 'random' (the best-margin random FC grasp) or 'hand' (the candidate the "
         "hand reaches best once closed onto the surface; 3-D objects, the default there)");
    search_given = store_section("search", options, entries, config);
    if (const std::optional<OptionProblem> problem = search.problem())
      throw InputError(location_of(config, name, "search", problem->key) + ": " + problem->message);
  }
  // [task]
  {
    po::options_description options("[task]");
    options.add_options()
        ("mass", option(&experiment.task.mass), "the object's mass (kg, >= 0): a found grasp's least grip against its weight in each of +-x, +-y, +-z")
        ("gravity", option(&experiment.task.gravity), "gravity's acceleration (m/s^2, >= 0)")
        ("squeeze", option(&experiment.task.squeeze), "the squeeze presses every contact this many times the most any contact needs against the weight (> 0)")
        ("stiffness", option(&experiment.task.stiffness), "the hand's servo gain at each revolute joint (N m/rad, > 0)")
        ("slide_stiffness", option(&experiment.task.slide_stiffness), "... at each prismatic joint (N/m, > 0)")
        ("pregrasp", option(&experiment.task.pregrasp), "the pregrasp: each fingertip opened this far back from its contact (mm, >= 0)");
    store_section("task", options, entries, config);
    for (const auto& [key, value] : {std::pair{"squeeze", experiment.task.squeeze},
                                     {"stiffness", experiment.task.stiffness},
                                     {"slide_stiffness", experiment.task.slide_stiffness}})
      require(std::isfinite(value) && value > 0.0, config, name, "task", key, "a finite number > 0");
    require(std::isfinite(experiment.task.pregrasp) && experiment.task.pregrasp >= 0.0, config, name, "task",
            "pregrasp", "a finite distance >= 0 (mm)");
    require(std::isfinite(experiment.task.mass) && experiment.task.mass >= 0.0, config, name, "task", "mass",
            "a finite mass >= 0 (kg)");
    require(std::isfinite(experiment.task.gravity) && experiment.task.gravity >= 0.0, config, name, "task", "gravity",
            "a finite acceleration >= 0 (m/s^2)");
  }
  // [validate]: no validator without the section; mujoco where it names no plugin.
  if (std::any_of(entries.begin(), entries.end(), [](const RawEntry& e) { return e.section == "validate"; }))
    experiment.validator = configure_plugin<Validator>("validate", "mujoco", entries, name, includes, loader, config);
  // [output]
  {
    po::options_description options("[output]");
    options.add_options()
        ("figure", option(&experiment.output.figure), "write figure.svg")
        ("view", option(&experiment.output.view), "3-D objects: write view.html, a WebGL page with three.js inlined");
    store_section("output", options, entries, config);
  }

  // The object, then what depends on it and on the plugins together.
  if (spatial) {
    SpatialObject object = make_spatial_object(spec);
    experiment.object_repairs = object.repairs;
    experiment.object_file_vertices = object.file_vertices;
    std::optional<SupportPlane> support;
    if (plane != "none") support = SupportPlane::under(object.mesh.vertices, *parse_axis(plane), gap, clearance);
    const auto make = variable_beside<SpatialProblemFactory>(REACHGRASP_SPATIAL_FILE, "reachgrasp_make_spatial_problem");
    try {
      experiment.problem = make(std::move(object.mesh), friction, std::move(object.description), std::move(object.solid),
                                object.solid_is_hull ? SpatialProblem::SolidKind::hull : SpatialProblem::SolidKind::mesh,
                                std::move(support));
    } catch (const std::invalid_argument& error) {
      throw InputError(name + ": [object]: " + error.what());
    }
  } else {
    experiment.problem = std::make_shared<const PlanarProblem>(make_object(spec, stop), friction.mu, spec.thickness);
  }
  if (start == "hand") {
    require(spatial, config, name, "search", "start", "random or contacts for a planar object (hand closes onto 3-D surfaces)");
    search.start_choice = SearchOptions::StartChoice::hand;
    // A walk from a hand-closed start that stagnates gives way to the next such start.
    if (!search_given.count("restart_after")) {
      search.restart_after = kHandStartRestartAfter;
      for (ConfigEntry& entry : config)
        if (entry.section == "search" && entry.key == "restart_after") entry.value = std::to_string(search.restart_after);
    }
  } else if (!start.empty() && start != "random") {
    const std::string where = location_of(config, name, "search", "start");
    search.start = parse_contacts(start, where);
    check_contacts(*search.start, experiment.hand->finger_count(), experiment.problem->size(), where);
  }
  if (std::optional<std::string> mismatch = size_mismatch(*experiment.hand, *experiment.problem))
    experiment.warnings.push_back(name + ": " + *mismatch);
  for (const std::string& warning : experiment.hand->warnings())
    experiment.warnings.push_back(name + ": [hand]: " + warning);
  const Capability ik = detail::call_plugin(IkSolver::kKind, *experiment.ik, "supports",
                                            [&] { return experiment.ik->supports(*experiment.hand); });
  if (!ik.supported)
    throw UnsupportedCombination(location_of(config, name, "ik", "plugin") + ": cannot work with [hand] plugin = " +
                     experiment.hand->name() + ": " + ik.reason);
  const Capability fc = detail::call_plugin(ForceClosureTest::kKind, *experiment.fc_test, "supports", [&] {
    return experiment.fc_test->supports(experiment.hand->finger_count(), experiment.problem->wrenches_per_contact(),
                                        experiment.problem->dimension());
  });
  if (!fc.supported)
    throw UnsupportedCombination(location_of(config, name, "fc_test", "plugin") + ": cannot decide grasps of [hand] plugin = " +
                     experiment.hand->name() + ": " + fc.reason);
  return experiment;
}

}  // namespace reachgrasp
