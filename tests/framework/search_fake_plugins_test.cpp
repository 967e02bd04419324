// The search of DESIGN §1.6 with small plugins made here: no experiment file, no plugin
// library. What the walk asks of each plugin, and where it goes, checked against the
// test's own geometry of the paper's rectangle.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reachgrasp/contour.hpp"
#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/ik_solver.hpp"
#include "reachgrasp/planar_hull.hpp"
#include "reachgrasp/problem.hpp"
#include "reachgrasp/sampler.hpp"
#include "reachgrasp/search.hpp"

namespace reachgrasp {
namespace {

// The paper's rectangle, 12 x 6, 200 points: k = 0..66 on the bottom face (y = -3) and
// 100..166 on the top face (y = +3), x = -6 + 0.18 (k + 0.5) and 6 - 0.18 (k + 0.5 - 100).
PlanarProblem rectangle(double friction) {
  return PlanarProblem(resample_polygon({{-6, -3}, {6, -3}, {6, 3}, {-6, 3}}, 200, "rectangle 12 x 6"), friction, 20.0);
}

// Two fingertips free in the plane, each within a box: finger 0 at x in [2, 4] on the
// bottom face, finger 1 at x in [2, 4] on the top face. Its variables are the tips.
class BoxedTips final : public Hand {
 protected:
  std::size_t do_finger_count() const override { return 2; }
  std::vector<std::string> do_finger_names() const override { return {"bottom", "top"}; }
  std::size_t do_variable_count() const override { return 4; }
  void do_variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override {
    lower = Eigen::Vector4d(2, -3.5, 2, 2.5);
    upper = Eigen::Vector4d(4, -2.5, 4, 3.5);
  }
  std::vector<Eigen::VectorXd> do_starting_postures(const ContactTargets&) const override {
    return {Eigen::Vector4d(3, -3, 3, 3)};
  }
  void do_forward_kinematics(const Eigen::VectorXd& q, FingertipKinematics& out, bool with_jacobian) const override {
    out.positions.resize(3, 2);
    out.positions << q[0], q[2], q[1], q[3], 0, 0;
    if (!with_jacobian) return;
    out.position_jacobian.setZero(6, 4);
    out.position_jacobian(0, 0) = out.position_jacobian(1, 1) = out.position_jacobian(3, 2) =
        out.position_jacobian(4, 3) = 1;
  }
  HandConfiguration do_describe(const Eigen::VectorXd& q) const override {
    HandConfiguration hand;
    hand.joint_names = {"bottom_x", "bottom_y", "top_x", "top_y"};
    hand.joints.assign(q.data(), q.data() + q.size());
    hand.fingertips = {Eigen::Vector3d(q[0], q[1], 0), Eigen::Vector3d(q[2], q[3], 0)};
    return hand;
  }
};

// Puts each tip on its target as nearly as its box allows (the exact answer for BoxedTips).
class ClampingIk final : public IkSolver {
 public:
  mutable std::size_t calls = 0;

 protected:
  IkResult do_solve(const Hand& hand, const IkRequest& request) const override {
    ++calls;
    Eigen::VectorXd lower, upper;
    hand.variable_bounds(lower, upper);
    Eigen::VectorXd q(4);
    q << request.targets.points(0, 0), request.targets.points(1, 0), request.targets.points(0, 1),
        request.targets.points(1, 1);
    IkResult result;
    result.status = IkStatus::approximate;  // the framework grades it
    result.variables = q.cwiseMax(lower).cwiseMin(upper);
    result.iterations = 1;
    return result;
  }
};

// The exact planar hull's verdict; records whether the contacts it is given are those
// whose primitive wrenches it is given, and can refuse every grasp.
class RecordingFcTest final : public ForceClosureTest {
 public:
  RecordingFcTest(const PlanarProblem& problem, bool refuse_all) : problem_(problem), refuse_all_(refuse_all) {}
  mutable std::size_t calls = 0, contacts_matching = 0;

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const GraspContacts* contacts) const override {
    ++calls;
    bool matching = contacts != nullptr && std::abs(contacts->friction - problem_.friction().mu) == 0.0;
    for (Eigen::Index i = 0; matching && i < contacts->points.cols(); ++i) {
      const Object& object = problem_.object();
      const auto k = static_cast<std::size_t>(
          std::find(object.points().begin(), object.points().end(), Eigen::Vector2d(contacts->points.col(i).head<2>())) -
          object.points().begin());
      matching = k < object.size() && contacts->normals.col(i).head<2>() == object.normal(k) &&
                 wrenches.middleCols(2 * i, 2) == problem_.wrenches().primitive_wrenches(k);
    }
    contacts_matching += matching;
    if (refuse_all_) return {FcStatus::not_force_closure, -1.0, "refuses every grasp"};
    const GraspQuality quality = hull_quality(PlanarHull(wrenches));
    return {quality.status, quality.epsilon, quality.message};
  }

 private:
  const PlanarProblem& problem_;
  bool refuse_all_;
};

// The first grasps of each box in order, and a count of the boxes it was given.
class FirstGrasps final : public BoxSampler {
 public:
  mutable std::size_t boxes = 0;

 protected:
  void do_sample(const RegionSet& box, RandomEngine&, std::vector<Grasp>& out) const override {
    ++boxes;
    for (std::size_t s = 0; s < samples() && s < box.region(0).size(); ++s)
      out.push_back(Grasp{box.region(0).at(s), box.region(1).at(0)});
  }
};

TEST(SearchWithFakePlugins, WalksAlongTheFacesFromAGivenStartToTheGraspTheHandReaches) {
  const PlanarProblem problem = rectangle(0.5);
  const BoxedTips hand;
  const RecordingFcTest fc_test(problem, false);
  const FirstGrasps sampler;
  const ClampingIk ik;
  SearchOptions options;
  options.start = Grasp{11, 155};  // bottom and top faces at x = -3.93 and -3.99, FC
  const SearchResult r = search_reachable_grasp(problem, hand, fc_test, sampler, ik, options);

  ASSERT_EQ(r.status, SearchStatus::found) << r.message;
  // Where the grasp lies, from the rectangle's own points: each finger on its face,
  // inside its box.
  const Eigen::Vector2d bottom = problem.object().point(r.grasp[0]), top = problem.object().point(r.grasp[1]);
  EXPECT_NEAR(bottom.y(), -3.0, 1e-12);
  EXPECT_NEAR(top.y(), 3.0, 1e-12);
  for (const double x : {bottom.x(), top.x()}) {
    EXPECT_GE(x, 2.0);
    EXPECT_LE(x, 4.0);
  }
  EXPECT_LE(r.ik.cost, options.reach.reach_tolerance);
  // It walked: the start is out of reach, so ICRS were computed and their boxes sampled.
  EXPECT_GT(r.icrs.size(), 1u) << r.grasp.to_string();
  EXPECT_EQ(sampler.boxes, r.icrs.size());
  EXPECT_EQ(ik.calls, r.evaluations);
  // The FC test decided the start, and saw its contacts beside its wrenches.
  EXPECT_GE(fc_test.calls, 1u);
  EXPECT_EQ(fc_test.contacts_matching, fc_test.calls);
}

TEST(SearchWithFakePlugins, TheSelectedFcTestDecidesTheStarts) {
  const PlanarProblem problem = rectangle(0.5);
  const BoxedTips hand;
  const RecordingFcTest fc_test(problem, true);
  const FirstGrasps sampler;
  const ClampingIk ik;
  SearchOptions options;
  options.start_candidates = 5;
  const SearchResult r = search_reachable_grasp(problem, hand, fc_test, sampler, ik, options);
  EXPECT_EQ(r.status, SearchStatus::no_start) << r.message;
  EXPECT_TRUE(r.starts.empty());
  EXPECT_GE(fc_test.calls, 5u);  // each candidate the framework's hull found FC, refused
  EXPECT_EQ(fc_test.contacts_matching, fc_test.calls);
  EXPECT_EQ(ik.calls, 0u);
}

}  // namespace
}  // namespace reachgrasp
