// reachgrasp._reachgrasp, the extension that the Python package reachgrasp
// (reachgrasp/__init__.py) wraps: experiments loaded, run and checked by the application
// library exactly as the command does, their documents returned as the JSON text the
// command writes (result.json, the check report), so that Python's fields are those of
// the files.
//
// Loading, searching and checking run on a thread of their own with the GIL released;
// the calling thread polls Python's signal handlers meanwhile, so Ctrl-C stops them.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "reachgrasp/error.hpp"
#include "reachgrasp/experiment.hpp"
#include "reachgrasp/hold.hpp"
#include "reachgrasp/plugin_catalog.hpp"
#include "reachgrasp/result.hpp"

namespace py = pybind11;

namespace reachgrasp {
namespace {

// How often a thread waiting for work looks at Python's signals: the delay of Ctrl-C.
constexpr std::chrono::milliseconds kSignalPoll(20);

// Runs `work` on a thread of its own with the GIL released, while the calling thread
// runs Python's signal handlers every kSignalPoll. When a handler raises (Ctrl-C:
// KeyboardInterrupt), sets `interrupt`, which the work watches (a search ends as
// interrupted, loading throws Interrupted), waits for the work to end and raises the
// handler's exception instead of returning. The work's own exceptions propagate.
template <class Work>
auto interruptible(std::atomic<bool>& interrupt, Work work) -> decltype(work()) {
  std::future<decltype(work())> done;
  bool raised = false;
  {
    py::gil_scoped_release release;
    done = std::async(std::launch::async, std::move(work));
    while (!raised && done.wait_for(kSignalPoll) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      raised = PyErr_CheckSignals() != 0;
    }
    if (raised) {
      interrupt.store(true);
      done.wait();
      // The flag stops only the work in progress: later calls start afresh.
      interrupt.store(false);
    }
  }
  if (raised) throw py::error_already_set();  // the exception PyErr_CheckSignals left set
  return done.get();
}

double seconds_since(std::chrono::steady_clock::time_point begin) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
}

std::vector<std::filesystem::path> search_path(const std::vector<std::string>& plugin_path) {
  return PluginLoader::embedded_search_path({plugin_path.begin(), plugin_path.end()});
}

// An experiment loaded for Python, with the interrupt flag its search and checks watch
// (on the heap: the Experiment holds its address) and its loading time, result.json's
// timing.setup. Searches and checks may run from several Python threads at once (the
// Experiment is read-only); Ctrl-C in one stops those in progress.
class LoadedExperiment {
 public:
  LoadedExperiment(const std::string& file, const std::vector<std::string>& overrides,
                   const std::vector<std::string>& plugin_path)
      : interrupt_(std::make_unique<std::atomic<bool>>(false)) {
    experiment_ = interruptible(*interrupt_, [&] {
      const auto begin = std::chrono::steady_clock::now();
      const PluginLoader loader(search_path(plugin_path));
      Experiment experiment =
          load_experiment(file, overrides, loader, StopToken(interrupt_.get(), StopToken::Clock::time_point::max()));
      setup_seconds_ = seconds_since(begin);
      return std::make_unique<Experiment>(std::move(experiment));
    });
  }

  // The result.json of a search (with the [validate] plugin's judgement of a found grasp),
  // its timing.total the loading's and the search's.
  std::string run() {
    return interruptible(*interrupt_, [this] {
      const auto begin = std::chrono::steady_clock::now();
      const SearchResult result = run_search(*experiment_);
      const std::optional<HoldReport> validation = validate_found(*experiment_, result);
      return result_json(*experiment_, result,
                         {{"setup", setup_seconds_}, {"total", setup_seconds_ + seconds_since(begin)}},
                         validation ? &*validation : nullptr);
    });
  }

  // What `reachgrasp check --contacts CONTACTS` prints.
  std::string check(const std::string& contacts) {
    return interruptible(*interrupt_, [&] { return check_contacts_json(*experiment_, contacts); });
  }

  std::string file() const { return experiment_->file.string(); }
  std::string config() const { return effective_configuration_json(*experiment_); }

 private:
  std::unique_ptr<std::atomic<bool>> interrupt_;
  std::unique_ptr<Experiment> experiment_;
  double setup_seconds_ = 0.0;
};

// What `reachgrasp plugins` lists, as dictionaries; a library that is refused is an
// error, as the command's exit status 2 is.
py::list plugins(const std::vector<std::string>& plugin_path) {
  const PluginLoader loader(search_path(plugin_path));
  std::vector<std::string> refused;
  const std::vector<PluginDescription> described = describe_plugins(loader, &refused);
  if (!refused.empty()) {
    std::string message;
    for (const std::string& why : refused) message += (message.empty() ? "" : "\n") + why;
    throw InputError(message);
  }
  const py::object loads = py::module_::import("json").attr("loads");
  py::list list;
  for (const PluginDescription& plugin : described) {
    py::list options;
    for (const PluginOption& option : plugin.options) {
      py::dict entry;
      entry["key"] = option.key;
      // Typed as the effective configuration's values are (result.json's config).
      entry["default"] = option.default_value ? loads(config_value_json(*option.default_value, option.type))
                                              : py::object(py::none());
      entry["description"] = option.description;
      options.append(std::move(entry));
    }
    py::dict entry;
    entry["kind"] = plugin.info.kind;
    entry["name"] = plugin.info.name;
    entry["description"] = plugin.info.summary;
    entry["library"] = plugin.info.file.string();
    entry["capabilities"] = plugin.capabilities;
    entry["options"] = std::move(options);
    list.append(std::move(entry));
  }
  return list;
}

}  // namespace
}  // namespace reachgrasp

PYBIND11_MODULE(_reachgrasp, module) {
  using namespace reachgrasp;
  module.doc() = "reachgrasp's application library: experiments as the reachgrasp command loads, runs and checks them";
  module.attr("__version__") = REACHGRASP_VERSION_STRING;
  // Bad input or configuration (the command's exit status 2), with the command's message.
  py::register_exception<InputError>(module, "Error", PyExc_ValueError);

  py::class_<LoadedExperiment>(module, "LoadedExperiment")
      .def(py::init<const std::string&, const std::vector<std::string>&, const std::vector<std::string>&>(),
           py::arg("file"), py::arg("overrides"), py::arg("plugin_path"),
           "Reads and validates an experiment file with --set overrides ('section.key=value'), loads its plugins "
           "and builds its object.")
      .def("run", &LoadedExperiment::run, "Searches; returns the result.json document.")
      .def("check", &LoadedExperiment::check, py::arg("contacts"),
           "Evaluates one grasp ('i,j,...', finger order); returns the document `reachgrasp check` prints.")
      .def_property_readonly("file", &LoadedExperiment::file)
      .def_property_readonly("config", &LoadedExperiment::config, "The effective configuration (JSON).");
  module.def("plugins", &plugins, py::arg("plugin_path"), "What `reachgrasp plugins` lists.");
}
