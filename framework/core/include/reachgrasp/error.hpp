#pragma once
// The framework's exceptions: bad user input or configuration, and a stop request during
// loading.
//
// Numerical trouble (a flat hull, an IK that does not converge) is never an exception:
// it is a status in a result. InputError is for what the user wrote: an experiment
// file, an object file, a command-line value, a plugin library. Its message names what
// is wrong and where (file, line, key, value), ready to print as it is.

#include <stdexcept>
#include <string>

namespace reachgrasp {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message);
  ~InputError() override;
};

// A combination of plugins that one of them declares it cannot handle (a capability
// refusal): bad input for `run`, a skipped cell for `bench`.
class UnsupportedCombination : public InputError {
 public:
  using InputError::InputError;
  ~UnsupportedCombination() override;
};

// A plugin that threw or broke its contract (an output of the wrong size, a grasp outside
// the box it was asked for): bad input of its own kind. The message names the plugin and
// the entry point: "sampler 'grid': sample: why". The search ends with status
// plugin_error and this message; elsewhere it is bad input (exit 2).
class PluginError : public InputError {
 public:
  using InputError::InputError;
  ~PluginError() override;
};

// Work that was asked to stop (SIGINT, SIGTERM) before it produced anything, such as
// reading a large object file: the command writes nothing and exits with 128 + signal.
// (A search that is asked to stop is not an exception: it ends with status interrupted.)
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& message);
  ~Interrupted() override;
};

}  // namespace reachgrasp
