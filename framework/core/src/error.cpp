#include "reachgrasp/error.hpp"

namespace reachgrasp {

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

InputError::~InputError() = default;

UnsupportedCombination::~UnsupportedCombination() = default;

PluginError::~PluginError() = default;

Interrupted::Interrupted(const std::string& message) : std::runtime_error(message) {}

Interrupted::~Interrupted() = default;

}  // namespace reachgrasp
