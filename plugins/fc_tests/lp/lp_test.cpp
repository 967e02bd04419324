// Force closure by linear programming (DESIGN §1.3), with GLPK:
//
//   maximise d  over (λ, d)   s.t.   W λ = 0,   Σ λ_k = 1,   λ_k >= d.
//
// The origin is strictly inside the convex hull of the columns of W iff d* > 0 and the
// wrenches span the wrench space (rank W = dimension): FC iff d* > tolerance and the rank
// is full. A flat hull (rank [W; 1ᵀ] < dimension + 1, which includes rank W < dimension)
// is `degenerate`, like the hull test's; an infeasible LP (the origin is not even in the
// affine hull) `not_force_closure`. The margin is d* (<= 1/m; not ε).
// One GLPK problem per call: no state is shared between calls or threads.
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include <glpk.h>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::FcResult;
using reachgrasp::FcStatus;

struct ProblemDeleter {
  void operator()(glp_prob* problem) const { glp_delete_prob(problem); }
};

class LpForceClosureTest final : public reachgrasp::ForceClosureTest {
 public:
  LpForceClosureTest() {
    options_
        .add("tolerance", &tolerance_, "smallest LP margin d* that counts as force closure (>= 0)",
             reachgrasp::at_least(0.0))
        .add("rank_tolerance", &rank_tolerance_, "relative singular-value threshold of the rank test (in (0, 1))",
             reachgrasp::between(0.0, 1.0));
  }
  std::string capabilities() const override { return "any number of contacts, any wrench space"; }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const reachgrasp::GraspContacts*) const override {
    const int dimension = static_cast<int>(wrenches.rows());
    const int count = static_cast<int>(wrenches.cols());
    // A flat hull (affine rank < dimension, which includes rank W < dimension) cannot
    // hold the origin strictly inside: degenerate, as the hull test reports it.
    if (std::optional<std::string> flat = reachgrasp::flat_wrench_set(wrenches, rank_tolerance_))
      return {FcStatus::degenerate, 0.0, *flat};

    std::unique_ptr<glp_prob, ProblemDeleter> lp(glp_create_prob());
    glp_set_obj_dir(lp.get(), GLP_MAX);
    // Rows: W λ = 0 (dimension rows), Σ λ = 1, then λ_k − d >= 0 (count rows).
    glp_add_rows(lp.get(), dimension + 1 + count);
    for (int r = 1; r <= dimension; ++r) glp_set_row_bnds(lp.get(), r, GLP_FX, 0.0, 0.0);
    glp_set_row_bnds(lp.get(), dimension + 1, GLP_FX, 1.0, 1.0);
    for (int k = 1; k <= count; ++k) glp_set_row_bnds(lp.get(), dimension + 1 + k, GLP_LO, 0.0, 0.0);
    // Columns: λ_1..λ_m, then d; all free.
    glp_add_cols(lp.get(), count + 1);
    for (int c = 1; c <= count + 1; ++c) glp_set_col_bnds(lp.get(), c, GLP_FR, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), count + 1, 1.0);

    std::vector<int> rows{0}, cols{0};
    std::vector<double> values{0.0};
    const auto add = [&](int r, int c, double v) {
      rows.push_back(r);
      cols.push_back(c);
      values.push_back(v);
    };
    for (int k = 1; k <= count; ++k) {
      for (int r = 1; r <= dimension; ++r) add(r, k, wrenches(r - 1, k - 1));
      add(dimension + 1, k, 1.0);
      add(dimension + 1 + k, k, 1.0);
      add(dimension + 1 + k, count + 1, -1.0);
    }
    glp_load_matrix(lp.get(), static_cast<int>(values.size()) - 1, rows.data(), cols.data(), values.data());

    glp_smcp parameters;
    glp_init_smcp(&parameters);
    parameters.msg_lev = GLP_MSG_OFF;
    const int error = glp_simplex(lp.get(), &parameters);
    if (error != 0) return {FcStatus::degenerate, 0.0, "GLPK simplex failed with code " + std::to_string(error)};
    const int status = glp_get_status(lp.get());
    if (status == GLP_NOFEAS) return {FcStatus::not_force_closure, -1.0, "the origin is not in the affine hull"};
    if (status != GLP_OPT) return {FcStatus::degenerate, 0.0, "GLPK status " + std::to_string(status)};
    const double margin = glp_get_obj_val(lp.get());
    return {margin > tolerance_ ? FcStatus::force_closure : FcStatus::not_force_closure, margin, {}};
  }

 private:
  double tolerance_ = 1e-9;
  double rank_tolerance_ = 1e-9;
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, lp, "origin strictly inside the hull by linear programming (GLPK) and a rank test; margin = LP d*",
                  LpForceClosureTest)
