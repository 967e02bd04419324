// libFuzzer target: an experiment file, as `reachgrasp run FILE` reads it.
//
// The input bytes are the experiment file; load_experiment parses it, loads the plugins
// it names from the build tree, validates every value and builds the object. InputError
// is the expected answer to bad input; anything else is a finding (fuzz_common.hpp).
// Two data files, polygon.txt ("x y") and points.txt ("x y nx ny"), lie beside the
// experiment for `[object] file` (seeds: fuzz/corpus/experiment/).

#include <string_view>

#include "fuzz_common.hpp"
#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/plugin_loader.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  reachgrasp_fuzz::keep_plugins_loaded(REACHGRASP_PLUGIN_OUTPUT_DIR);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace reachgrasp_fuzz;
  if (size > kMaxInput) return -1;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (std::string_view line : split_lines(bytes))
    if (skip_entry(line)) return -1;

  static const reachgrasp::PluginLoader loader({REACHGRASP_PLUGIN_OUTPUT_DIR});
  // Data files an experiment can name with `[object] file` (relative to the experiment).
  static const bool data_files = [] {
    write_file("polygon.txt", "# an L\n0 0\n2 0\n2 1\n1 1\n1 2\n0 2\n");
    write_file("points.txt", "2 0 -1 0\n1 1.7320508 -0.5 -0.8660254\n-1 1.7320508 0.5 -0.8660254\n"
                             "-2 0 1 0\n-1 -1.7320508 0.5 0.8660254\n1 -1.7320508 -0.5 0.8660254\n");
    return true;
  }();
  (void)data_files;
  const auto file = write_file("experiment.ini", bytes);
  try {
    const reachgrasp::Experiment experiment = reachgrasp::load_experiment(file, {}, loader);
    // A loaded experiment is complete: an object of >= 3 points, every plugin.
    if (!experiment.problem || experiment.problem->size() < 3 || !experiment.hand || !experiment.fc_test ||
        !experiment.sampler || !experiment.ik)
      __builtin_trap();
  } catch (const reachgrasp::InputError&) {
  }
  return 0;
}
