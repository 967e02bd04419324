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

// The Barrett coupled as the real BH8 (experiments/3d/box_barrett_bh8.ini's [hand] couple):
// one spread for fingers 1 and 2, each distal joint a third of its medial one.
inline const std::map<std::string, std::string> kBh8Coupling = {
    {"couple", "finger_2_prox_joint = -1 * finger_1_prox_joint, finger_1_dist_joint = 0.3333 * finger_1_med_joint, "
               "finger_2_dist_joint = 0.3333 * finger_2_med_joint, finger_3_dist_joint = 0.3333 * finger_3_med_joint"}};

// Three of the Allegro's four fingers (experiments/3d/box_allegro_three.ini's).
inline const std::map<std::string, std::string> kAllegroThreeFingers = {
    {"fingers", "thumb index middle"}, {"tip_links", "link_15.0_tip link_3.0_tip link_7.0_tip"}};

inline PluginPtr<Hand> load_urdf_hand(const PluginLoader& loader, const std::string& name,
                                      const std::map<std::string, std::string>& extra = {}) {
  PluginPtr<Hand> hand = loader.load<Hand>("urdf");
  const auto problem = configure_plugin_options(*hand, urdf_hand_keys(name, extra), PluginContext{hand_directory(name), {}});
  EXPECT_FALSE(problem) << problem->key << ": " << problem->message;
  return hand;
}

}  // namespace reachgrasp::testing
