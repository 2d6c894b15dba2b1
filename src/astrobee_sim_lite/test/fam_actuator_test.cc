// The simulator's FAM actuator (PMC impellers and servos) and its navigation error model, without ROS.
#include <gtest/gtest.h>

#include <cmath>

#include "astrobee_sim_lite/simulator.h"
#include "rattle_core/fam_model.h"

namespace astrobee_sim_lite {
namespace {

namespace fam = rattle::fam;

// A quiet scenario plus `extra` keys; without a nav block of its own, no nav errors.
// The FAM-model world (`actuator: fam`: the PMCs blow FSW's FAM model exactly); `actuator` = "" leaves the
// scenario's default (FSW's simulator's blower).
rattle::Scenario FamScenario(const std::string& extra = "", const std::string& actuator = "fam") {
  const std::string nav = extra.find("nav:") == std::string::npos
                              ? "nav: {position_bias: 0, attitude_bias: 0, latency: 0, drop_rate: 0}\n"
                              : "";
  const std::string world = actuator.empty() ? "" : "actuator: " + actuator + "\n";
  return rattle::ParseScenario(world + R"(
name: fam_actuator_test
start: {position: [10.9, -9.6, 4.8]}
goal: {position: [10.5, -7.8, 4.8]}
noise: {process: [0, 0, 0, 0, 0, 0], measurement: [0, 0, 0, 0], imu: [0, 0]}
sim: {drag_coefficient: 0}
)" + nav + extra);
}

PmcCommand Command(const rattle::Input& wrench, int speed_gain, const Eigen::Vector3d& com = Eigen::Vector3d::Zero()) {
  const fam::FamAllocator allocator(com);
  const double speed = fam::ImpellerSpeed(speed_gain);
  PmcCommand c;
  c.motor_speed = {fam::ImpellerSpeedToCommand(speed), fam::ImpellerSpeedToCommand(speed)};
  c.nozzle_positions = allocator.Allocate(wrench, speed).positions.array().round();
  return c;
}

rattle::Input ForceX(double fx) {
  rattle::Input w = rattle::Input::Zero();
  w(0) = fx;
  return w;
}

// Steps for `seconds`, re-sending the command at 62.5 Hz as the FAM does.
void Fly(Simulator* sim, const PmcCommand& c, double seconds, bool send = true) {
  const int steps = static_cast<int>(std::lround(seconds / sim->dt()));
  for (int k = 0; k < steps; ++k) {
    if (send && k % 4 == 0) sim->SetPmcCommand(c);
    sim->Step();
  }
}

TEST(FamActuator, DefaultScenarioUsesFswsSimulatorsBlowerAndTheFamsAchievableBox) {
  const rattle::Scenario s = FamScenario("", "");
  EXPECT_EQ(s.actuator, rattle::Actuator::kFswSim);  // the default world: FSW's own simulator's PMCs
  EXPECT_TRUE(s.rattle.thrust_calibration);          // its truth is FSW's configured robot
  EXPECT_EQ(s.fsw.initial_flight_mode, "off");
  // RATTLE's box is the FAM's at the nominal speed, far inside the old 0.849 N per-axis clamp.
  EXPECT_LT(s.robot.force_limit.maxCoeff(), 0.3);
  EXPECT_GT(s.robot.force_limit.minCoeff(), 0.03);
  const fam::FamAllocator allocator(s.fsw.inertia.com_offset);
  rattle::Input corner;
  corner << s.robot.force_limit, -s.robot.torque_limit;
  EXPECT_EQ(allocator.Allocate(corner, fam::ImpellerSpeed(fam::kSpeedNominal)).clamped, 0);
  // A box the FAM cannot deliver is refused with the key named.
  try {
    FamScenario("robot: {force_limit: [0.849, 0.406, 0.486]}\n");
    FAIL() << "accepted a force box beyond the FAM";
  } catch (const rattle::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.force_limit[0]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FamScenario("fsw: {default_flight_mode: off}\n"), rattle::ScenarioError);
  EXPECT_THROW(FamScenario("fsw: {initial_flight_mode: fast}\n"), rattle::ScenarioError);
  EXPECT_THROW(FamScenario("nav: {drop_rate: 2}\n"), rattle::ScenarioError);
}

TEST(FamActuator, ImpellersSpinUpInTheConfiguredTime) {
  Simulator sim(FamScenario("fsw: {impeller_spinup: 4.0}\n"));
  const PmcCommand c = Command(ForceX(0.1), fam::kSpeedNominal);
  const double nominal = fam::ImpellerCommandToSpeed(c.motor_speed[0]);
  Fly(&sim, c, 2.0);
  EXPECT_NEAR(sim.pmc().impeller_speed()(0), 0.5 * fam::ImpellerSpeed(fam::kSpeedNominal), 1.0);
  EXPECT_EQ(sim.pmc().state(0), PmcState::kRampingUp);
  Fly(&sim, c, 2.1);
  EXPECT_NEAR(sim.pmc().impeller_speed()(0), nominal, 1e-9);
  EXPECT_EQ(sim.pmc().state(1), PmcState::kReady);
  // At speed, the body gets the commanded force (whole-count servo positions).
  EXPECT_NEAR(sim.applied_wrench()(0), 0.1, 0.005);
  EXPECT_LT(sim.applied_wrench().tail<3>().norm(), 5e-4);
}

// hw/pmc/state tells what the PMCs stepped with: a command received between two steps shows from the next
// step, whenever in between it arrived (the determinism test saw a state published for t that held a command
// received after the step to t, or not, as the threads ran).
TEST(FamActuator, StateShowsACommandFromTheStepAfterIt) {
  Simulator sim(FamScenario());
  EXPECT_EQ(sim.pmc().state(0), PmcState::kReady);  // at rest, nothing commanded
  ASSERT_EQ(sim.SetPmcCommand(Command(ForceX(0.1), fam::kSpeedNominal)), CommandResult::kAccepted);
  EXPECT_EQ(sim.pmc().state(0), PmcState::kReady);
  sim.Step();
  EXPECT_EQ(sim.pmc().state(0), PmcState::kRampingUp);
  EXPECT_EQ(sim.pmc().state(1), PmcState::kRampingUp);
}

TEST(FamActuator, StartingInAFlyingModeStartsWithTheImpellersAtSpeed) {
  Simulator sim(FamScenario("fsw: {initial_flight_mode: nominal}\n"));
  EXPECT_NEAR(sim.pmc().impeller_speed()(0), fam::ImpellerSpeed(fam::kSpeedNominal), 1.0 / 0.792095);
  EXPECT_EQ(sim.pmc().state(0), PmcState::kReady);
  Simulator off(FamScenario());
  EXPECT_EQ(off.pmc().impeller_speed().norm(), 0.0);
}

TEST(FamActuator, ImpellersOffMeansNoForce) {
  Simulator sim(FamScenario());
  PmcCommand c = Command(ForceX(0.2), fam::kSpeedNominal);
  c.motor_speed = {0, 0};
  Fly(&sim, c, 3.0);
  EXPECT_EQ(sim.applied_wrench().norm(), 0.0);
  EXPECT_TRUE(sim.state().segment<3>(rattle::kVel).isZero());
}

TEST(FamActuator, CommandsStoppingForThePmcTimeoutStopTheImpellers) {
  Simulator sim(FamScenario("fsw: {impeller_spinup: 2.0, pmc_timeout: 2.0}\n"));
  const PmcCommand c = Command(ForceX(0.1), fam::kSpeedNominal);
  Fly(&sim, c, 3.0);
  EXPECT_GT(sim.pmc().impeller_speed()(0), 200.0);
  Fly(&sim, c, 1.9, false);  // silent, but inside the timeout: still blowing
  EXPECT_FALSE(sim.pmc().timed_out());
  EXPECT_GT(sim.applied_wrench()(0), 0.05);
  Fly(&sim, c, 0.2, false);
  EXPECT_TRUE(sim.pmc().timed_out());
  EXPECT_EQ(sim.pmc().timeouts(), 1u);
  Fly(&sim, c, 2.5, false);  // ramps down to rest
  EXPECT_EQ(sim.pmc().impeller_speed().norm(), 0.0);
  EXPECT_EQ(sim.applied_wrench().norm(), 0.0);
}

TEST(FamActuator, ServosSlewAtTheirRateLimit) {
  Simulator sim(FamScenario("fsw: {servo_rate: 1.0}\n"));  // 1 rad/s: ~227 counts/s
  PmcCommand c;
  c.motor_speed = {0, 0};
  c.nozzle_positions.setConstant(255.0);
  Fly(&sim, c, 0.2);
  const double moved = sim.pmc().nozzle_positions()(0) - 128.0;
  EXPECT_NEAR(moved, 0.2 * 255.0 / (fam::NozzleAngle(255) - fam::NozzleAngle(0)), 1.0);
}

TEST(FamActuator, TheOtherActuatorsCommandsAreIgnoredAndCounted) {
  Simulator fam_sim(FamScenario());
  EXPECT_EQ(fam_sim.SetCommand(ForceX(0.1)), CommandResult::kWrongActuator);
  Simulator ideal(FamScenario("", "ideal"));
  EXPECT_EQ(ideal.SetPmcCommand(PmcCommand()), CommandResult::kWrongActuator);
  EXPECT_EQ(ideal.counters().wrong_actuator, 1u);
  PmcCommand bad;
  bad.nozzle_positions(3) = NAN;
  EXPECT_EQ(fam_sim.SetPmcCommand(bad), CommandResult::kNonFinite);
}

TEST(NavModel, LatencyDelaysTheStateAndTheStamp) {
  Simulator sim(
      FamScenario("nav: {position_bias: 0, attitude_bias: 0, latency: 0.1, drop_rate: 0}\n"
                  "robot: {truth: {com_offset: [0, 0, 0]}}\n",
                  "ideal"));
  for (int k = 0; k < 500; ++k) {
    sim.SetCommand(ForceX(0.2));
    sim.Step();
  }
  NavMeasurement m;
  ASSERT_TRUE(sim.MeasureNav(&m));
  EXPECT_NEAR(m.t, sim.time() - 0.1, 1e-9);
  const double v_then = 0.2 / sim.params().mass * m.t;
  EXPECT_NEAR(m.velocity.x(), v_then, 1e-9);
}

TEST(NavModel, DropsAtTheConfiguredRateAndBiasHasTheConfiguredSpread) {
  Simulator sim(FamScenario(
      "nav: {position_bias: 0.02, attitude_bias: 0.01, bias_time_constant: 2.0, latency: 0, drop_rate: 0.1}\n",
      "ideal"));
  int dropped = 0, n = 0;
  double sum_sq = 0.0;
  NavMeasurement m;
  for (int k = 0; k < 20000; ++k) {
    for (int s = 0; s < 4; ++s) sim.Step();
    if (sim.MeasureNav(&m)) {
      sum_sq += (m.position - sim.state().segment<3>(rattle::kPos)).squaredNorm() / 3.0;
      ++n;
    } else {
      ++dropped;
    }
  }
  EXPECT_NEAR(dropped / 20000.0, 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.02, 0.003);  // stationary bias sigma
  EXPECT_NEAR(sim.NavSigma()(0), 0.02, 1e-12);
  EXPECT_EQ(sim.counters().nav_dropped, static_cast<std::uint64_t>(dropped));
}

}  // namespace
}  // namespace astrobee_sim_lite
