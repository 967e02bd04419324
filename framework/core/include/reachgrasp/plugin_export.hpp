#pragma once
// The one macro a plugin library uses to export itself (include it in ONE .cpp file).
//
//   REACHGRASP_PLUGIN(hand, my_hand, "A hand that ...", MyHand)
//
// exports the plain-data descriptor `reachgrasp_plugin_descriptor` and the factory
// alias `reachgrasp_create_plugin` (Boost.DLL), which makes a new MyHand. MyHand must
// derive from the interface of its kind: Hand, ForceClosureTest, BoxSampler, IkSolver.

#include <memory>

#include <boost/config.hpp>
#include <boost/dll/alias.hpp>

#include "reachgrasp/plugin.hpp"

#define REACHGRASP_PLUGIN(kind, plugin_name, summary, Class)                                     \
  extern "C" BOOST_SYMBOL_EXPORT const ::reachgrasp::PluginDescriptor                          \
      reachgrasp_plugin_descriptor{::reachgrasp::kPluginAbiVersion, #kind, #plugin_name, summary}; \
  namespace reachgrasp_plugin_factory {                                                        \
  inline std::unique_ptr<::reachgrasp::Plugin> create() { return std::make_unique<Class>(); }   \
  }                                                                                            \
  BOOST_DLL_ALIAS(reachgrasp_plugin_factory::create, reachgrasp_create_plugin)
