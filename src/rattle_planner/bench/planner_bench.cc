// global_planner / global_planner_ompl_*: the default scenario's start-to-goal problem with the prior
// mass estimate, solved for many seeds with the 1 s limit, by RATTLE's planner and by OMPL's SST,
// KPIECE1 and control RRT (GlobalAlgorithm). A plan counts as a success only when it also passes the
// independent dense verification. local_planner: see RunLocal.
// Usage: see main().
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "rattle_core/bench.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/global_planner.h"
#include "rattle_planner/local_planner.h"
#include "rattle_planner/local_reference.h"
#include "rattle_planner/node_settings.h"
#include "rattle_planner/plan_verification.h"
#include "rattle_planner_fixtures/start_problem.h"

namespace {

// The nodes' settings: a shipped config file through the node's loader, with the scenario.
YAML::Node ConfigParams(const std::string& config, const std::string& scenario) {
  YAML::Node params = YAML::LoadFile(config);
  if (params.IsNull()) params = YAML::Node(YAML::NodeType::Map);
  params["scenario"] = scenario;
  return params;
}

rattle::BenchStats RunGlobal(const rattle_planner::GlobalPlannerNodeSettings& deployed,
                             rattle_planner::GlobalAlgorithm algorithm, int plans) {
  const rattle::Scenario& scenario = deployed.scenario;
  rattle_planner::GlobalPlannerSettings settings = deployed.planner;
  settings.algorithm = algorithm;
  const rattle_planner::GlobalPlanner planner(settings);
  rattle_planner::GlobalProblem problem = rattle_planner::StartGlobalProblem(scenario);
  std::vector<double> times_ms;
  int successes = 0;
  double cost = 0.0, duration = 0.0, iterations = 0.0, min_clearance = 1e300;
  for (int seed = 1; seed <= plans; ++seed) {
    problem.seed = static_cast<unsigned int>(seed);
    const auto result = planner.Plan(problem);
    times_ms.push_back(1e3 * result.solve_time_s);
    iterations += result.iterations;
    if (!result.ok()) continue;
    const auto check = rattle_planner::VerifyGlobalPlan(result.plan, problem.obstacles, scenario.robot.radius,
                                                        problem.bounds, settings.max_speed);
    if (!check.ok) {
      std::fprintf(stderr, "seed %d: plan failed verification: %s\n", seed, check.reason.c_str());
      continue;
    }
    ++successes;
    cost += result.plan.PathLength();
    duration += result.plan.Duration();
    min_clearance = std::min(min_clearance, check.min_clearance);
  }
  rattle::BenchStats stats = rattle::Summarize(times_ms);
  stats.extra["success_rate"] = static_cast<double>(successes) / plans;
  stats.extra["path_cost"] = successes ? cost / successes : 0.0;  // mean path length [m]
  stats.extra["plan_duration_s"] = successes ? duration / successes : 0.0;
  stats.extra["iterations"] = iterations / plans;
  stats.extra["min_clearance_m"] = successes ? min_clearance : 0.0;
  return stats;
}

// global_planner_retries_*: the same problems with a budget cut to `budget` of the deployed one (a
// stand-in for a loaded machine, iteration-limited so the figures do not depend on the load), solved
// once and with the node's retries: new seed only (growth 1) or new seed and a grown budget.
rattle::BenchStats RunRetries(const rattle_planner::GlobalPlannerNodeSettings& deployed, double budget, double growth,
                              int plans) {
  rattle_planner::GlobalPlannerSettings settings = deployed.planner;
  settings.max_iterations = std::max(1, static_cast<int>(budget * settings.max_iterations));
  settings.time_limit = 1e3;
  const rattle_planner::GlobalPlanner planner(settings);
  rattle_planner::GlobalProblem problem = rattle_planner::StartGlobalProblem(deployed.scenario);
  rattle_planner::GlobalRetrySettings retry = deployed.retry;
  retry.budget_growth = growth;
  std::vector<double> times_ms;
  int first = 0, successes = 0, attempts_sum = 0;
  for (int seed = 1; seed <= plans; ++seed) {
    problem.seed = static_cast<unsigned int>(seed);
    int attempts = 0;
    double total = 0.0;
    const auto result = rattle_planner::PlanWithRetries(planner, problem, retry, false, nullptr, &attempts, &total);
    times_ms.push_back(1e3 * total);
    attempts_sum += attempts;
    if (!result.ok()) continue;
    first += attempts == 1;
    const auto check = rattle_planner::VerifyGlobalPlan(result.plan, problem.obstacles, deployed.scenario.robot.radius,
                                                        problem.bounds, settings.max_speed);
    successes += check.ok;
  }
  rattle::BenchStats stats = rattle::Summarize(times_ms);
  stats.extra["first_attempt_success_rate"] = static_cast<double>(first) / plans;
  stats.extra["success_rate"] = static_cast<double>(successes) / plans;
  stats.extra["attempts_mean"] = static_cast<double>(attempts_sum) / plans;
  stats.extra["budget_iterations"] = settings.max_iterations;
  return stats;
}

// The local planner's problems along the default scenario's global plans (8 seeds, start at rest, prior
// estimate, Gamma = Gamma_0), one every replan period, planned as the node plans them.
struct LocalBench {
  std::vector<double> times_ms;
  int solved = 0, total = 0, time_limit_fallbacks = 0;
  double iterations = 0.0;
  void Add(const rattle_planner::LocalPlanResult& r) {
    times_ms.push_back(1e3 * r.solve_time_s);
    ++total;
    solved += r.status == rattle_planner::LocalPlanStatus::kSolved;
    time_limit_fallbacks += r.time_limited;
    iterations += r.iterations;
  }
  rattle::BenchStats Stats() const {
    rattle::BenchStats stats = rattle::Summarize(times_ms);
    stats.extra["solved_rate"] = total ? static_cast<double>(solved) / total : 0.0;
    stats.extra["time_limit_fallbacks"] = time_limit_fallbacks;
    stats.extra["iterations"] = total ? iterations / total : 0.0;
    return stats;
  }
};

// The local planner's peer settings: the deployed ones as one NLP, an input per node, monotone barrier.
rattle_planner::LocalPlannerSettings WholeNlpSettings(rattle_planner::LocalPlannerSettings s) {
  s.decoupled = false;
  s.input_hold = 1;
  s.mu_strategy = "monotone";
  s.solver = "ipopt";
  return s;
}

// Ours / a peer on the same fixed problems: p50 and p95 time, and the information term's ratios.
rattle::BenchStats PeerRatio(const rattle::BenchStats& ours, const rattle::BenchStats& peer, const std::string& name,
                             std::vector<double>* info_ratios) {
  rattle::BenchStats ratio;
  ratio.timing = false;
  ratio.extra["p50_over_" + name + "_p50"] = ours.p50_ms / peer.p50_ms;
  ratio.extra["p95_over_" + name + "_p95"] = ours.p95_ms / peer.p95_ms;
  if (!info_ratios->empty()) {
    std::sort(info_ratios->begin(), info_ratios->end());
    ratio.extra["info_cost_ratio_max"] = info_ratios->back();
    ratio.extra["info_cost_ratio_p50"] = rattle::Quantile(*info_ratios, 0.5);
    ratio.extra["info_cost_ratio_min"] = info_ratios->front();
  }
  return ratio;
}

// local_planner: each plan from the previous plan's state a replan period in (the robot flew it exactly),
// warm-started from that plan's remainder, as the node does. local_planner_fixed: problems that do not
// depend on the planner (the global plan's state every horizon, cruise attitude, at rest in
// rotation), so that two planners can be compared on them: each problem's information term (the
// weighted variance the plan leaves, sum_i Gamma_i kappa_i [(F + P)^-1]_ii: lower is more information)
// and Fisher information are written to PROBLEMS.json and, with a REFERENCE.json of the same form,
// compared with the reference planner's (info_cost_ratio_*: ours / reference, where the reference
// solved; <= 1 is at least as informative).
std::map<std::string, rattle::BenchStats> RunLocal(const rattle_planner::LocalPlannerNodeSettings& deployed,
                                                   const rattle_planner::GlobalPlannerNodeSettings& deployed_global,
                                                   const std::string& problems_path,
                                                   const std::string& reference_path) {
  const rattle::Scenario& scenario = deployed.scenario;
  const rattle_planner::LocalPlannerSettings& settings = deployed.planner;
  const rattle::Theta gamma0 = deployed.weights.gamma0;
  const rattle_planner::LocalPlanner planner(settings);
  // The global plans the local problems follow are made with the steer of 077f240 (every candidate
  // checked), so that they, and with them the fixed problems, are those of the reference file.
  rattle_planner::GlobalPlannerSettings reference_global = deployed_global.planner;
  reference_global.steer_checked_candidates = 0;
  const rattle_planner::GlobalPlanner global(reference_global);
  rattle_planner::GlobalProblem g = rattle_planner::StartGlobalProblem(scenario);
  const double horizon = settings.horizon_nodes * settings.dt;
  const int elapsed = static_cast<int>(std::lround(deployed.replan_period / settings.dt));
  // The peer on the fixed problems, in the same run: the same NLP as one whole problem with an input per
  // node and the monotone barrier (the formulation of 077f240, with today's warm start).
  const rattle_planner::LocalPlanner whole(WholeNlpSettings(settings));
  // And the deployed NLP solved by Ipopt, to compare the solvers on the same formulation.
  rattle_planner::LocalPlannerSettings ipopt_settings = settings;
  ipopt_settings.solver = "ipopt";
  const rattle_planner::LocalPlanner by_ipopt(ipopt_settings);
  LocalBench chain, fixed, fixed_whole, fixed_ipopt;
  std::vector<double> info_ratio_whole, info_ratio_ipopt;
  YAML::Node problems(YAML::NodeType::Sequence);
  for (unsigned int seed = 1; seed <= 8; ++seed) {
    g.seed = seed;
    const auto plan = global.Plan(g);
    if (!plan.ok()) continue;
    rattle::State x0 = rattle::State::Zero();
    x0.segment<3>(rattle::kPos) = scenario.start.position;
    x0.segment<4>(rattle::kQuat) = scenario.start.orientation;
    std::vector<rattle::Input> previous;
    for (double t = 0.0; t < plan.plan.Duration() + horizon; t += elapsed * settings.dt) {
      auto problem = rattle_planner::MakeLocalProblem(settings, scenario, plan.plan, t, x0, scenario.robot.estimate,
                                                      scenario.robot.sigma, gamma0, scenario.obstacles);
      problem.initial_inputs = rattle_planner::ShiftedInputs(previous, elapsed);
      problem.previous_inputs = problem.initial_inputs;
      const auto r = planner.Plan(problem);
      chain.Add(r);
      if (!r.ok()) break;
      previous = r.inputs;
      x0 = r.states[std::min<std::size_t>(elapsed, r.states.size() - 1)];
    }
    // One problem per horizon (12 s), whatever the node's replan period: the reference file's problems.
    for (double t = 0.0; t < plan.plan.Duration() + horizon; t += horizon) {
      rattle::State start = rattle::State::Zero();
      start.head<6>() = plan.plan.StateAt(std::min(t, plan.plan.Duration()));
      start.segment<4>(rattle::kQuat) = scenario.start.orientation;
      const auto problem =
          rattle_planner::MakeLocalProblem(settings, scenario, plan.plan, t, start, scenario.robot.estimate,
                                           scenario.robot.sigma, gamma0, scenario.obstacles);
      const auto r = planner.Plan(problem);
      fixed.Add(r);
      const auto w = whole.Plan(problem);
      fixed_whole.Add(w);
      if (r.status == rattle_planner::LocalPlanStatus::kSolved &&
          w.status == rattle_planner::LocalPlanStatus::kSolved && w.info_cost > 0.0) {
        info_ratio_whole.push_back(r.info_cost / w.info_cost);
      }
      const auto i = by_ipopt.Plan(problem);
      fixed_ipopt.Add(i);
      if (r.status == rattle_planner::LocalPlanStatus::kSolved &&
          i.status == rattle_planner::LocalPlanStatus::kSolved && i.info_cost > 0.0) {
        info_ratio_ipopt.push_back(r.info_cost / i.info_cost);
      }
      YAML::Node entry;
      entry["seed"] = seed;
      entry["t"] = t;
      entry["solved"] = r.status == rattle_planner::LocalPlanStatus::kSolved;
      entry["info_cost"] = r.info_cost;
      for (int i = 0; i < 4; ++i) entry["fim"].push_back(r.fim_diag(i));
      entry["iterations"] = r.iterations;
      entry["solve_ms"] = 1e3 * r.solve_time_s;
      problems.push_back(entry);
    }
  }
  std::map<std::string, rattle::BenchStats> out;
  out["local_planner"] = chain.Stats();
  rattle::BenchStats& stats = out["local_planner"];
  out["local_planner_fixed"] = fixed.Stats();
  out["local_planner_fixed_whole_nlp"] = fixed_whole.Stats();
  out["local_planner_vs_whole_nlp"] =
      PeerRatio(out["local_planner_fixed"], out["local_planner_fixed_whole_nlp"], "whole_nlp", &info_ratio_whole);
  out["local_planner_fixed_ipopt"] = fixed_ipopt.Stats();
  out["local_planner_vs_ipopt"] =
      PeerRatio(out["local_planner_fixed"], out["local_planner_fixed_ipopt"], "ipopt", &info_ratio_ipopt);
  {
    std::ofstream f(problems_path);
    f << problems << "\n";
  }
  if (!reference_path.empty()) {
    const YAML::Node reference = YAML::LoadFile(reference_path);
    std::vector<double> ratios;
    int above = 0;
    for (std::size_t i = 0; i < problems.size() && i < reference.size(); ++i) {
      const YAML::Node a = problems[i], b = reference[i];
      if (a["seed"].as<int>() != b["seed"].as<int>() || a["t"].as<double>() != b["t"].as<double>()) {
        std::fprintf(stderr, "local_planner_fixed: %s does not hold the same problems\n", reference_path.c_str());
        ratios.clear();
        break;
      }
      if (!b["solved"].as<bool>() || !(b["info_cost"].as<double>() > 0.0)) continue;
      ratios.push_back(a["info_cost"].as<double>() / b["info_cost"].as<double>());
      above += ratios.back() > 1.1;
    }
    if (!ratios.empty()) {
      std::sort(ratios.begin(), ratios.end());
      rattle::BenchStats& f = out["local_planner_fixed"];
      f.extra["info_cost_ratio_max"] = ratios.back();
      f.extra["info_cost_ratio_p50"] = rattle::Quantile(ratios, 0.5);
      f.extra["info_cost_ratio_min"] = ratios.front();
      f.extra["info_cost_compared"] = static_cast<double>(ratios.size());
      f.extra["info_cost_ratio_above_1_1"] = above;
    }
  }

  // Information gain, informative (Gamma_0) over non-informative (Gamma = 0), on two fixed problems:
  // the first horizon (cruise attitude held: the plain plan gathers no inertia information at all)
  // and the final horizon (both plans turn 90 degrees to the goal attitude).
  rattle_planner::LocalProblem start;
  rattle_planner::GlobalPlan plan;
  if (rattle_planner::MakeStartProblem(scenario, settings, gamma0, &start, &plan)) {
    const char* names[4] = {"m", "ixx", "iyy", "izz"};
    rattle_planner::LocalProblem plain = start;
    plain.gamma.setZero();
    const auto a = planner.Plan(start), b = planner.Plan(plain);
    const double t_final = std::max(0.0, plan.Duration() - horizon + 2.0);
    const rattle::Theta theta = scenario.robot.estimate;
    rattle::State x0 = rattle::State::Zero();
    x0.head<6>() = plan.StateAt(t_final);
    x0.segment<4>(rattle::kQuat) = scenario.start.orientation;
    auto last = rattle_planner::MakeLocalProblem(settings, scenario, plan, t_final, x0, theta, scenario.robot.sigma,
                                                 gamma0, scenario.obstacles);
    auto last_plain = last;
    last_plain.gamma.setZero();
    const auto c = planner.Plan(last), d = planner.Plan(last_plain);
    for (int i = 0; i < 4; ++i) {
      stats.extra[std::string("fim_start_informative_") + names[i]] = a.fim_diag(i);
      stats.extra[std::string("fim_start_plain_") + names[i]] = b.fim_diag(i);
      stats.extra[std::string("fim_final_informative_") + names[i]] = c.fim_diag(i);
      stats.extra[std::string("fim_final_plain_") + names[i]] = d.fim_diag(i);
      // A ratio only where the plain plan has information to compare with (numerically zero:
      // below a millionth of the prior's; JSON has no infinity either).
      const double negligible = 1e-6 / (scenario.robot.sigma(i) * scenario.robot.sigma(i));
      if (d.fim_diag(i) > negligible)
        stats.extra[std::string("info_gain_ratio_final_") + names[i]] = c.fim_diag(i) / d.fim_diag(i);
    }
    stats.extra["info_gain_ratio_start_m"] = a.fim_diag(0) / b.fim_diag(0);
    // For rotation about z alone d omega_z / d Izz = -omega_z / Izz, so F_zz ~ sum omega_z^2: no plan
    // under |omega| <= max_rate can beat the plain final-horizon plan by more than this factor.
    double plain_wz2 = 0.0;
    for (std::size_t k = 1; k < d.states.size(); ++k)
      plain_wz2 += d.states[k](rattle::kOmega + 2) * d.states[k](rattle::kOmega + 2);
    if (plain_wz2 > 0.0) {
      stats.extra["info_gain_bound_final_izz"] =
          settings.horizon_nodes * settings.max_rate * settings.max_rate / plain_wz2;
    }
    stats.extra["start_end_error_informative_m"] = a.end_error;
    stats.extra["start_end_error_plain_m"] = b.end_error;
  }
  return out;
}

// RATTLE's global planner and OMPL's planners as peers on the same problems, ours / the best peer, and the
// retries.
void RunGlobalBench(const rattle_planner::GlobalPlannerNodeSettings& global, int plans,
                    std::map<std::string, rattle::BenchStats>* results) {
  (*results)["global_planner"] = RunGlobal(global, rattle_planner::GlobalAlgorithm::kRrt, plans);
  const std::pair<const char*, rattle_planner::GlobalAlgorithm> peers[] = {
      {"global_planner_ompl_sst", rattle_planner::GlobalAlgorithm::kSst},
      {"global_planner_ompl_kpiece1", rattle_planner::GlobalAlgorithm::kKpiece},
      {"global_planner_ompl_control_rrt", rattle_planner::GlobalAlgorithm::kControlRrt}};
  std::string best_peer;
  for (const auto& peer : peers) {
    (*results)[peer.first] = RunGlobal(global, peer.second, plans);
    if (best_peer.empty() || (*results)[peer.first].p50_ms < (*results)[best_peer].p50_ms) best_peer = peer.first;
  }
  {
    rattle::BenchStats ratio;
    ratio.timing = false;
    ratio.extra["p50_over_best_peer_p50"] = (*results)["global_planner"].p50_ms / (*results)[best_peer].p50_ms;
    ratio.extra["p95_over_best_peer_p95"] = (*results)["global_planner"].p95_ms / (*results)[best_peer].p95_ms;
    std::printf("global planner: best OMPL peer by p50 is %s\n", best_peer.c_str());
    (*results)["global_planner_vs_peers"] = ratio;
  }
  (*results)["global_planner_retries_seed_only"] = RunRetries(global, 0.03, 1.0, plans);
  (*results)["global_planner_retries_grown"] = RunRetries(global, 0.03, global.retry.budget_growth, plans);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6 && argc != 7) {
    std::fprintf(stderr,
                 "usage: rattle_planner_bench OUT.json SCENARIO.yaml PLANS GLOBAL_CONFIG.yaml LOCAL_CONFIG.yaml "
                 "[LOCAL_REFERENCE.json]\n"
                 "  (PLANS: global planner problems, 0 for the local planner alone; the configs are\n"
                 "  rattle_planner's shipped config/global_planner.yaml, local_planner.yaml;\n"
                 "  the local planner's fixed problems are written to OUT_local_problems.json and compared\n"
                 "  with LOCAL_REFERENCE.json, a file of that form)\n");
    return 2;
  }
  const int plans = std::atoi(argv[3]);
  const auto global =
      rattle_planner::LoadGlobalPlannerNodeSettings(ConfigParams(argv[4], argv[2]), std::string(argv[4]) + ": ");
  const auto local =
      rattle_planner::LoadLocalPlannerNodeSettings(ConfigParams(argv[5], argv[2]), std::string(argv[5]) + ": ");
  std::map<std::string, rattle::BenchStats> results;
  if (plans > 0) RunGlobalBench(global, plans, &results);  // PLANS 0: the local planner only
  std::string problems_path = argv[1];
  if (problems_path.size() > 5 && problems_path.substr(problems_path.size() - 5) == ".json")
    problems_path.resize(problems_path.size() - 5);
  problems_path += "_local_problems.json";
  for (const auto& kv : RunLocal(local, global, problems_path, argc == 7 ? argv[6] : "")) results[kv.first] = kv.second;
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
