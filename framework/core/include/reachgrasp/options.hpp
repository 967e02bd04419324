#pragma once
// Declaring plugin and section options (Boost.Program_options) with readable defaults.

#include <string>
#include <type_traits>

#include <boost/program_options/value_semantic.hpp>

#include "reachgrasp/format.hpp"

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

}  // namespace reachgrasp
