#pragma once
// The URDF hands of the repository (hands/<name>/: the URDF and hand.ini, its [hand]
// keys), loaded with the urdf plugin as an experiment's `include = hands/<name>/hand.ini`
// would load them.
#include <fstream>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hand.hpp"
#include "reachgrasp/plugin_loader.hpp"

namespace reachgrasp::testing {

inline std::string hand_directory(const std::string& name) { return std::string(REACHGRASP_SOURCE_DIR) + "/hands/" + name; }

// hand.ini's `key = value` lines (`#` comments), with `extra` on top.
inline std::map<std::string, std::string> urdf_hand_keys(const std::string& name,
                                                         const std::map<std::string, std::string>& extra = {}) {
  std::ifstream in(hand_directory(name) + "/hand.ini");
  std::map<std::string, std::string> keys;
  const auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    return b == std::string::npos ? std::string() : s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
  };
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find('#')));
    if (const auto equals = line.find('='); equals != std::string::npos)
      keys[trim(line.substr(0, equals))] = trim(line.substr(equals + 1));
  }
  for (const auto& [key, value] : extra) keys[key] = value;
  return keys;
}

inline PluginPtr<Hand> load_urdf_hand(const PluginLoader& loader, const std::string& name,
                                      const std::map<std::string, std::string>& extra = {}) {
  PluginPtr<Hand> hand = loader.load<Hand>("urdf");
  const auto problem = configure_plugin_options(*hand, urdf_hand_keys(name, extra), PluginContext{hand_directory(name), {}});
  EXPECT_FALSE(problem) << problem->key << ": " << problem->message;
  return hand;
}

}  // namespace reachgrasp::testing
