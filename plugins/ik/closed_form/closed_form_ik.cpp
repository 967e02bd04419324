// Inverse kinematics by the hand's own closed form (Hand::closed_form_ik).
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

class ClosedFormIk final : public reachgrasp::IkSolver {
 public:
  std::string capabilities() const override { return "hands with a closed-form inverse kinematics"; }
  reachgrasp::Capability supports(const reachgrasp::Hand& hand) const override {
    if (hand.has_closed_form()) return reachgrasp::Capability::yes();
    return reachgrasp::Capability::no(std::string("hand '") + hand.name() +
                                      "' has no closed-form inverse kinematics; choose a generic [ik] plugin");
  }

 protected:
  reachgrasp::IkResult do_solve(const reachgrasp::Hand& hand, const reachgrasp::IkRequest& request) const override {
    reachgrasp::IkResult result;
    result.variables = hand.closed_form_ik(request.targets);
    result.status = reachgrasp::IkStatus::solved;  // the framework re-grades it from FK
    return result;
  }
};

}  // namespace

REACHGRASP_PLUGIN(ik, closed_form, "the hand's closed-form inverse kinematics (hands that have one)", ClosedFormIk)
