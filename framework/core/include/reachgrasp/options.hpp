#pragma once
// Declaring plugin and section options (Boost.Program_options) with readable defaults,
// and the OptionTable of plugin.hpp with the usual conditions on values.

#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include <boost/program_options/options_description.hpp>
#include <boost/program_options/value_semantic.hpp>

#include "reachgrasp/format.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

// An option bound to `field` whose default is the field's current value, shown as it
// would be written in an experiment file:
//   options.add_options()("max_opening", option(&max_opening_), "L, ... (object units, > 0)");
template <class T>
boost::program_options::typed_value<T>* option(T* field) {
  auto* value = boost::program_options::value(field);
  if constexpr (std::is_same_v<T, double>) return value->default_value(*field, format_number(*field));
  else if constexpr (std::is_same_v<T, bool>) return value->default_value(*field, *field ? "true" : "false");
  else if constexpr (std::is_same_v<T, std::string>) return value->default_value(*field, *field);
  else return value->default_value(*field);
}

template <class T>
OptionTable& OptionTable::add(const char* key, T* field, std::string description, Accepts<T> accepts) {
  entries_.push_back(
      {[key, field, description = std::move(description)](boost::program_options::options_description& options) {
         options.add_options()(key, option(field), description.c_str());
       },
       [key, field, accepts = std::move(accepts)]() -> std::optional<OptionProblem> {
         if (!accepts) return std::nullopt;
         if (std::optional<std::string> why = accepts(*field)) return OptionProblem{key, std::move(*why)};
         return std::nullopt;
       }});
  return *this;
}

// Conditions for OptionTable::add, each with the message a refused value gets.
// A finite number >= low.
inline OptionTable::Accepts<double> at_least(double low) {
  return [low](double v) -> std::optional<std::string> {
    if (std::isfinite(v) && v >= low) return std::nullopt;
    return "expected a finite number >= " + format_number(low);
  };
}
// A finite number > low.
inline OptionTable::Accepts<double> above(double low) {
  return [low](double v) -> std::optional<std::string> {
    if (std::isfinite(v) && v > low) return std::nullopt;
    return "expected a finite number > " + format_number(low);
  };
}
// A number strictly between low and high.
inline OptionTable::Accepts<double> between(double low, double high) {
  return [low, high](double v) -> std::optional<std::string> {
    if (v > low && v < high) return std::nullopt;
    return "expected a number in (" + format_number(low) + ", " + format_number(high) + ")";
  };
}

}  // namespace reachgrasp
