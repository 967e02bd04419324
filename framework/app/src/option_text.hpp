#pragma once
// An option's value as an experiment file writes it (internal to the application library).

#include <string>

#include <boost/any.hpp>

#include "reachgrasp/format.hpp"

namespace reachgrasp {

// The value of a section's or plugin's option (Boost.Program_options) as text: numbers
// by format_number, booleans as true / false. The effective configuration records this
// text, and `reachgrasp plugins` shows the defaults in it.
inline std::string any_to_string(const boost::any& value) {
  if (const auto* v = boost::any_cast<double>(&value)) return format_number(*v);
  if (const auto* v = boost::any_cast<int>(&value)) return std::to_string(*v);
  if (const auto* v = boost::any_cast<long>(&value)) return std::to_string(*v);
  if (const auto* v = boost::any_cast<unsigned>(&value)) return std::to_string(*v);
  if (const auto* v = boost::any_cast<unsigned long>(&value)) return std::to_string(*v);
  if (const auto* v = boost::any_cast<unsigned long long>(&value)) return std::to_string(*v);
  if (const auto* v = boost::any_cast<bool>(&value)) return *v ? "true" : "false";
  if (const auto* v = boost::any_cast<std::string>(&value)) return *v;
  return "?";
}

}  // namespace reachgrasp
