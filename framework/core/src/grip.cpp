#include "reachgrasp/grip.hpp"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glpk.h>

namespace reachgrasp {
namespace {

struct ProblemDeleter {
  void operator()(glp_prob* problem) const { glp_delete_prob(problem); }
};

}  // namespace

GripForces least_grip(const ContactSurface& surface, const Grasp& grasp, const FrictionModel& friction,
                      const TaskWrench& task, double min_normal) {
  if (surface.is_contour()) throw std::invalid_argument("least_grip: a contour's grasps are planar");
  const auto n = static_cast<Eigen::Index>(grasp.size());
  const auto m = static_cast<Eigen::Index>(friction.wrenches_per_contact(surface));
  Eigen::MatrixXd wrenches(6, m * n), one;
  Eigen::VectorXd normal_part(m * n);  // each primitive wrench's force along its contact's normal
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = grasp[static_cast<std::size_t>(i)];
    if (k >= surface.size())
      throw std::invalid_argument("least_grip: contact " + std::to_string(k) + " is not one of the surface's " +
                                  std::to_string(surface.size()));
    primitive_wrenches(surface, k, friction, 1.0, one);
    wrenches.middleCols(m * i, m) = one;
    normal_part.segment(m * i, m) = one.topRows<3>().transpose() * surface.normal(k);
  }
  // min Σ normal_part λ  subject to  W λ = −task, λ >= 0.
  std::unique_ptr<glp_prob, ProblemDeleter> lp(glp_create_prob());
  glp_set_obj_dir(lp.get(), GLP_MIN);
  // Rows 1..6 the balance, 7.. each contact's normal force (with min_normal > 0).
  const int pressed = min_normal > 0.0 ? static_cast<int>(n) : 0;
  glp_add_rows(lp.get(), 6 + pressed);
  for (int r = 1; r <= 6; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, -task[r - 1], -task[r - 1]);
  for (int r = 7; r <= 6 + pressed; ++r) glp_set_row_bnds(lp.get(), r, GLP_LO, min_normal, 0.0);
  const auto columns = static_cast<int>(wrenches.cols());
  glp_add_cols(lp.get(), columns);
  std::vector<int> rows = {0}, cols = {0};
  std::vector<double> values = {0.0};
  for (int c = 1; c <= columns; ++c) {
    glp_set_col_bnds(lp.get(), c, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), c, normal_part[c - 1]);
    for (int r = 1; r <= 6; ++r)
      if (const double value = wrenches(r - 1, c - 1); value != 0.0) {
        rows.push_back(r);
        cols.push_back(c);
        values.push_back(value);
      }
    if (pressed) {
      rows.push_back(7 + (c - 1) / static_cast<int>(m));
      cols.push_back(c);
      values.push_back(normal_part[c - 1]);
    }
  }
  glp_load_matrix(lp.get(), static_cast<int>(values.size()) - 1, rows.data(), cols.data(), values.data());
  glp_smcp parameters;
  glp_init_smcp(&parameters);
  parameters.msg_lev = GLP_MSG_OFF;
  // No presolve: with it, GLPK 5.0 returned a non-optimal vertex as optimal on the opposed
  // pair of tests/framework/grip_test.cpp (μ 0.5, 8 edges: a grip √2 too high).
  GripForces out;
  out.forces = Eigen::Matrix3Xd::Zero(3, n);
  out.torsion = Eigen::VectorXd::Zero(n);
  if (glp_simplex(lp.get(), &parameters) != 0 || glp_get_status(lp.get()) != GLP_OPT) return out;
  out.feasible = true;
  out.grip = glp_get_obj_val(lp.get());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const double lambda = glp_get_col_prim(lp.get(), static_cast<int>(m * i + j + 1));
      out.forces.col(i) += lambda * wrenches.col(m * i + j).head<3>();
      if (friction.soft() && j >= static_cast<Eigen::Index>(friction.edges))
        out.torsion[i] += (j == static_cast<Eigen::Index>(friction.edges) ? 1.0 : -1.0) * friction.torsion * lambda;
    }
  return out;
}

std::vector<DirectedGrip> weight_grips(const ContactSurface& surface, const Grasp& grasp,
                                       const FrictionModel& friction, double weight) {
  std::vector<DirectedGrip> out;
  for (int axis = 0; axis < 3; ++axis)
    for (const double sign : {1.0, -1.0}) {
      TaskWrench load = TaskWrench::Zero();
      load[axis] = sign * weight;
      out.push_back({load, least_grip(surface, grasp, friction, load)});
    }
  return out;
}

}  // namespace reachgrasp
