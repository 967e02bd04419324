#include "reachgrasp/validator.hpp"

#include <exception>
#include <string>

namespace reachgrasp {

Validator::~Validator() = default;

const char* to_string(HoldReport::Status status) {
  switch (status) {
    case HoldReport::Status::held: return "held";
    case HoldReport::Status::dropped: return "dropped";
    case HoldReport::Status::failed: return "failed";
  }
  return "unknown";
}

HoldReport Validator::judge(const HoldCase& grasp) const {
  HoldReport report;
  if (!grasp.hand || !grasp.mesh || grasp.tree.links.empty()) {
    report.message = "no hand articulation or object mesh to simulate";
    return report;
  }
  const auto variables = static_cast<Eigen::Index>(grasp.hand->variable_count());
  if (grasp.grasp.size() != variables || grasp.targets.size() != variables || grasp.pregrasp.size() != variables) {
    report.message = "the grasp, squeeze or pregrasp is not a configuration of the hand's " +
                     std::to_string(variables) + " variables";
    return report;
  }
  try {
    report = do_judge(grasp);
  } catch (const std::exception& error) {
    report = {};
    report.message = std::string("validator '") + name() + "': " + error.what();
    return report;
  }
  if (report.status != HoldReport::Status::failed) {
    bool all = !report.directions.empty();
    for (const HoldDirection& d : report.directions) all = all && d.held;
    report.status = all ? HoldReport::Status::held : HoldReport::Status::dropped;
  }
  return report;
}

}  // namespace reachgrasp
