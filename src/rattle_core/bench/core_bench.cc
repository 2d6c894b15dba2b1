// Benchmarks of the ROS-free core: model step, Jacobians, ellipsoid distance, scenario loading.
// Usage: rattle_core_bench OUT.json SCENARIO.yaml
#include <cstdio>
#include <map>
#include <string>

#include "rattle_core/bench.h"
#include "rattle_core/integrator.h"
#include "rattle_core/quaternion.h"
#include "rattle_core/scenario.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: rattle_core_bench OUT.json SCENARIO.yaml\n");
    return 2;
  }
  using rattle::TimeIt;
  const rattle::Scenario scenario = rattle::LoadScenarioFile(argv[2]);
  rattle::InertialParams p = scenario.robot.truth;
  p.com_offset << 0.0037, -0.0003, -0.0025;
  rattle::State x = rattle::State::Zero();
  x.segment<3>(rattle::kPos) = scenario.start.position;
  x.segment<4>(rattle::kQuat) = rattle::QuatFromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.3);
  x.segment<3>(rattle::kOmega) << 0.01, -0.02, 0.03;
  rattle::Input u;
  u << 0.1, -0.05, 0.02, 0.001, 0.002, -0.001;
  volatile double sink = 0.0;

  std::map<std::string, rattle::BenchStats> results;
  results["dynamics_rk4_step"] = TimeIt(2000, 100, 1000, [&] {
    x = rattle::Rk4Step(x, u, p, 0.004);
    sink = sink + x(0);
  });
  rattle::ModelJacobians jac;
  results["dynamics_jacobians"] = TimeIt(2000, 100, 1000, [&] {
    rattle::LinearizeDynamics(x, u, p, &jac);
    sink = sink + jac.A(3, 6);
  });
  const rattle::Ellipsoid wall = scenario.obstacles.empty() ? rattle::Ellipsoid() : scenario.obstacles[0];
  Eigen::Vector3d q = scenario.start.position;
  results["ellipsoid_distance"] = TimeIt(2000, 100, 1000, [&] {
    q.x() += 1e-7;
    sink = sink + wall.SphereDistance(q, scenario.robot.radius);
  });
  results["scenario_load"] = TimeIt(200, 1, 10, [&] { sink = sink + rattle::LoadScenarioFile(argv[2]).robot.radius; });
  return rattle::WriteBenchJson(results, argv[1]) ? 0 : 1;
}
