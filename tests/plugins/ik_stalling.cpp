// A test IK solver that never converges: `mode = nan` returns a non-finite
// configuration, `mode = throw` throws, `mode = stay` returns the hand's first starting
// posture unchanged. The framework must turn each into a status, never a crash or hang.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/program_options/options_description.hpp>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class StallingIk final : public reachgrasp::IkSolver {
 public:
  void declare_options(boost::program_options::options_description& options) override {
    options.add_options()("mode", reachgrasp::option(&mode_), "nan | throw | stay");
  }
  std::optional<reachgrasp::OptionProblem> validate() const override {
    if (mode_ != "nan" && mode_ != "throw" && mode_ != "stay")
      return reachgrasp::OptionProblem{"mode", "expected nan, throw or stay"};
    return std::nullopt;
  }

 protected:
  reachgrasp::IkResult do_solve(const reachgrasp::Hand& hand, const reachgrasp::IkRequest& request) const override {
    if (mode_ == "throw") throw std::runtime_error("the solver diverged");
    reachgrasp::IkResult result;
    result.status = reachgrasp::IkStatus::approximate;
    result.iterations = 100;
    result.variables = hand.starting_postures(request.targets).front();
    if (mode_ == "nan") result.variables.setConstant(std::numeric_limits<double>::quiet_NaN());
    return result;
  }

 private:
  std::string mode_ = "nan";
};

}  // namespace

REACHGRASP_PLUGIN(ik, stalling, "test solver that never converges (nan | throw | stay)", StallingIk)
