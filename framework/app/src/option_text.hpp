#pragma once
// An option's value as an experiment file writes it (internal to the application library).

#include <string>
#include <utility>

#include <boost/any.hpp>

#include "reachgrasp/experiment.hpp"
#include "reachgrasp/format.hpp"

namespace reachgrasp {

// The value of a section's or plugin's option (Boost.Program_options) as text, with the
// type it was declared with: numbers by format_number, booleans as true / false. The
// effective configuration records both, and `reachgrasp plugins` shows the defaults so.
inline std::pair<std::string, ConfigEntry::Type> any_to_text(const boost::any& value) {
  using Type = ConfigEntry::Type;
  if (const auto* v = boost::any_cast<double>(&value)) return {format_number(*v), Type::real};
  if (const auto* v = boost::any_cast<int>(&value)) return {std::to_string(*v), Type::integer};
  if (const auto* v = boost::any_cast<long>(&value)) return {std::to_string(*v), Type::integer};
  if (const auto* v = boost::any_cast<unsigned>(&value)) return {std::to_string(*v), Type::integer};
  if (const auto* v = boost::any_cast<unsigned long>(&value)) return {std::to_string(*v), Type::integer};
  if (const auto* v = boost::any_cast<unsigned long long>(&value)) return {std::to_string(*v), Type::integer};
  if (const auto* v = boost::any_cast<bool>(&value)) return {*v ? "true" : "false", Type::boolean};
  if (const auto* v = boost::any_cast<std::string>(&value)) return {*v, Type::text};
  return {"?", Type::text};
}

}  // namespace reachgrasp
