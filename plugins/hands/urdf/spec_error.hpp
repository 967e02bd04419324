#pragma once
// What is wrong with a hand's URDF or spec, and the [hand] key that names the culprit.
#include <stdexcept>
#include <string>

namespace reachgrasp::urdf_hand {

struct SpecError : std::runtime_error {
  SpecError(std::string key_, const std::string& message) : std::runtime_error(message), key(std::move(key_)) {}
  std::string key;
};

}  // namespace reachgrasp::urdf_hand
