// libFuzzer target: `reachgrasp check EXPERIMENT --contacts LINE1 --set LINE2 --set ...`
// on a fixed valid experiment (experiments/paper/ex1a_rectangle_open6.1.ini).
//
// Input: the first line is the --contacts text, every further line one --set override
// ("section.key=value"). parse_contacts is also checked on its own, against an
// independent reading of the text; then the experiment is loaded with the overrides and,
// when it loads and the contacts fit it, the grasp is evaluated and reported as `check`
// does. InputError is the expected answer to bad input; anything else is a finding.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_common.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/grasp.hpp"
#include "reachgrasp/plugin_loader.hpp"
#include "reachgrasp/result.hpp"

namespace {

// The contacts "i,j,..." as the documentation defines them: comma-separated
// non-negative decimal integers, blanks around each allowed, at most kMaxFingers. An
// index of 2^32 or more can index no object (a Grasp holds 32-bit indices) and must be
// refused like any other bad value. Nothing when the text is not such a list (a trailing
// ',' makes an empty last item: refused).
std::optional<std::vector<std::uint64_t>> read_contacts(std::string_view text, bool& huge) {
  std::vector<std::uint64_t> values;
  std::size_t begin = 0;
  bool valid = true;
  while (true) {
    const auto comma = text.find(',', begin);
    const std::string_view item = reachgrasp_fuzz::trim(
        text.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
    std::uint64_t value = 0;
    valid = valid && !item.empty();
    for (char c : item) {
      valid = valid && c >= '0' && c <= '9';
      if (!valid) break;
      value = std::min<std::uint64_t>(value * 10 + static_cast<std::uint64_t>(c - '0'), std::uint64_t{1} << 40);
    }
    huge = huge || value > std::numeric_limits<std::uint32_t>::max();
    values.push_back(value);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (!valid || huge) return std::nullopt;
  return values;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  reachgrasp_fuzz::keep_plugins_loaded(REACHGRASP_PLUGIN_OUTPUT_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reachgrasp_fuzz;
  if (size > kMaxInput) return -1;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string_view> lines = split_lines(bytes);
  const std::string contacts(lines.empty() ? std::string_view() : lines.front());
  std::vector<std::string> overrides;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (skip_entry(lines[i])) return -1;
    overrides.emplace_back(lines[i]);
  }
  bool huge = false;
  const auto expected = read_contacts(contacts, huge);

  // parse_contacts alone: the same list as the independent reading, or InputError.
  const std::string where = "--contacts " + contacts;
  std::optional<reachgrasp::Grasp> grasp;
  try {
    grasp = reachgrasp::parse_contacts(contacts, where);
  } catch (const reachgrasp::InputError&) {
  }
  if (grasp) {
    if (!expected || expected->size() != grasp->size() || grasp->size() > reachgrasp::kMaxFingers) __builtin_trap();
    for (std::size_t i = 0; i < grasp->size(); ++i)
      if ((*grasp)[i] != (*expected)[i]) __builtin_trap();
  } else if (expected && expected->size() <= reachgrasp::kMaxFingers) {
    __builtin_trap();  // a valid list refused
  }
  if (grasp) {
    // check_contacts on the paper's two-finger, 200-point object.
    bool fits = grasp->size() == 2;
    for (std::size_t i = 0; i < grasp->size(); ++i) fits = fits && (*grasp)[i] < 200;
    try {
      reachgrasp::check_contacts(*grasp, 2, 200, where);
      if (!fits) __builtin_trap();
    } catch (const reachgrasp::InputError&) {
      if (fits) __builtin_trap();
    }
  }

  static const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_OUTPUT_DIR});
  try {
    const reachgrasp::Experiment experiment = reachgrasp::load_experiment(REACHGRASP_FUZZ_EXPERIMENT, overrides, loader);
    if (!grasp) return 0;
    reachgrasp::check_contacts(*grasp, experiment.hand->finger_count(), experiment.problem->size(), where);
    const std::string json = reachgrasp::check_json(experiment, reachgrasp::check_grasp(experiment, *grasp));
    if (json.empty()) __builtin_trap();
  } catch (const reachgrasp::InputError&) {
  }
  return 0;
}
