#pragma once
// What every plugin is: a descriptor, options, and a validity check (DESIGN §2).

#include <cstdint>
#include <optional>
#include <string>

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
inline constexpr std::uint32_t kPluginAbiVersion = 5;

// Plain data exported by every plugin library as the symbol `reachgrasp_plugin_descriptor`.
struct PluginDescriptor {
  std::uint32_t abi_version;
  const char* kind;     // "hand" | "fc_test" | "sampler" | "ik"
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

// Base of every plugin interface. A plugin's options are the keys of its section in an
// experiment file (other than `plugin`): declare_options() binds them to the plugin's
// fields with Boost.Program_options (po::value(&field)->default_value(...)); the
// experiment reader stores and notifies them, then calls validate().
class Plugin {
 public:
  virtual ~Plugin();

  // Adds this plugin's keys. Each needs a default and a one-line description with units.
  virtual void declare_options(boost::program_options::options_description& options);
  // A problem with the current option values, or none. Called after the options are set.
  virtual std::optional<OptionProblem> validate() const;
  // One line on what the plugin can handle (shown by `reachgrasp plugins`); empty: anything.
  virtual std::string capabilities() const;

  const PluginDescriptor& descriptor() const { return *descriptor_; }
  const char* name() const { return descriptor_->name; }

 protected:
  Plugin() = default;

 private:
  friend void set_plugin_descriptor(Plugin&, const PluginDescriptor&);
  const PluginDescriptor* descriptor_ = &kUnnamed;
  static const PluginDescriptor kUnnamed;
};

// Sets the descriptor of a plugin made without the loader (tests, static linking).
void set_plugin_descriptor(Plugin& plugin, const PluginDescriptor& descriptor);

}  // namespace reachgrasp
