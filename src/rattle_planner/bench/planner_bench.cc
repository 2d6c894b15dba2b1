// global_planner / global_planner_ompl_sst: the default scenario's start-to-goal problem with the
// prior mass estimate, solved for many seeds with the 1 s limit. A plan counts as a success only
// when it also passes the independent dense verification.
// Usage: rattle_planner_bench OUT.json SCENARIO.yaml [PLANS]
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "rattle_core/bench.h"
#include "rattle_core/scenario.h"
#include "rattle_planner/global_planner.h"
#include "rattle_planner/plan_verification.h"

namespace {

rattle::BenchStats RunGlobal(const rattle::Scenario& scenario, rattle_planner::GlobalAlgorithm algorithm, int plans) {
  rattle_planner::GlobalPlannerSettings settings = rattle_planner::GlobalSettingsFromScenario(scenario);
  settings.algorithm = algorithm;
  const rattle_planner::GlobalPlanner planner(settings);
  rattle_planner::GlobalProblem problem;
  problem.start.head<3>() = scenario.start.position;
  problem.goal = scenario.goal.position;
  problem.bounds = scenario.bounds;
  problem.obstacles = scenario.obstacles;
  problem.mass = scenario.robot.estimate(0);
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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: rattle_planner_bench OUT.json SCENARIO.yaml [PLANS]\n");
    return 2;
  }
  const rattle::Scenario scenario = rattle::LoadScenarioFile(argv[2]);
  const int plans = argc == 4 ? std::atoi(argv[3]) : 100;
  std::map<std::string, rattle::BenchStats> results;
  results["global_planner"] = RunGlobal(scenario, rattle_planner::GlobalAlgorithm::kRrt, plans);
  results["global_planner_ompl_sst"] = RunGlobal(scenario, rattle_planner::GlobalAlgorithm::kSst, plans);
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
