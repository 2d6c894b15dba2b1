// The dense interior-point solver on small NLPs with known solutions: a bound-constrained QP, a
// QP whose optimum lies on a linear row, a nonlinear (disc) constraint from an infeasible start, a
// two-sided row, the iteration limit, and problems it must refuse.
#include "rattle_planner/dense_ip.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rattle_planner {
namespace {

constexpr double kTolerance = 1e-5;

// min 1/2 |x - target|^2 (scaled by `weight`) over the box, subject to rows given by a callback.
class TestNlp final : public SmallNlp {
 public:
  enum class Rows { kNone, kLinear, kDisc, kTwoSided };
  TestNlp(Eigen::Vector2d target, Rows rows) : target_(std::move(target)), rows_(rows) {
    const int m = num_constraints();
    for (int r = 0; r < m; ++r) {
      for (int j = 0; j < 2; ++j) {
        jr_.push_back(r);
        jc_.push_back(j);
      }
    }
  }
  int num_variables() const override { return 2; }
  int num_constraints() const override { return rows_ == Rows::kNone ? 0 : 1; }
  int num_jacobian_nonzeros() const override { return static_cast<int>(jr_.size()); }
  const std::vector<int>& jacobian_rows() const override { return jr_; }
  const std::vector<int>& jacobian_cols() const override { return jc_; }
  void Bounds(Eigen::VectorXd* x_lo, Eigen::VectorXd* x_hi, Eigen::VectorXd* g_lo,
              Eigen::VectorXd* g_hi) const override {
    *x_lo = Eigen::Vector2d(-1.0, -1.0);
    *x_hi = Eigen::Vector2d(1.0, 1.0);
    g_lo->resize(num_constraints());
    g_hi->resize(num_constraints());
    if (rows_ == Rows::kLinear) {  // x0 + x1 <= 0.5
      (*g_lo)(0) = -1e20;
      (*g_hi)(0) = 0.5;
    } else if (rows_ == Rows::kDisc) {  // outside the disc of radius 0.5 about the origin
      (*g_lo)(0) = 0.25;
      (*g_hi)(0) = 1e20;
    } else if (rows_ == Rows::kTwoSided) {  // 0.2 <= x0 - x1 <= 0.3
      (*g_lo)(0) = 0.2;
      (*g_hi)(0) = 0.3;
    }
  }
  double Objective(const double* x) override {
    ++evaluations;
    return 0.5 * ((x[0] - target_(0)) * (x[0] - target_(0)) + (x[1] - target_(1)) * (x[1] - target_(1)));
  }
  double ObjectiveAndGradient(const double* x, double* gradient) override {
    gradient[0] = x[0] - target_(0);
    gradient[1] = x[1] - target_(1);
    return Objective(x);
  }
  void Constraints(const double* x, double* g) override {
    if (rows_ == Rows::kLinear) g[0] = x[0] + x[1];
    if (rows_ == Rows::kDisc) g[0] = x[0] * x[0] + x[1] * x[1];
    if (rows_ == Rows::kTwoSided) g[0] = x[0] - x[1];
  }
  void JacobianValues(const double* x, double* values) override {
    if (rows_ == Rows::kLinear) values[0] = values[1] = 1.0;
    if (rows_ == Rows::kDisc) {
      values[0] = 2.0 * x[0];
      values[1] = 2.0 * x[1];
    }
    if (rows_ == Rows::kTwoSided) {
      values[0] = 1.0;
      values[1] = -1.0;
    }
  }
  void HessianValues(const double*, double obj_factor, const double* lambda, double* values) override {
    // Lower triangle: (0,0), (1,0), (1,1). The disc row's curvature 2 I enters with its multiplier, which
    // is negative at an active lower bound: the solver's diagonal shift has to keep the system definite.
    const double row = rows_ == Rows::kDisc ? 2.0 * lambda[0] : 0.0;
    values[0] = obj_factor + row;
    values[1] = 0.0;
    values[2] = obj_factor + row;
  }
  int evaluations = 0;

 private:
  Eigen::Vector2d target_;
  Rows rows_;
  std::vector<int> jr_, jc_;
};

DenseIpResult SolveFrom(TestNlp* nlp, const Eigen::Vector2d& x0, DenseIpOptions options = DenseIpOptions()) {
  options.acceptable_iterations = 1000;  // these tests check the optimum itself
  options.tolerance = 1e-9;
  DenseIpSolver solver(options);
  return solver.Solve(nlp, x0);
}

TEST(DenseIp, BoxConstrainedQuadraticStopsOnTheBound) {
  TestNlp nlp(Eigen::Vector2d(2.0, 0.3), TestNlp::Rows::kNone);
  const DenseIpResult r = SolveFrom(&nlp, Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(r.status, DenseIpStatus::kSolved) << DenseIpStatusName(r.status);
  EXPECT_NEAR(r.x(0), 1.0, kTolerance);
  EXPECT_NEAR(r.x(1), 0.3, kTolerance);
  EXPECT_LT(r.iterations, 30);
}

TEST(DenseIp, LinearRowActiveAtTheOptimum) {
  // Projection of (1, 1) onto x0 + x1 <= 0.5: (0.25, 0.25).
  TestNlp nlp(Eigen::Vector2d(1.0, 1.0), TestNlp::Rows::kLinear);
  const DenseIpResult r = SolveFrom(&nlp, Eigen::Vector2d(0.9, 0.9));  // starts infeasible
  ASSERT_EQ(r.status, DenseIpStatus::kSolved) << DenseIpStatusName(r.status);
  EXPECT_NEAR(r.x(0), 0.25, kTolerance);
  EXPECT_NEAR(r.x(1), 0.25, kTolerance);
  EXPECT_LE(r.violation, 1e-8);
}

TEST(DenseIp, NonconvexRowFromAnInfeasibleStart) {
  // Nearest point to (0.1, 0.05) outside the disc of radius 0.5: along the same direction.
  const Eigen::Vector2d target(0.1, 0.05);
  TestNlp nlp(target, TestNlp::Rows::kDisc);
  const DenseIpResult r = SolveFrom(&nlp, Eigen::Vector2d(0.2, 0.1));
  ASSERT_TRUE(r.converged()) << DenseIpStatusName(r.status);
  const Eigen::Vector2d expected = 0.5 * target.normalized();
  EXPECT_NEAR(r.x(0), expected(0), 1e-4);
  EXPECT_NEAR(r.x(1), expected(1), 1e-4);
  EXPECT_LE(r.violation, 1e-8);
}

TEST(DenseIp, TwoSidedRowHoldsBothBounds) {
  // Target (0, 0): x0 - x1 must reach 0.2; the nearest point is (0.1, -0.1).
  TestNlp nlp(Eigen::Vector2d(0.0, 0.0), TestNlp::Rows::kTwoSided);
  const DenseIpResult r = SolveFrom(&nlp, Eigen::Vector2d(-0.5, 0.5));
  ASSERT_EQ(r.status, DenseIpStatus::kSolved) << DenseIpStatusName(r.status);
  EXPECT_NEAR(r.x(0), 0.1, kTolerance);
  EXPECT_NEAR(r.x(1), -0.1, kTolerance);
  // Target far on the other side: the upper bound 0.3 holds.
  TestNlp far(Eigen::Vector2d(1.0, -1.0), TestNlp::Rows::kTwoSided);
  const DenseIpResult s = SolveFrom(&far, Eigen::Vector2d(0.0, 0.0));
  ASSERT_EQ(s.status, DenseIpStatus::kSolved) << DenseIpStatusName(s.status);
  EXPECT_NEAR(s.x(0) - s.x(1), 0.3, kTolerance);
}

TEST(DenseIp, AcceptableStopOnASmallObjectiveChange) {
  TestNlp nlp(Eigen::Vector2d(1.0, 1.0), TestNlp::Rows::kLinear);
  DenseIpOptions options;
  options.acceptable_objective_change = 1e-1;
  options.acceptable_iterations = 2;
  DenseIpSolver solver(options);
  const DenseIpResult r = solver.Solve(&nlp, Eigen::Vector2d(0.0, 0.0));
  ASSERT_TRUE(r.converged()) << DenseIpStatusName(r.status);
  EXPECT_LE(r.violation, 1e-8);
  EXPECT_NEAR(r.x(0) + r.x(1), 0.5, 0.05);
}

TEST(DenseIp, IterationLimitIsReported) {
  TestNlp nlp(Eigen::Vector2d(1.0, 1.0), TestNlp::Rows::kDisc);
  DenseIpOptions options;
  options.max_iterations = 2;
  const DenseIpResult r = SolveFrom(&nlp, Eigen::Vector2d(0.2, 0.1), options);
  EXPECT_EQ(r.status, DenseIpStatus::kMaxIterations);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(DenseIp, RefusesAWrongSizedStart) {
  TestNlp nlp(Eigen::Vector2d(1.0, 1.0), TestNlp::Rows::kNone);
  DenseIpSolver solver{DenseIpOptions()};
  const DenseIpResult r = solver.Solve(&nlp, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.status, DenseIpStatus::kInvalidProblem);
  EXPECT_FALSE(r.converged());
}

}  // namespace
}  // namespace rattle_planner
