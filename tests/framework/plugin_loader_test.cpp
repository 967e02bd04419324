// Loading plugins, and the two-finger hand's kinematic model through its interface.
#include "reachgrasp/plugin_loader.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "reachgrasp/error.hpp"
#include "reachgrasp/hand.hpp"

namespace reachgrasp {
namespace {

TEST(PluginLoader, LoadsByKindAndNameAndRefusesUnknownNames) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const PluginPtr<Hand> hand = loader.load<Hand>("two_finger_opening");
  EXPECT_STREQ(hand->name(), "two_finger_opening");
  EXPECT_EQ(hand->descriptor().abi_version, kPluginAbiVersion);
  const std::vector<std::string> hands = loader.available("hand");
  EXPECT_TRUE(std::is_sorted(hands.begin(), hands.end()));
  EXPECT_NE(std::find(hands.begin(), hands.end(), "two_finger_opening"), hands.end());
  EXPECT_EQ(std::find(hands.begin(), hands.end(), "qhull"), hands.end());  // another kind's name
  try {
    loader.load<Hand>("qhull");  // a name of another kind
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("unknown hand plugin 'qhull'"), std::string::npos) << error.what();
  }
}

// Each object's deleter owns a handle on its library: the loader may go, and the handle
// goes with the object (observed through the deleter, not through the code still
// running, which RTLD_NODELETE keeps mapped anyway). A reset PluginPtr held its handle
// until the pointer itself was destroyed.
TEST(PluginLoader, EachObjectHoldsItsLibraryUntilItIsDeleted) {
  std::weak_ptr<const void> library;
  PluginPtr<Hand> hand, other;
  {
    const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
    hand = loader.load<Hand>("two_finger_opening");
    other = loader.load<Hand>("two_finger_opening");
    library = hand.get_deleter().library;
  }
  ASSERT_FALSE(library.expired()) << "released while its object lives";
  EXPECT_EQ(hand->finger_count(), 2u);
  hand.reset();
  EXPECT_TRUE(library.expired()) << "held after its object was deleted";
  EXPECT_EQ(other->finger_count(), 2u);  // another object keeps a handle of its own
}

TEST(TwoFingerOpeningHand, JacobianMatchesFiniteDifferences) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const PluginPtr<Hand> hand = loader.load<Hand>("two_finger_opening");
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector4d q(u(random), u(random), std::abs(u(random)), u(random));
    FingertipKinematics at;
    hand->forward_kinematics(q, at, true);
    ASSERT_EQ(at.position_jacobian.rows(), 6);
    ASSERT_EQ(at.position_jacobian.cols(), 4);
    for (int v = 0; v < 4; ++v) {
      const double h = 1e-6;
      Eigen::VectorXd plus = q, minus = q;
      plus[v] += h;
      minus[v] -= h;
      FingertipKinematics fp, fm;
      hand->forward_kinematics(plus, fp, false);
      hand->forward_kinematics(minus, fm, false);
      const Eigen::Matrix<double, 6, 1> numeric =
          Eigen::Map<const Eigen::Matrix<double, 6, 1>>((fp.positions - fm.positions).eval().data()) / (2 * h);
      EXPECT_LT((at.position_jacobian.col(v) - numeric).norm(), 1e-6) << "variable " << v;
    }
  }
}

TEST(TwoFingerOpeningHand, ClosedFormIsTheClosestConfigurationWithinTheOpening) {
  const PluginLoader loader({REACHGRASP_PLUGIN_DIR});
  const PluginPtr<Hand> hand = loader.load<Hand>("two_finger_opening");  // max_opening 6.1
  ContactTargets targets;
  targets.points.resize(3, 2);
  targets.normals.setZero(3, 2);
  targets.points << 1, 9, 2, 2, 0, 0;  // 8 apart
  const Eigen::VectorXd q = hand->closed_form_ik(targets);
  Eigen::VectorXd lower, upper;
  hand->variable_bounds(lower, upper);
  EXPECT_TRUE((q.array() >= lower.array()).all() && (q.array() <= upper.array()).all());
  FingertipKinematics tips;
  hand->forward_kinematics(q, tips, false);
  EXPECT_LT((tips.positions.col(0) - targets.points.col(0)).norm(), 1e-12);
  EXPECT_NEAR((tips.positions.col(1) - targets.points.col(1)).norm(), 8.0 - 6.1, 1e-12);
  // No configuration within the bounds does better: R >= distance - max_opening.
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> u(-10.0, 10.0), r(0.0, 6.1);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Vector4d other(u(random), u(random), r(random), u(random));
    hand->forward_kinematics(other, tips, false);
    EXPECT_GE((tips.positions - targets.points).colwise().norm().sum(), 8.0 - 6.1 - 1e-12);
  }
}

}  // namespace
}  // namespace reachgrasp
