#pragma once
// The force-closure test plugin interface (DESIGN §1.3).

#include <cstddef>
#include <string>

#include <Eigen/Core>

#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/plugin.hpp"

namespace reachgrasp {

struct FcResult {
  FcStatus status = FcStatus::degenerate;
  // The test's own margin: > 0 when FC. The hull test reports ε, the LP its d*.
  double margin = 0.0;
  std::string message;  // why, when degenerate or when the test failed
};

// Decides whether the origin is strictly inside the convex hull of a set of primitive
// wrenches. Implementations are thread-safe for const calls.
class ForceClosureTest : public Plugin {
 public:
  static constexpr const char* kKind = "fc_test";
  ~ForceClosureTest() override;

  // Whether the test can decide grasps of `finger_count` contacts with `wrenches_per_contact`
  // primitive wrenches each in a wrench space of `dimension`. Default: any.
  virtual Capability supports(std::size_t finger_count, std::size_t wrenches_per_contact,
                              std::size_t dimension) const;

  // wrenches: dimension x (n m), one primitive wrench per column, grouped by contact, m =
  // wrenches_per_contact. contacts: the n contacts that give them (the framework always
  // passes them), or null for a bare wrench set. Never throws: a set the test does not
  // support (supports()), contacts that do not match the wrenches (count, finiteness),
  // and anything the plugin throws, become a degenerate result with the reason;
  // do_evaluate sees only what the test supports.
  FcResult evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t wrenches_per_contact,
                    const GraspContacts* contacts = nullptr) const;

 protected:
  // A test that needs the contacts returns a degenerate result when they are null.
  virtual FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t wrenches_per_contact,
                               const GraspContacts* contacts) const = 0;
};

}  // namespace reachgrasp
