#pragma once
// What every plugin is: a descriptor, options, and a validity check (DESIGN §2).

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace boost::program_options {
class options_description;
}

namespace reachgrasp {

// Bumped whenever an interface of a plugin kind changes its layout or meaning. A
// library built against another version is refused by the loader.
// 2: Hand collision bodies; IkRequest carries a Reachability; IkResult a ReachReport.
// 3: IkRequest carries a StopToken.
// 4: Hand's entry points are non-virtual, its hooks the protected do_ members.
// 5: ForceClosureTest::do_evaluate receives the contacts (GraspContacts); samplers take a
//    RegionSet (contact regions of any kind) instead of a GraspBox of intervals.
// 6: Plugin::configure, a plugin's own files read once its options are valid (PluginContext).
// 7: ContactRegion records along which of two directions its representatives lie.
// 8: ReachWorkspace holds the bodies' bounding spheres.
// 9: MultiStartIkSolver::LocalResult carries the grade of a local solve that has one.
// 10: FclConvexBody (reachgrasp_spatial) holds its polytope for the depths of meeting shapes.
// 11: Hand::do_articulation (the kinematic tree for a simulator); the validator kind.
inline constexpr std::uint32_t kPluginAbiVersion = 11;

// Plain data exported by every plugin library as the symbol `reachgrasp_plugin_descriptor`.
struct PluginDescriptor {
  std::uint32_t abi_version;
  const char* kind;     // "hand" | "fc_test" | "sampler" | "ik" | "validator"
  const char* name;     // the name an experiment file selects it by: [hand] plugin = NAME
  const char* summary;  // one line
};

// A reason why a plugin cannot take part in a combination, or none.
struct Capability {
  bool supported = true;
  std::string reason;  // why not, when !supported
  static Capability yes() { return {}; }
  static Capability no(std::string why) { return {false, std::move(why)}; }
};

// An invalid option value: which key, and what is expected.
struct OptionProblem {
  std::string key;
  std::string message;
};

// A plugin's options, each declared once: its key, the field it sets (whose value is
// the default), a one-line description with units, and the values it accepts. add() is
// defined in options.hpp, with the usual conditions (at_least, above, ...).
class OptionTable {
 public:
  // Why a value is refused ("expected a finite number >= 0"), or nothing.
  template <class T>
  using Accepts = std::function<std::optional<std::string>(const T&)>;

  // key: a string literal; field: a member of the plugin (both outlive the table).
  template <class T>
  OptionTable& add(const char* key, T* field, std::string description, Accepts<T> accepts = {});
  // Binds every key to its field (Boost.Program_options), in the order added.
  void declare(boost::program_options::options_description& options) const;
  // The first key, in the order added, whose value is refused.
  std::optional<OptionProblem> problem() const;

 private:
  struct Entry {
    std::function<void(boost::program_options::options_description&)> declare;
    std::function<std::optional<OptionProblem>()> check;
  };
  std::vector<Entry> entries_;
};

// What a plugin's set-up may need beyond its options.
struct PluginContext {
  // The directory relative file names in the plugin's options are resolved against: the
  // experiment file's ("" : the working directory) ...
  std::string directory;
  // ... or, for a key read from a section's include file, that file's.
  std::map<std::string, std::string> include_directories;  // key -> directory

  // The directory a relative file name given by `key` is relative to.
  const std::string& directory_of(const std::string& key) const {
    const auto found = include_directories.find(key);
    return found == include_directories.end() ? directory : found->second;
  }
};

// Base of every plugin interface. A plugin's options are the keys of its section in an
// experiment file (other than `plugin`): a plugin adds each to options_ in its
// constructor, once. The experiment reader has declare_options() bind them, stores and
// notifies them, calls validate(), then configure().
class Plugin {
 public:
  virtual ~Plugin();
  Plugin(const Plugin&) = delete;  // options_ points into the plugin's own fields
  Plugin& operator=(const Plugin&) = delete;

  // Adds this plugin's keys: options_'s (override to declare them otherwise).
  virtual void declare_options(boost::program_options::options_description& options);
  // A problem with the current option values, or none: options_'s. Called after the
  // options are set.
  virtual std::optional<OptionProblem> validate() const;
  // Set-up once the options are valid: a plugin that reads files of its own (a hand's
  // URDF) reads them here, resolving relative names against context.directory_of(key). A
  // problem names the key whose file is at fault and says where in it (the element).
  // Default: nothing to do.
  virtual std::optional<OptionProblem> configure(const PluginContext& context);
  // One line on what the plugin can handle (shown by `reachgrasp plugins`); empty: anything.
  virtual std::string capabilities() const;

  const PluginDescriptor& descriptor() const { return *descriptor_; }
  const char* name() const { return descriptor_->name; }

 protected:
  Plugin() = default;

  OptionTable options_;

 private:
  friend void set_plugin_descriptor(Plugin&, const PluginDescriptor&);
  const PluginDescriptor* descriptor_ = &kUnnamed;
  static const PluginDescriptor kUnnamed;
};

// Sets the descriptor of a plugin made without the loader (tests, static linking).
void set_plugin_descriptor(Plugin& plugin, const PluginDescriptor& descriptor);

}  // namespace reachgrasp
