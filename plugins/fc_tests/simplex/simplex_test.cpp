// Force closure by the `lp` plugin's linear program, solved by a small dense simplex
// method instead of GLPK: the exact test for the hot path of grasps in R^6 (4 contacts
// with 8 cone edges each: 33 columns, 7 rows), where a qhull hull costs milliseconds.
//
// The origin is strictly inside the hull of the columns of W iff the wrenches span the
// wrench space and some strictly positive combination of them is 0 (DESIGN §1.3):
//
//   maximise t  over μ >= 0, t >= 0   s.t.   W (μ + t 1) = 0,   1ᵀμ + m t = 1,
//
// `lp`'s LP with λ = μ + t 1 and d = t held >= 0: feasible iff the origin is in the hull,
// and then t* = d*. FC iff the rank test passes (as `lp`'s) and t* > tolerance; an
// infeasible LP is `not_force_closure` (margin −1, where `lp` gives its negative d*).
// Phase I drives out one artificial variable per row, phase II maximises t, both by a
// revised simplex method (below) that falls back on Bland's rule, which cannot cycle.
// Pivots below a tolerance relative to the largest wrench component are not taken.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "reachgrasp/fc_test.hpp"
#include "reachgrasp/force_closure.hpp"
#include "reachgrasp/options.hpp"
#include "reachgrasp/plugin_export.hpp"

namespace {

using reachgrasp::FcResult;
using reachgrasp::FcStatus;

constexpr double kPivotTolerance = 1e-9;  // relative to the largest |W| entry, which scales every column but t's
constexpr double kFeasibilityTolerance = 1e-10;
constexpr int kStallsBeforeBland = 8;

// A revised simplex method on A x = b, x >= 0 (A: the LP's rows, then one artificial
// column per row), refactoring the basis B at every iteration (a (d + 1)² LU: cheaper
// here than updating it, and no rounding accumulates): basic values B⁻¹b, prices
// y = B⁻ᵀc_B, reduced costs c_j − yᵀA_j. The column with the largest positive reduced
// cost enters (Dantzig), or after a run of pivots that leave the objective where it was,
// the first such column (Bland); the leaving row has the smallest ratio, ties to the
// smallest basic index.
class Simplex {
 public:
  Simplex(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, double scale)
      : rows_(wrenches.rows() + 1),
        structural_(wrenches.cols() + 1),
        a_(Eigen::MatrixXd::Zero(rows_, structural_ + rows_)),
        b_(Eigen::VectorXd::Zero(rows_)),
        cost_(Eigen::VectorXd::Zero(structural_ + rows_)),
        basis_matrix_(rows_, rows_),
        values_(rows_),
        prices_(rows_),
        column_(rows_),
        basic_costs_(rows_),
        basis_(static_cast<std::size_t>(rows_)),
        tolerance_(kPivotTolerance * std::max(scale, 1.0)) {
    const Eigen::Index d = wrenches.rows(), m = wrenches.cols();
    a_.topLeftCorner(d, m) = wrenches;
    a_.col(m).head(d) = wrenches.rowwise().sum();
    a_.row(d).head(m).setOnes();
    a_(d, m) = static_cast<double>(m);
    a_.rightCols(rows_).setIdentity();
    b_[d] = 1.0;
    for (Eigen::Index r = 0; r < rows_; ++r) basis_[static_cast<std::size_t>(r)] = structural_ + r;
  }

  // Phase I (maximise −Σ artificials): false if the origin is not in the hull, or past
  // the pivot cap (capped()).
  bool feasible() {
    cost_.setZero();
    cost_.tail(rows_).setConstant(-1.0);
    if (!optimise(structural_ + rows_)) return false;
    if (artificial_sum() > kFeasibilityTolerance) return false;
    // Artificials still basic (at zero) leave for a structural column that can replace them.
    for (Eigen::Index r = 0; r < rows_; ++r) {
      if (basis_[static_cast<std::size_t>(r)] < structural_) continue;
      factor();
      for (Eigen::Index j = 0; j < structural_; ++j) {
        if (std::find(basis_.begin(), basis_.end(), j) != basis_.end()) continue;
        column_ = lu_.solve(a_.col(j));
        if (std::abs(column_[r]) > tolerance_) {
          basis_[static_cast<std::size_t>(r)] = j;
          break;
        }
      }
    }
    return true;
  }

  // Phase II: t* (the last structural column), or NaN past the pivot cap.
  double maximise_t() {
    cost_.setZero();
    cost_[structural_ - 1] = 1.0;
    if (!optimise(structural_)) return std::numeric_limits<double>::quiet_NaN();
    factor();
    for (Eigen::Index r = 0; r < rows_; ++r)
      if (basis_[static_cast<std::size_t>(r)] == structural_ - 1) return std::max(values_[r], 0.0);
    return 0.0;
  }

  bool capped() const { return capped_; }

 private:
  void factor() {
    for (Eigen::Index r = 0; r < rows_; ++r) basis_matrix_.col(r) = a_.col(basis_[static_cast<std::size_t>(r)]);
    lu_.compute(basis_matrix_);
    values_ = lu_.solve(b_);
  }

  // Σ of the artificials' values at the current basis (phase I's −objective).
  double artificial_sum() {
    factor();
    double sum = 0.0;
    for (Eigen::Index r = 0; r < rows_; ++r)
      if (basis_[static_cast<std::size_t>(r)] >= structural_) sum += values_[r];
    return sum;
  }

  // Pivots over the columns [0, columns) until no reduced cost is positive (true) or the
  // cap is reached (false). The LPs here are bounded.
  bool optimise(Eigen::Index columns) {
    const int cap = 50 * static_cast<int>(rows_ + structural_);
    int stalled = 0;  // pivots in a row that did not raise the objective
    double objective = -std::numeric_limits<double>::infinity();
    for (;;) {
      factor();
      for (Eigen::Index r = 0; r < rows_; ++r) basic_costs_[r] = cost_[basis_[static_cast<std::size_t>(r)]];
      prices_ = lu_.transpose().solve(basic_costs_);
      const double now = basic_costs_.dot(values_);
      stalled = now > objective + tolerance_ ? 0 : stalled + 1;
      objective = std::max(objective, now);
      // Dantzig's rule (the largest reduced cost) while the objective rises; after a run of
      // degenerate pivots, Bland's (the first), which cannot cycle.
      const bool bland = stalled > kStallsBeforeBland;
      Eigen::Index entering = -1;
      double largest = tolerance_;
      for (Eigen::Index j = 0; j < columns; ++j) {
        const double reduced = cost_[j] - prices_.dot(a_.col(j));
        if (reduced <= largest || std::find(basis_.begin(), basis_.end(), j) != basis_.end()) continue;
        entering = j;
        if (bland) break;
        largest = reduced;
      }
      if (entering < 0) return true;
      column_ = lu_.solve(a_.col(entering));
      Eigen::Index leaving = -1;
      double best = std::numeric_limits<double>::infinity();
      for (Eigen::Index r = 0; r < rows_; ++r) {
        if (column_[r] <= tolerance_) continue;
        const double ratio = std::max(values_[r], 0.0) / column_[r];  // a value a rounding below 0 is 0
        if (ratio < best ||
            (ratio == best && basis_[static_cast<std::size_t>(r)] < basis_[static_cast<std::size_t>(leaving)]))
          best = ratio, leaving = r;
      }
      if (leaving < 0) return true;  // unbounded along it: not for these LPs (t <= 1/m)
      if (++pivots_ > cap) return !(capped_ = true);
      basis_[static_cast<std::size_t>(leaving)] = entering;
    }
  }

  Eigen::Index rows_, structural_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_, cost_;
  Eigen::MatrixXd basis_matrix_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd values_, prices_, column_, basic_costs_;
  std::vector<Eigen::Index> basis_;
  double tolerance_;
  int pivots_ = 0;  // over both phases
  bool capped_ = false;
};

class SimplexForceClosureTest final : public reachgrasp::ForceClosureTest {
 public:
  SimplexForceClosureTest() {
    options_
        .add("tolerance", &tolerance_, "smallest LP margin d* that counts as force closure (>= 0)",
             reachgrasp::at_least(0.0))
        .add("rank_tolerance", &rank_tolerance_, "relative singular-value threshold of the rank test (in (0, 1))",
             reachgrasp::between(0.0, 1.0));
  }
  std::string capabilities() const override {
    return "any number of contacts, any wrench space; in R^6 ~20 us for 4 contacts x 8 cone edges (fc_benchmark)";
  }

 protected:
  FcResult do_evaluate(const Eigen::Ref<const Eigen::MatrixXd>& wrenches, std::size_t,
                       const reachgrasp::GraspContacts*) const override {
    if (std::optional<std::string> flat = reachgrasp::flat_wrench_set(wrenches, rank_tolerance_))
      return {FcStatus::degenerate, 0.0, *flat};
    Simplex simplex(wrenches, wrenches.cwiseAbs().maxCoeff());
    const bool feasible = simplex.feasible();
    const double margin = feasible ? simplex.maximise_t() : -1.0;
    if (simplex.capped()) return {FcStatus::degenerate, 0.0, "the simplex method reached its pivot cap"};
    if (!feasible) return {FcStatus::not_force_closure, -1.0, "the origin is not in the hull"};
    return {margin > tolerance_ ? FcStatus::force_closure : FcStatus::not_force_closure, margin, {}};
  }

 private:
  double tolerance_ = 1e-9;
  double rank_tolerance_ = 1e-9;
};

}  // namespace

REACHGRASP_PLUGIN(fc_test, simplex,
                  "origin strictly inside the hull by `lp`'s linear program on a small revised simplex method "
                  "(Dantzig, then Bland) and a rank test; margin = LP d*; the fast test in R^6",
                  SimplexForceClosureTest)
