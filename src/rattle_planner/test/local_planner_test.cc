// The information-aware local planner: exact derivatives against finite differences, the
// information gain of the informative plan over the plain one, and every fallback.
#include "rattle_planner/local_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <stdexcept>

#include "rattle_core/quaternion.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/local_nlp.h"
#include "rattle_planner/local_nlp_part.h"
#include "rattle_planner/local_reference.h"
#include "rattle_planner/node_settings.h"
#include "rattle_planner/translational_model.h"
#include "rattle_planner_fixtures/start_problem.h"

namespace rattle_planner {
namespace {

constexpr double kDerivativeTolerance = 1e-5;  // relative, issue acceptance
constexpr double kInfoGainRequired = 3.0;      // issue acceptance, Ixx Iyy Izz
// With the deployed settings (measurement_rate 1/s, Gamma at the prior's sigma, where it is largest)
// the first informative plan trades tracking for excitation and ends 0.157 m from its waypoint
// (0.037 m plain); the next replan starts from the flown state. Bounded here so a planner that
// drifts further (or ignores the reference) fails.
constexpr double kInformativeEndErrorMax = 0.2;  // [m]

const char kScenarioFile[] = RATTLE_PLANNER_DIR "/test/data/planner_core_test.yaml";

// The deployed local planner: the shipped config/local_planner.yaml through the node's loader.
LocalPlannerNodeSettings DeployedSettings() {
  YAML::Node params = YAML::LoadFile(RATTLE_PLANNER_DIR "/config/local_planner.yaml");
  if (params.IsNull()) params = YAML::Node(YAML::NodeType::Map);
  params["scenario"] = kScenarioFile;
  LocalPlannerNodeSettings s = LoadLocalPlannerNodeSettings(params);
  // Under valgrind (`make memcheck`) everything runs ~50x slower: the solver's CPU limit is scaled so the
  // solves take the paths they take at full speed.
  if (const char* scale = std::getenv("RATTLE_TEST_TIME_SCALE"))
    s.planner.time_limit *= std::max(1.0, std::atof(scale));
  return s;
}

struct Fixture {
  LocalPlannerNodeSettings deployed = DeployedSettings();
  rattle::Scenario scenario = deployed.scenario;
  LocalPlannerSettings settings = deployed.planner;
  LocalProblem problem;
  GlobalPlan plan;
  // A fixture without its problem ends the test (an exception fails it) instead of running on empty data.
  Fixture() {
    if (!MakeStartProblem(scenario, settings, deployed.weights.gamma0, &problem, &plan)) {
      throw std::runtime_error("no global plan for the local planner's start problem");
    }
  }
};

void ExpectFinite(const LocalPlanResult& r) {
  ASSERT_EQ(static_cast<int>(r.states.size()), 41);
  ASSERT_EQ(static_cast<int>(r.inputs.size()), 40);
  for (const auto& s : r.states) EXPECT_TRUE(s.allFinite());
  for (const auto& u : r.inputs) EXPECT_TRUE(u.allFinite());
  for (const auto& u : r.wrenches) EXPECT_TRUE(u.allFinite());
  EXPECT_TRUE(r.fim_diag.allFinite());
  EXPECT_TRUE(std::isfinite(r.cost));
}

TEST(LocalNlp, ObjectiveAndConstraintDerivativesMatchFiniteDifferences) {
  Fixture f;
  // An obstacle near the path so its constraints have non-trivial gradients, and rotating so the
  // attitude, rate and information terms all matter.
  rattle::Ellipsoid o;
  o.name = "near";
  o.center = f.scenario.start.position + Eigen::Vector3d(0.1, 0.5, 0.0);
  o.semi_axes = Eigen::Vector3d(0.1, 0.1, 0.2);
  f.problem.obstacles.push_back(o);
  f.problem.x0.segment<3>(rattle::kOmega) << 0.02, -0.03, 0.05;
  LocalNlp nlp(f.settings, f.problem);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-0.8, 0.8);
  Eigen::VectorXd x(nlp.num_variables());
  for (int i = 0; i < x.size(); ++i) x(i) = uni(rng);
  Eigen::VectorXd grad;
  const double f0 = nlp.ObjectiveAndGradient(x, &grad);
  EXPECT_NEAR(f0, nlp.Objective(x), 1e-9 * std::abs(f0));
  EXPECT_GT(nlp.info_cost(), 0.0);
  double worst = 0.0;
  for (int i = 0; i < x.size(); ++i) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const double fd = (nlp.Objective(xp) - nlp.Objective(xm)) / (2 * h);
    const double err = std::abs(grad(i) - fd) / std::max(std::abs(fd), 1e-3 * grad.cwiseAbs().maxCoeff());
    worst = std::max(worst, err);
  }
  EXPECT_LT(worst, kDerivativeTolerance) << "objective gradient";
  RecordProperty("objective_gradient_worst_rel", std::to_string(worst));

  // Constraint Jacobian: the sparse values against a dense finite-difference Jacobian.
  Eigen::VectorXd g0, values;
  nlp.Constraints(x, &g0);
  nlp.JacobianValues(x, &values);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(nlp.num_constraints(), nlp.num_variables());
  for (int e = 0; e < nlp.num_jacobian_nonzeros(); ++e)
    dense(nlp.jacobian_rows()[e], nlp.jacobian_cols()[e]) = values(e);
  Eigen::MatrixXd fd(nlp.num_constraints(), nlp.num_variables());
  for (int i = 0; i < x.size(); ++i) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x, gp, gm;
    xp(i) += h;
    xm(i) -= h;
    nlp.Constraints(xp, &gp);
    nlp.Constraints(xm, &gm);
    fd.col(i) = (gp - gm) / (2 * h);
  }
  worst = 0.0;
  for (int r = 0; r < fd.rows(); ++r) {
    const double scale = std::max(fd.row(r).cwiseAbs().maxCoeff(), 1e-12);
    worst = std::max(worst, (dense.row(r) - fd.row(r)).cwiseAbs().maxCoeff() / scale);
  }
  EXPECT_LT(worst, kDerivativeTolerance) << "constraint Jacobian (including its sparsity pattern)";
  RecordProperty("constraint_jacobian_worst_rel", std::to_string(worst));
}

// A part of the NLP with inputs held over 2 nodes is B^T (gradient, Jacobian, Hessian) of the whole for
// the 0/1 map B from the part's variables to the whole's, and the other part's variables stay fixed.
TEST(LocalNlpPart, HeldInputsSumTheWholeNlpsDerivatives) {
  Fixture f;
  f.problem.x0.segment<3>(rattle::kOmega) << 0.02, -0.03, 0.05;
  LocalNlp nlp(f.settings, f.problem);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(-0.8, 0.8);
  Eigen::VectorXd x0(nlp.num_variables());
  for (int i = 0; i < x0.size(); ++i) x0(i) = uni(rng);
  for (const NlpPart part : {NlpPart::kForces, NlpPart::kTorques, NlpPart::kAll}) {
    const int hold = 2;
    LocalNlpPart view(&nlp, x0, part, hold);
    const int n = view.num_variables(), m = view.num_constraints();
    const int width = part == NlpPart::kAll ? kU : 3;
    ASSERT_EQ(n, width * ((f.settings.horizon_nodes + hold - 1) / hold));
    // B: the part's variable p drives LocalNlp's variables of its axis on the nodes of its block.
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(nlp.num_variables(), n);
    for (int k = 0; k < f.settings.horizon_nodes; ++k) {
      for (int i = 0; i < width; ++i) b(kU * k + i + (part == NlpPart::kTorques ? 3 : 0), (k / hold) * width + i) = 1.0;
    }
    Eigen::VectorXd y(n);
    for (int i = 0; i < n; ++i) y(i) = uni(rng);
    const Eigen::VectorXd full = view.Full(y.data());
    const Eigen::VectorXd in_part = b.rowwise().sum();  // 1 for the part's entries of LocalNlp's variables
    const Eigen::VectorXd expected_full = x0.cwiseProduct(Eigen::VectorXd::Ones(x0.size()) - in_part) + b * y;
    EXPECT_LT((full - expected_full).cwiseAbs().maxCoeff(), 1e-12) << "the other part stays at x0";
    Eigen::VectorXd grad_whole, grad(n);
    nlp.ObjectiveAndGradient(full, &grad_whole);
    view.ObjectiveAndGradient(y.data(), grad.data());
    EXPECT_LT((grad - b.transpose() * grad_whole).cwiseAbs().maxCoeff(), 1e-9 * grad_whole.cwiseAbs().maxCoeff());
    // Jacobian (rows of the part only) and Hessian of the Lagrangian.
    Eigen::VectorXd values_whole, jac_values(view.num_jacobian_nonzeros());
    nlp.JacobianValues(full, &values_whole);
    view.JacobianValues(y.data(), jac_values.data());
    Eigen::MatrixXd jac_whole = Eigen::MatrixXd::Zero(nlp.num_constraints(), nlp.num_variables());
    for (int e = 0; e < nlp.num_jacobian_nonzeros(); ++e)
      jac_whole(nlp.jacobian_rows()[e], nlp.jacobian_cols()[e]) = values_whole(e);
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(m, n);
    for (int e = 0; e < view.num_jacobian_nonzeros(); ++e)
      jac(view.jacobian_rows()[e], view.jacobian_cols()[e]) += jac_values(e);
    std::vector<int> rows;
    for (int r = 0; r < nlp.num_constraints(); ++r) {
      if (part == NlpPart::kAll || nlp.torque_row(r) == (part == NlpPart::kTorques)) rows.push_back(r);
    }
    ASSERT_EQ(static_cast<int>(rows.size()), m);
    Eigen::VectorXd lambda(m), lambda_whole = Eigen::VectorXd::Zero(nlp.num_constraints());
    for (int i = 0; i < m; ++i) {
      EXPECT_LT((jac.row(i) - jac_whole.row(rows[i]) * b).cwiseAbs().maxCoeff(), 1e-12) << "row " << i;
      lambda(i) = lambda_whole(rows[i]) = uni(rng);
    }
    Eigen::VectorXd hess_whole_values, hess_values(view.num_hessian_nonzeros());
    nlp.HessianValues(full, 0.7, lambda_whole, &hess_whole_values);
    view.HessianValues(y.data(), 0.7, lambda.data(), hess_values.data());
    Eigen::MatrixXd hess_whole(nlp.num_variables(), nlp.num_variables()), hess(n, n);
    int idx = 0;
    for (int r = 0; r < nlp.num_variables(); ++r) {
      for (int c = 0; c <= r; ++c) hess_whole(r, c) = hess_whole(c, r) = hess_whole_values(idx++);
    }
    idx = 0;
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c <= r; ++c) hess(r, c) = hess(c, r) = hess_values(idx++);
    }
    const Eigen::MatrixXd expected = b.transpose() * hess_whole * b;
    EXPECT_LT((hess - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
  }
}

// The forces' and the torques' NLPs solved one after the other reach the optimum of the whole NLP solved
// at once, or a better one (they are separable): both solved to convergence (no early stop on the flat informative
// objective, no time limit), an input per node. (With inputs held over 2 nodes the whole NLP, nonconvex in
// the information term, stops in a worse local optimum from the same start: cost 3529 against 2784.)
TEST(LocalPlanner, DecoupledPartsReachTheWholeNlpsOptimum) {
  Fixture f;
  f.problem.x0.segment<3>(rattle::kOmega) << 0.02, -0.015, 0.01;
  LocalPlannerSettings converged = f.settings;
  converged.acceptable_objective_change = 1e-12;
  converged.tolerance = 1e-7;
  converged.max_iterations = 3000;
  converged.time_limit = 100.0;
  converged.input_hold = 1;
  LocalPlannerSettings whole = converged;
  whole.decoupled = false;
  const LocalPlanResult a = LocalPlanner(converged).Plan(f.problem);
  const LocalPlanResult b = LocalPlanner(whole).Plan(f.problem);
  ASSERT_EQ(a.status, LocalPlanStatus::kSolved) << a.reason;
  ASSERT_EQ(b.status, LocalPlanStatus::kSolved) << b.reason;
  // No worse than the whole NLP's (which is nonconvex in the information term: with the stopping rows'
  // 3 s reaction the whole NLP stopped 0.3 % above the parts' optimum, 2770.1 against 2762.5), and the
  // same information to 1 %.
  EXPECT_LE(a.cost, b.cost * (1.0 + 1e-4));
  EXPECT_NEAR(a.info_cost, b.info_cost, 1e-2 * b.info_cost);
  std::printf("converged: cost decoupled %.6g (%d iterations), whole %.6g (%d iterations)\n", a.cost, a.iterations,
              b.cost, b.iterations);
}

// From a start where the plain plan gathers inertia information too (the robot already turning,
// and yawed off the cruise attitude, which the plain plan must turn back to), so the ratio is finite
// and the test fails if the information term stops exciting the inertias. (From the cruise start
// itself the plain plan has tau = omega = 0, exactly zero inertia information, and any ratio passes.)
TEST(LocalPlanner, InformativePlanGathersAtLeastThreeTimesTheInertiaInformation) {
  Fixture f;
  const LocalPlanner planner(f.settings);
  f.problem.x0.segment<4>(rattle::kQuat) = rattle::QuatMultiply(
      f.scenario.start.orientation, Eigen::Vector4d(0.0, 0.0, std::sin(0.15), std::cos(0.15)));  // 17 deg yaw
  f.problem.x0.segment<3>(rattle::kOmega) << 0.02, -0.015, 0.01;
  const LocalPlanResult informative = planner.Plan(f.problem);
  LocalProblem plain_problem = f.problem;
  plain_problem.gamma.setZero();
  const LocalPlanResult plain = planner.Plan(plain_problem);
  ASSERT_EQ(informative.status, LocalPlanStatus::kSolved) << informative.reason;
  ASSERT_EQ(plain.status, LocalPlanStatus::kSolved) << plain.reason;
  ExpectFinite(informative);
  ExpectFinite(plain);
  EXPECT_FALSE(informative.fallback);
  const rattle::Theta ratio = informative.fim_diag.cwiseQuotient(plain.fim_diag);
  auto row = [](const rattle::Theta& v) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%.4g %.4g %.4g %.4g", v(0), v(1), v(2), v(3));
    return std::string(buf);
  };
  std::printf("FIM informative %s\nFIM plain       %s\nratio           %s\n", row(informative.fim_diag).c_str(),
              row(plain.fim_diag).c_str(), row(ratio).c_str());
  std::printf("end error: informative %.4f m, plain %.4f m; iterations %d / %d; %.1f / %.1f ms\n",
              informative.end_error, plain.end_error, informative.iterations, plain.iterations,
              1e3 * informative.solve_time_s, 1e3 * plain.solve_time_s);
  for (int i = 1; i < 4; ++i) {
    ASSERT_GT(plain.fim_diag(i), 1e-3 * informative.fim_diag(i)) << "test premise: the plain plan excites " << i;
    EXPECT_GE(ratio(i), kInfoGainRequired) << "parameter " << i;
  }
  EXPECT_LE(informative.end_error, kInformativeEndErrorMax);
  EXPECT_LE(plain.end_error, f.settings.waypoint_tolerance);
  EXPECT_EQ(plain.info_cost, 0.0);
  for (const auto& s : informative.states) {
    EXPECT_NEAR(s.segment<4>(rattle::kQuat).norm(), 1.0, 1e-12);
    EXPECT_LE(s.segment<3>(rattle::kVel).norm(), f.settings.max_speed + 1e-6);
    EXPECT_LE(s.segment<3>(rattle::kOmega).norm(), f.settings.max_rate + 1e-6);
  }
  for (const auto& u : informative.inputs) {
    EXPECT_LE(u.head<3>().cwiseAbs().maxCoeff(), f.settings.force_max + 1e-9);
    EXPECT_LE(u.tail<3>().cwiseAbs().maxCoeff(), f.settings.torque_max + 1e-9);
  }
  EXPECT_GT(informative.min_clearance, 0.0);
}

// Both forms of the information term (info_form) solve, and each gathers more inertia information
// than the plain plan on the cruise start.
TEST(LocalPlanner, BothInformationFormsRun) {
  for (const char* form : {"regularised", "paper"}) {
    Fixture f;
    f.settings.info_form = form;
    const LocalPlanner planner(f.settings);
    const LocalPlanResult r = planner.Plan(f.problem);
    LocalProblem plain = f.problem;
    plain.gamma.setZero();
    const LocalPlanResult p = planner.Plan(plain);
    ExpectFinite(r);
    EXPECT_EQ(r.status, LocalPlanStatus::kSolved) << form << ": " << r.reason;
    EXPECT_GT(r.info_cost, 0.0) << form;
    for (int i = 1; i < 4; ++i) EXPECT_GT(r.fim_diag(i), p.fim_diag(i) + 1.0) << form << " parameter " << i;
    std::printf("info_form %s: %s, %d iterations, FIM %.3g %.3g %.3g %.3g\n", form, LocalPlanStatusName(r.status),
                r.iterations, r.fim_diag(0), r.fim_diag(1), r.fim_diag(2), r.fim_diag(3));
  }
  Fixture f;
  f.settings.info_form = "fisher";
  EXPECT_THROW(LocalPlanner planner(f.settings), rattle::SettingsError);
}

// The same problem from the same warm start solves to the same bits (no uninitialised multipliers,
// no state carried between solves), with and without a warm start.
TEST(LocalPlanner, SameProblemSameWarmStartSameBits) {
  Fixture f;
  f.settings.time_limit = 60.0;  // the CPU-time limit is the only nondeterministic stop
  const LocalPlanner planner(f.settings);
  const LocalPlanResult cold = planner.Plan(f.problem);
  ASSERT_EQ(cold.status, LocalPlanStatus::kSolved) << cold.reason;
  LocalProblem warm = f.problem;
  warm.initial_inputs = ShiftedInputs(cold.inputs, 3);
  warm.initial_inputs.resize(f.settings.horizon_nodes, rattle::Input::Zero());
  for (const LocalProblem* p : {&f.problem, &warm}) {
    const LocalPlanResult a = planner.Plan(*p), b = planner.Plan(*p);
    ASSERT_EQ(a.inputs.size(), b.inputs.size());
    for (std::size_t k = 0; k < a.inputs.size(); ++k) {
      ASSERT_EQ(0, std::memcmp(a.inputs[k].data(), b.inputs[k].data(), sizeof(double) * 6)) << "node " << k;
    }
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(0, std::memcmp(&a.cost, &b.cost, sizeof(double)));
  }
}

TEST(LocalReference, ShiftedInputsDropTheNodesFlown) {
  std::vector<rattle::Input> u(5);
  for (int k = 0; k < 5; ++k) u[k] = rattle::Input::Constant(k);
  const auto s = ShiftedInputs(u, 2);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0](0), 2.0);
  EXPECT_EQ(s[2](5), 4.0);
  EXPECT_EQ(ShiftedInputs(u, 0).size(), 5u);
  EXPECT_TRUE(ShiftedInputs(u, 5).empty());
  EXPECT_TRUE(ShiftedInputs(u, 9).empty());
  EXPECT_EQ(ShiftedInputs(u, -1).size(), 5u);
}

// The final horizon (no excitation) is the one that reaches the end of the global plan with the goal
// within reach; a robot behind the plan's clock is not on it yet (it turns to the goal attitude already).
TEST(LocalReference, FinalHorizonNeedsTheGoalWithinReach) {
  Fixture f;
  const double reach = HorizonReach(f.settings, f.scenario.robot.estimate(0));
  // 12 s at 0.05 m/s and 0.15 N on 15 kg: accelerate 5 s, cruise 2 s, brake 5 s.
  LocalPlannerSettings s = f.settings;
  s.force_max = 0.15;
  s.max_speed = 0.05;
  EXPECT_NEAR(HorizonReach(s, 15.0), 0.05 * (12.0 - 5.0), 1e-12);
  s.force_max = 0.015;  // never reaches max_speed: a T^2 / 4
  EXPECT_NEAR(HorizonReach(s, 15.0), 0.001 * 144.0 / 4.0, 1e-12);
  ASSERT_GT(reach, 0.0);
  const Eigen::Vector3d goal = f.scenario.goal.position;
  const double late = f.plan.Duration();  // the plan's clock has run out
  rattle::State x = f.problem.x0;
  x.segment<3>(rattle::kPos) = goal + Eigen::Vector3d(0.0, 0.5 * reach, 0.0);
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, late, x, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, f.deployed.weights.gamma0, {});
  EXPECT_TRUE(p.final_horizon);
  EXPECT_TRUE(p.ref_attitude.isApprox(f.scenario.goal.orientation));
  x.segment<3>(rattle::kPos) = goal + Eigen::Vector3d(0.0, 1.5 * reach, 0.0);
  p = MakeLocalProblem(f.settings, f.scenario, f.plan, late, x, f.scenario.robot.estimate, f.scenario.robot.sigma,
                       f.deployed.weights.gamma0, {});
  EXPECT_FALSE(p.final_horizon);  // behind the clock, still far: not settling yet, but turning
  EXPECT_TRUE(p.ref_attitude.isApprox(f.scenario.goal.orientation));
  // Near the goal but with the plan's clock still running: not final either.
  x.segment<3>(rattle::kPos) = goal;
  p = MakeLocalProblem(f.settings, f.scenario, f.plan, 0.0, x, f.scenario.robot.estimate, f.scenario.robot.sigma,
                       f.deployed.weights.gamma0, {});
  EXPECT_EQ(p.final_horizon, f.settings.horizon_nodes * f.settings.dt >= f.plan.Duration());
}

// The local reference starts where the robot is on the global plan, not at the clock's time: a robot that fell
// behind the clock is not pulled toward a point far ahead along the path.
TEST(LocalReference, PlanProgressFindsTheRobotOnThePlan) {
  Fixture f;
  const double duration = f.plan.Duration();
  ASSERT_GT(duration, 10.0);
  const double t_true = 0.4 * duration;
  ASSERT_GT(f.plan.StateAt(t_true).tail<3>().norm(), 1e-3) << "test premise: the plan moves there";
  // 1 cm off the plan, across its direction there
  const Eigen::Vector3d along = f.plan.StateAt(t_true).tail<3>().normalized();
  const Eigen::Vector3d across =
      along.cross(std::abs(along.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).normalized();
  const Eigen::Vector3d p = f.plan.StateAt(t_true).head<3>() + 0.01 * across;
  const double step = 0.5 * f.settings.dt;
  EXPECT_NEAR(PlanProgress(f.plan, p, 0.0, duration, step), t_true, 0.05);
  EXPECT_NEAR(PlanProgress(f.plan, p, 0.0, 0.9 * duration, step), t_true, 0.05);       // the clock ahead
  EXPECT_GE(PlanProgress(f.plan, p, 0.6 * duration, duration, step), 0.6 * duration);  // never back
  EXPECT_LE(PlanProgress(f.plan, p, 0.0, 0.2 * duration, step), 0.2 * duration);       // never past the clock
  EXPECT_EQ(PlanProgress(GlobalPlan(), p, 3.0, 5.0, step), 3.0);
  // The reference sampled from there starts at the robot's point of the plan.
  rattle::State x0 = f.problem.x0;
  x0.segment<3>(rattle::kPos) = p;
  const LocalProblem lp =
      MakeLocalProblem(f.settings, f.scenario, f.plan, PlanProgress(f.plan, p, 0.0, duration, step), x0,
                       f.scenario.robot.estimate, f.scenario.robot.sigma, f.deployed.weights.gamma0, {});
  EXPECT_LT((lp.ref_position[0] - p).norm(), 0.011);
}

// The start-inside-the-margin tests below: a 5 cm margin and 0.03 N (a tube's); returns the mass.
double SetUpMarginStart(Fixture* f) {
  f->settings.obstacle_margin = 0.05;
  f->settings.force_max = 0.03;
  return f->scenario.robot.estimate(0);
}

// Found in a passage draw: braking along the previous plan toward a gap, the straight stopping line (at the
// force box's inscribed sphere) entered the margin, so the rows were relaxed to contact for the whole
// horizon and the next plans flew to the wall. The rows start from braking per axis, which keeps the margin.
TEST(LocalPlanner, BrakingPerAxisKeepsTheMarginTheStraightLineWouldNot) {
  Fixture f;
  const double m = SetUpMarginStart(&f), a = f.settings.force_max / m, v = 0.03;
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  // Toward the wall the straight stopping line covers v^2 / a / sqrt(2) (0.71 v^2 / a), braking per axis
  // v^2 / (2 a).
  const double gap = 0.66 * v * v / a;
  rattle::State x0 = rattle::State::Zero();
  x0.segment<3>(rattle::kPos) = f.scenario.start.position;
  x0.segment<3>(rattle::kVel) << -v, v, 0.0;
  x0.segment<4>(rattle::kQuat) = f.scenario.start.orientation;
  rattle::Ellipsoid wall;
  wall.name = "flat";
  wall.semi_axes << 0.05, 3.0, 3.0;
  wall.center = x0.segment<3>(rattle::kPos) - Eigen::Vector3d(0.05 + rho + gap, 0.0, 0.0);
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 0.0, x0, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, f.deployed.weights.gamma0, {wall});
  LocalNlp nlp(f.settings, p);
  EXPECT_EQ(nlp.start_violation(), 0.0);
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
  ExpectFinite(r);
  EXPECT_EQ(r.start_violation, 0.0);
  if (!r.fallback) {
    EXPECT_GE(r.min_clearance, f.settings.obstacle_margin - 1e-3) << LocalPlanStatusName(r.status);
  }
  std::printf("braking per axis toward a wall: %s, min clearance %.4f m (margin %.3f m)\n",
              LocalPlanStatusName(r.status), r.min_clearance, f.settings.obstacle_margin);
}

// A crew member appears ahead, inside the margin of a robot that cannot stop before it. The rows keep, node
// by node, what braking keeps (not its deepest point over the whole horizon, which let a plan close in to
// contact); a warm start that swerves and keeps more is taken instead, one that keeps less is not.
TEST(LocalPlanner, AppearingAheadTheRowsKeepTheBestWitnessNodeByNode) {
  Fixture f;
  const double m = SetUpMarginStart(&f), a = f.settings.force_max / m, v = 0.03;
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  const double braking = v * v / (2.0 * a);
  rattle::State x0 = rattle::State::Zero();
  x0.segment<3>(rattle::kPos) = f.scenario.start.position;
  x0.segment<3>(rattle::kVel) << v, 0.0, 0.0;
  x0.segment<4>(rattle::kQuat) = f.scenario.start.orientation;
  rattle::Ellipsoid crew;
  crew.name = "crew";
  crew.perceived = false;
  crew.semi_axes << 0.05, 0.05, 0.05;
  // braking ends 3 cm inside the margin, 7 cm clear of contact
  crew.center = x0.segment<3>(rattle::kPos) + Eigen::Vector3d(braking + 0.05 + rho - 0.03, 0.0, 0.0);
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 0.0, x0, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, f.deployed.weights.gamma0, {crew});
  LocalNlp nlp(f.settings, p);
  const double before = nlp.start_violation();
  EXPECT_GT(before, 0.01);  // braking goes into the margin (by ~3 cm: the nodes' discrete braking a little less)
  EXPECT_LT(before, 0.035);
  // Coasting keeps less: not taken.
  nlp.RaiseFloorsTo(Eigen::VectorXd::Zero(nlp.num_variables()));
  EXPECT_EQ(nlp.start_violation(), before);
  // Braking in x and swerving in y at full force keeps more.
  const int n = f.settings.horizon_nodes;
  std::vector<rattle::Input> swerve(n, rattle::Input::Zero());
  double vx = v;
  for (int k = 0; k < n; ++k) {
    swerve[k](0) = -std::min(f.settings.force_max, vx * m / f.settings.dt);
    swerve[k](1) = f.settings.force_max;
    vx += swerve[k](0) / m * f.settings.dt;
  }
  nlp.RaiseFloorsTo(nlp.Scale(swerve));
  EXPECT_LT(nlp.start_violation(), before - 0.005);
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
  ExpectFinite(r);
  EXPECT_GE(r.min_clearance, f.settings.obstacle_margin - 0.03 - 0.0021) << LocalPlanStatusName(r.status) << r.reason;
  std::printf("appearing ahead: %s, min clearance %.4f m (braking keeps %.3f m), violation %.4f m\n",
              LocalPlanStatusName(r.status), r.min_clearance, f.settings.obstacle_margin - 0.03, r.start_violation);
}

// Speeds that survive a grasp: flying toward a wall across the reference, the plan keeps at every node a
// rest point clear of the margin for the robot payload_max heavier braking each axis at brake_force after
// brake_reaction. Without the stopping rows the same plan closes faster than that robot could stop.
TEST(LocalPlanner, AHeavierRobotCouldStopClearOfTheWallAtEveryNode) {
  Fixture f;
  // The FAM's box at nominal (robot.force_limit through the FAM: its least side 0.066 N), so the heavy robot
  // brakes at 0.033 N where the plan may use 0.066 N.
  f.settings.force_max = 0.066;
  f.settings.brake_force = 0.5 * f.settings.force_max;
  rattle::State x0 = rattle::State::Zero();
  const Vector6d x = f.plan.StateAt(20.0);
  x0 << x.head<3>(), Eigen::Vector3d::Zero(), f.scenario.start.orientation, Eigen::Vector3d::Zero();  // at rest
  // Non-informative: the tracking cost alone pulls the robot toward the wall.
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 20.0, x0, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, rattle::Theta::Zero(), {});
  // A wall across the reference's main axis, 0.15 m beyond the margin from the start, short of where the
  // reference ends.
  const Eigen::Vector3d dir = p.ref_position[40] - x0.head<3>();
  int axis = 0;
  dir.cwiseAbs().maxCoeff(&axis);
  const double sign = dir(axis) > 0.0 ? 1.0 : -1.0;
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  rattle::Ellipsoid wall;
  wall.name = "wall";
  wall.semi_axes = Eigen::Vector3d::Constant(3.0);
  wall.semi_axes(axis) = 0.05;
  wall.center = x0.head<3>();
  wall.center(axis) += sign * (0.05 + rho + 0.15);
  ASSERT_LT(sign * (wall.center(axis) - x0(axis)) - 0.05 - rho, sign * (p.ref_position[40](axis) - x0(axis)))
      << "test premise: the wall's margin is short of where the reference ends";
  p.obstacles.push_back(wall);
  const double a = f.settings.brake_force / (p.theta(0) + f.settings.payload_max);
  const auto worst_rest = [&](const LocalPlanResult& r) {
    double worst = 1e300;
    for (const auto& s : r.states) {
      const Eigen::Vector3d v = s.segment<3>(rattle::kVel);
      const Eigen::Vector3d rest =
          s.segment<3>(rattle::kPos) +
          v.cwiseProduct(v.cwiseAbs() / (2.0 * a) + Eigen::Vector3d::Constant(f.settings.brake_reaction));
      worst = std::min(worst, wall.SignedDistance(rest) - rho);
    }
    return worst;
  };
  const auto advance = [&](const LocalPlanResult& r) { return sign * (r.states.back()(axis) - x0(axis)); };
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
  ExpectFinite(r);
  ASSERT_EQ(r.status, LocalPlanStatus::kSolved) << r.reason;
  EXPECT_GE(r.min_clearance, f.settings.obstacle_margin - 1e-3);
  const double with = worst_rest(r);
  // Checked at the nodes; the rows hold to the solver's tolerance.
  EXPECT_GE(with, -1e-3) << "a heavier robot could not stop before the margin";
  LocalPlannerSettings off = f.settings;
  off.brake_force = 0.0;
  const LocalPlanResult b = LocalPlanner(off).Plan(p);
  ASSERT_EQ(b.status, LocalPlanStatus::kSolved) << b.reason;
  const double without = worst_rest(b);
  EXPECT_LT(without, -0.01) << "test premise: without the stopping rows the plan closes faster";
  // Slower, not held: the plan still closes on the wall.
  EXPECT_GT(advance(r), 0.5 * advance(b));
  std::printf(
      "toward a wall: the heavy robot's rest point %.4f m beyond the margin with the stopping rows, %.4f m "
      "without; advance %.3f / %.3f m\n",
      with, without, advance(r), advance(b));
}

// The warm start drawn back toward braking: full force at a wall breaks the stopping rows; the start the
// solver gets (held as it holds inputs) keeps them and breaks nothing more than the push did.
TEST(LocalNlp, AStartFlyingAtAWallIsDrawnBackUntilTheStoppingRowsHold) {
  Fixture f;
  f.settings.force_max = 0.066;
  f.settings.brake_force = 0.033;
  ASSERT_GT(f.settings.input_hold, 1) << "test premise: the deployed solver holds inputs";
  LocalProblem p = f.problem;
  p.x0.segment<3>(rattle::kVel).setZero();
  rattle::Ellipsoid wall;
  wall.name = "wall";
  wall.semi_axes = Eigen::Vector3d(0.05, 3.0, 3.0);
  wall.center = p.x0.segment<3>(rattle::kPos) +
                Eigen::Vector3d(0.05 + f.settings.robot_radius + f.settings.obstacle_margin + 0.2, 0, 0);
  p.obstacles = {wall};
  LocalNlp nlp(f.settings, p);
  Eigen::VectorXd push = Eigen::VectorXd::Zero(nlp.num_variables());
  for (int k = 0; k < f.settings.horizon_nodes; ++k) push(kU * k) = 1.0;  // full force at the wall
  Eigen::VectorXd lo, hi;
  nlp.ConstraintBounds(&lo, &hi);
  const auto violation = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd g;
    nlp.Constraints(x, &g);
    return std::max((lo - g).maxCoeff(), (g - hi).maxCoeff());
  };
  // Held as LocalNlpPart::Start holds it: pairs averaged (the push is constant, so unchanged).
  const double pushed = violation(push);
  ASSERT_GT(pushed, 0.05) << "test premise: the push breaks a row";
  const Eigen::VectorXd start = nlp.WithinStoppingRows(push);
  const double left = violation(start);  // the rollout of start is now in nlp.states()
  const double a = f.settings.brake_force / (p.theta(0) + f.settings.payload_max);
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  for (std::size_t k = 1; k < nlp.states().size(); ++k) {
    const Eigen::Vector3d r = nlp.states()[k].segment<3>(kZr), v = nlp.states()[k].segment<3>(kZv);
    const Eigen::Vector3d rest =
        r + v.cwiseProduct(v.cwiseAbs() / (2.0 * a) + Eigen::Vector3d::Constant(f.settings.brake_reaction));
    EXPECT_GE(wall.SignedDistance(rest) - rho, -1e-9) << "node " << k << ": the heavy robot could not stop";
  }
  EXPECT_LT(left, 1e-3) << "the other rows: no more than a trace of the push's violation";
  EXPECT_GT(start(0), 0.0) << "drawn back, not replaced: it still pushes at the wall";
  EXPECT_LT(start(0), 1.0);
  for (int k = 0; k < f.settings.horizon_nodes; ++k) {
    EXPECT_NEAR(start(kU * k + 3), push(kU * k + 3), 1e-12) << "torques are left alone";
  }
  std::printf("a push at a wall: violation %.3f m; drawn back to %.3f of it, violation %.2g\n", pushed, start(0), left);
}

// With the stopping rows off (brake_force 0) none is built, however fast the start: a 0.12 m/s start made
// rows with a braking of 1e-9 m/s^2 and a Hessian written past its scratch.
TEST(LocalPlanner, NoStoppingRowsWhenBrakeForceIsZeroEvenFromAFastStart) {
  Fixture f;
  LocalPlannerSettings off = f.settings;
  off.brake_force = 0.0;
  LocalProblem p = f.problem;
  p.x0.segment<3>(rattle::kVel) = Eigen::Vector3d(0.12, 0.0, 0.0);
  LocalNlp with_rows(f.settings, p), without(off, p);
  EXPECT_LT(without.num_constraints(), with_rows.num_constraints()) << "test premise: the rows exist when on";
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(without.num_variables(), 0.1);
  Eigen::VectorXd g, values;
  without.Constraints(x, &g);
  EXPECT_TRUE(g.allFinite());
  const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(without.num_constraints(), -1.0);
  without.HessianValues(x, 1.0, lambda, &values, off.input_hold);
  EXPECT_TRUE(values.allFinite());
  const LocalPlanResult r = LocalPlanner(off).Plan(p);
  ExpectFinite(r);
}

TEST(LocalPlanner, InfeasibleStartInsideAnObstacleBrakesFlagged) {
  Fixture f;
  f.problem.x0.segment<3>(rattle::kPos) = f.scenario.obstacles[0].center;
  f.problem.x0.segment<3>(rattle::kVel) << 0.03, 0.0, 0.0;
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(f.problem);
  EXPECT_EQ(r.status, LocalPlanStatus::kFallbackBrake);
  EXPECT_TRUE(r.fallback);
  EXPECT_NE(r.reason.find("infeasible start"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("wall_a"), std::string::npos) << r.reason;
  ExpectFinite(r);
  EXPECT_LT(r.states.back().segment<3>(rattle::kVel).norm(), 1e-9);  // braked to rest
}

// A start inside the obstacle margin but clear of the obstacle (tracking error; a plan braked to rest
// there) — seen in a hand-over run: at rest 1.6 mm inside wall_a's margin, every replan was
// Infeasible_Problem_Detected and the robot braked in place for 350 s. The rows start from where the
// robot can be held, the solve succeeds, says so, and the plan does not close in on the wall.
TEST(LocalPlanner, StartInsideTheMarginIsSolvedAndReported) {
  Fixture f;
  f.settings.obstacle_margin = 0.05;  // the base margin plus a tube's, as the node flies it
  const rattle::Ellipsoid& wall = f.scenario.obstacles[0];
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  for (const double approach : {0.0, 0.02}) {  // at rest; closing in on the wall at 2 cm/s
    rattle::State x0 = rattle::State::Zero();
    x0.segment<3>(rattle::kPos) = wall.center + Eigen::Vector3d(wall.semi_axes.x() + rho - 0.0016, 0.0, 0.0);
    x0.segment<3>(rattle::kVel) << -approach, 0.0, 0.0;
    x0.segment<4>(rattle::kQuat) = f.scenario.start.orientation;
    const double start_clearance = wall.SphereDistance(x0.head<3>(), f.settings.robot_radius);
    ASSERT_GT(start_clearance, 0.0) << "test premise: clear of the wall";
    ASSERT_LT(start_clearance, f.settings.obstacle_margin) << "test premise: inside the margin";
    LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 30.0, x0, f.scenario.robot.estimate,
                                      f.scenario.robot.sigma, f.deployed.weights.gamma0, f.scenario.obstacles);
    {
      LocalNlp nlp(f.settings, p);
      EXPECT_GT(nlp.start_violation(), 0.0015);
    }
    const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
    ExpectFinite(r);
    EXPECT_FALSE(r.fallback) << r.reason;
    EXPECT_GT(r.start_violation, 0.0015);
    // Braking from 2 cm/s at 0.15 N on 15 kg takes 2 cm: the plan may close in by no more than that.
    const double braking = approach * approach / (2.0 * f.settings.force_max / p.theta(0));
    EXPECT_GT(r.min_clearance, start_clearance - braking - 0.0021) << "approach " << approach;
    if (approach == 0.0) {
      EXPECT_GE(r.min_clearance, start_clearance - 0.0021);
    }
    std::printf("start %.4f m from the wall (approach %.2f m/s): %s, min clearance %.4f m, violation %.4f m\n",
                start_clearance, approach, LocalPlanStatusName(r.status), r.min_clearance, r.start_violation);
  }
  // A start clear of the margin is not relaxed.
  LocalNlp clear(f.settings, f.problem);
  EXPECT_EQ(clear.start_violation(), 0.0);
}

// A perceived obstacle (the robot sees it in its navigation frame) keeps the margin less perceived_relief: a
// start between the two margins is inside a map obstacle's margin (relaxed), not a perceived one's; the
// rows' value at the start differs by the relief.
TEST(LocalPlanner, PerceivedObstacleKeepsTheSmallerMargin) {
  Fixture f;
  f.settings.obstacle_margin = 0.08;
  f.settings.perceived_relief = 0.05;
  rattle::Ellipsoid wall = f.scenario.obstacles[0];
  rattle::State x0 = rattle::State::Zero();
  // 4 cm beyond contact: inside the 8 cm margin, outside the perceived 3 cm
  x0.segment<3>(rattle::kPos) =
      wall.center + Eigen::Vector3d(wall.semi_axes.x() + f.settings.robot_radius + 0.04, 0.0, 0.0);
  x0.segment<4>(rattle::kQuat) = f.scenario.start.orientation;
  for (const bool perceived : {false, true}) {
    wall.perceived = perceived;
    LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 30.0, x0, f.scenario.robot.estimate,
                                      f.scenario.robot.sigma, f.deployed.weights.gamma0, {wall});
    LocalNlp nlp(f.settings, p);
    if (perceived) {
      EXPECT_EQ(nlp.start_violation(), 0.0);
    } else {
      EXPECT_NEAR(nlp.start_violation(), 0.04, 1e-6);
    }
    Eigen::VectorXd g;
    nlp.Constraints(Eigen::VectorXd::Zero(nlp.num_variables()), &g);
    ASSERT_GT(g.size(), 0);
    // node 1's first row is the wall's: clearance less the margin it keeps
    EXPECT_NEAR(g(0), 0.04 - (perceived ? 0.03 : 0.08), 2e-3) << perceived;
  }
}

// Found in a slalom draw: the tube's force bound collapsed (the mass estimate jumped to 18 kg), the
// straight stopping line from 3 cm/s ran 1.6 m, through a wall, and relaxing the wall's rows to it let the
// plan fly 6 cm into the wall. The relaxation stops at contact: the plan never goes into the obstacle
// (here it cannot stop before the margin: it is solved within it, or flagged and braked).
TEST(LocalPlanner, AStartThatCannotStopIsNeverPlannedIntoContact) {
  Fixture f;
  f.settings.obstacle_margin = 0.05;
  f.settings.force_max = 0.005;
  const rattle::Ellipsoid& wall = f.scenario.obstacles[0];
  const double rho = f.settings.robot_radius + f.settings.obstacle_margin;
  rattle::State x0 = rattle::State::Zero();
  x0.segment<3>(rattle::kPos) = wall.center + Eigen::Vector3d(wall.semi_axes.x() + rho + 0.02, 0.0, 0.0);
  x0.segment<3>(rattle::kVel) << -0.03, 0.0, 0.0;  // 7 cm from contact, stopping takes 1.4 m at 15 kg
  x0.segment<4>(rattle::kQuat) = f.scenario.start.orientation;
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 30.0, x0, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, f.deployed.weights.gamma0, f.scenario.obstacles);
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
  ExpectFinite(r);
  if (!r.fallback) {
    EXPECT_GE(r.min_clearance, -0.0021) << LocalPlanStatusName(r.status) << ": " << r.reason;
  }
  std::printf("cannot stop: %s, min clearance %.4f m, violation %.4f m\n", LocalPlanStatusName(r.status),
              r.min_clearance, r.start_violation);
}

TEST(LocalPlanner, HorizonThroughAnObstacleIsRoutedAroundOrFlagged) {
  Fixture f;
  // Mid-plan, moving: an obstacle dropped on the reference 9 s ahead.
  rattle::State x0 = rattle::State::Zero();
  const Vector6d x = f.plan.StateAt(20.0);
  x0 << x, f.scenario.start.orientation, Eigen::Vector3d::Zero();
  LocalProblem p = MakeLocalProblem(f.settings, f.scenario, f.plan, 20.0, x0, f.scenario.robot.estimate,
                                    f.scenario.robot.sigma, f.deployed.weights.gamma0, f.scenario.obstacles);
  rattle::Ellipsoid o;
  o.name = "astronaut";
  o.center = p.ref_position[30];
  o.semi_axes = Eigen::Vector3d::Constant(0.05);
  ASSERT_GT(o.SphereDistance(x0.head<3>(), f.settings.robot_radius), 0.0) << "test premise: start clear";
  p.obstacles.push_back(o);
  const LocalPlanResult r = LocalPlanner(f.settings).Plan(p);
  ExpectFinite(r);
  std::printf("through an obstacle: %s (%s), min clearance %.3f m\n", LocalPlanStatusName(r.status), r.reason.c_str(),
              r.min_clearance);
  EXPECT_GT(r.min_clearance, 0.0) << "plan passes through the obstacle";
  if (r.status != LocalPlanStatus::kSolved) {
    EXPECT_TRUE(r.fallback);
  }

  // The same horizon when the solver fails: the previous plan's remainder would fly into the
  // obstacle, so it is not used; the flagged fallback brakes clear of it.
  LocalPlannerSettings failing = f.settings;
  failing.max_iterations = 1;
  LocalProblem q = p;
  const Eigen::Vector3d towards = (o.center - x0.head<3>()).normalized();
  rattle::Input push = rattle::Input::Zero();
  push.head<3>() = 0.1 * towards;
  q.previous_inputs.assign(40, push);
  {
    LocalNlp premise(failing, q);
    premise.Objective(premise.Scale(q.previous_inputs));
    double closest = 1e300;
    for (const auto& z : premise.states())
      closest = std::min(closest, o.SphereDistance(z.segment<3>(kZr), failing.robot_radius));
    ASSERT_LT(closest, 0.0) << "test premise: the previous plan must hit the obstacle";
  }
  const LocalPlanResult b = LocalPlanner(failing).Plan(q);
  ExpectFinite(b);
  EXPECT_EQ(b.status, LocalPlanStatus::kFallbackBrake) << b.reason;
  EXPECT_TRUE(b.fallback);
  EXPECT_GT(b.min_clearance, 0.0);
  std::printf("through an obstacle, solver failing: %s (%s)\n", LocalPlanStatusName(b.status), b.reason.c_str());
}

TEST(LocalPlanner, ForcedSolverFailureGivesAFlaggedFiniteFallback) {
  Fixture f;
  f.settings.max_iterations = 1;  // Ipopt cannot converge in one iteration
  const LocalPlanner planner(f.settings);
  LocalPlanResult r = planner.Plan(f.problem);
  EXPECT_EQ(r.status, LocalPlanStatus::kFallbackBrake) << r.reason;
  EXPECT_TRUE(r.fallback);
  EXPECT_NE(r.reason.find("Maximum_Iterations_Exceeded"), std::string::npos) << r.reason;
  ExpectFinite(r);
  // With a previous plan available (and still collision-free), its remainder is used instead.
  f.problem.previous_inputs.assign(40, rattle::Input::Zero());
  r = planner.Plan(f.problem);
  EXPECT_EQ(r.status, LocalPlanStatus::kFallbackPrevious) << r.reason;
  EXPECT_TRUE(r.fallback);
  ExpectFinite(r);
}

// Plans start ahead on the plan being flown (at a node), from the current state when the robot is off
// it or there is none, and from the rested end point when the flown plan ends before the lead.
TEST(LocalReference, PlanStartAheadOnThePlanBeingFlown) {
  std::vector<rattle::State> plan(41, rattle::State::Zero());
  for (int k = 0; k <= 40; ++k) {
    plan[k](rattle::kPos) = 0.01 * k;
    plan[k](rattle::kVel) = 0.01 / 0.3;
    plan[k](rattle::kQuat + 3) = 1.0;
  }
  rattle::State now = plan[33];
  now(rattle::kPos) += 0.01;  // 1 cm off the plan
  PlanStart s = ChoosePlanStart(plan, 100.0, 0.3, 100.0 + 9.9, now, 2.1, 0.05);
  EXPECT_TRUE(s.predicted);
  EXPECT_NEAR(s.t0, 112.0, 1e-9);  // node 40 = the plan's end
  EXPECT_EQ(s.elapsed_nodes, 40);
  EXPECT_NEAR(s.x0(rattle::kPos), 0.40, 1e-12);
  s = ChoosePlanStart(plan, 100.0, 0.3, 100.0 + 3.0, plan[10], 2.1, 0.05);  // mid-plan: t0 on node 17
  EXPECT_NEAR(s.t0, 100.0 + 17 * 0.3, 1e-9);
  EXPECT_EQ(s.elapsed_nodes, 17);
  now(rattle::kPos) += 0.2;  // 21 cm off: plan from the current state, now
  s = ChoosePlanStart(plan, 100.0, 0.3, 109.9, now, 2.1, 0.05);
  EXPECT_FALSE(s.predicted);
  EXPECT_DOUBLE_EQ(s.t0, 109.9);
  EXPECT_EQ(s.x0, now);
  s = ChoosePlanStart({}, 0.0, 0.3, 5.0, now, 2.1, 0.05);  // no plan yet
  EXPECT_FALSE(s.predicted);
  EXPECT_DOUBLE_EQ(s.t0, 5.0);
  rattle::State rest = plan[40];
  s = ChoosePlanStart(plan, 100.0, 0.3, 113.0, rest, 2.1, 0.05);  // the flown plan ended at 112
  EXPECT_TRUE(s.predicted);
  EXPECT_NEAR(s.t0, 115.1, 1e-9);
  EXPECT_DOUBLE_EQ(s.x0(rattle::kVel), 0.0);
  EXPECT_NEAR(s.x0(rattle::kPos), 0.40, 1e-12);
}

TEST(LocalPlanner, InvalidInputGivesNoPlan) {
  Fixture f;
  f.problem.x0(0) = std::nan("");
  LocalPlanResult r = LocalPlanner(f.settings).Plan(f.problem);
  EXPECT_EQ(r.status, LocalPlanStatus::kInvalidInput);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.states.empty());
  f = Fixture();
  f.problem.theta(0) = -1.0;
  r = LocalPlanner(f.settings).Plan(f.problem);
  EXPECT_EQ(r.status, LocalPlanStatus::kInvalidInput);
  EXPECT_NE(r.reason.find("estimate"), std::string::npos);
}

}  // namespace
}  // namespace rattle_planner
