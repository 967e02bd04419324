#include "reachgrasp/problem.hpp"

#include "reachgrasp/planar_hull.hpp"

namespace reachgrasp {

GraspProblem::~GraspProblem() = default;

GraspContacts GraspProblem::grasp_contacts(const Grasp& grasp) const {
  GraspContacts out;
  surface().gather(grasp, out.points, out.normals);
  out.friction = friction().mu;
  out.torque_scale = torque_scale();
  return out;
}

FcResult GraspProblem::evaluate(const ForceClosureTest& test, const Grasp& grasp) const {
  Eigen::MatrixXd wrenches;
  grasp_wrenches(grasp, wrenches);
  const GraspContacts contacts = grasp_contacts(grasp);
  return test.evaluate(wrenches, wrenches_per_contact(), &contacts);
}

void PlanarProblem::grasp_wrenches(const Grasp& grasp, Eigen::MatrixXd& out) const {
  out = wrenches_.grasp_wrenches(grasp);
}

GraspQuality PlanarProblem::quality(const Grasp& grasp) const { return evaluate_grasp_quality(wrenches_, grasp); }

IndependentContactRegions PlanarProblem::regions(const Grasp& seed, double quality_ratio) const {
  return compute_independent_contact_regions(wrenches_, seed, quality_ratio);
}

}  // namespace reachgrasp
