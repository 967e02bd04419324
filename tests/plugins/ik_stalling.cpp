// A test IK solver that never converges: `mode = nan` returns a non-finite
// configuration, `mode = throw` throws, `mode = stay` returns the hand's first starting
// posture unchanged. The framework must turn each into a status, never a crash or hang.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class StallingIk final : public reachgrasp::IkSolver {
 public:
  StallingIk() {
    options_.add<std::string>("mode", &mode_, "nan | throw | stay", [](const std::string& mode) -> std::optional<std::string> {
      if (mode == "nan" || mode == "throw" || mode == "stay") return std::nullopt;
      return "expected nan, throw or stay";
    });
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
