#pragma once
// What hw/pmc/telemetry's motor_speed means. The real PMC reports the impeller speed in counts of
// 1.34587 rad/s (astrobee/config/hw/pmc_actuator.config state_telemetry_scale); FSW's Gazebo PMC plugin
// writes rpm into the same field and 0 for anything above 255 rpm
// (simulation/src/gazebo_model_plugin_pmc/gazebo_model_plugin_pmc.cc), so at flight speeds (2000-2800 rpm)
// it reads 0. Nothing in the message says which: the convention is detected from readings against a
// speed the caller expects (the inverse FAM's ramp model), and a reading is used only once it is known.
// ROS-free.

#include <cstdint>

namespace rattle_fsw_bridge {

enum class TelemetryConvention : std::uint8_t { kUnknown = 0, kCounts = 1, kGazeboRpm = 2 };
const char* TelemetryConventionName(TelemetryConvention c);

class TelemetryDecoder {
 public:
  // `tolerance`: how far a reading may stand from the expected speed and still agree with it [rad/s];
  // `votes`: consecutive readings that must agree with one convention (and not the other) to decide it.
  explicit TelemetryDecoder(double tolerance = 15.0, int votes = 3);

  // One reading, with the speed the caller expects for its stamp [rad/s]. Returns the convention now
  // believed (once decided it stays: a contrary reading is counted in contradictions()).
  TelemetryConvention Observe(std::uint8_t reading, double expected);
  // The speed `reading` stands for and the half width of its interval [rad/s]; false when it carries none
  // (the convention is unknown, or a Gazebo 0, which is "0 or above 255 rpm").
  bool Speed(std::uint8_t reading, double* speed, double* half_width) const;

  TelemetryConvention convention() const { return convention_; }
  std::uint64_t contradictions() const { return contradictions_; }

 private:
  double tolerance_;
  int votes_needed_;
  TelemetryConvention convention_ = TelemetryConvention::kUnknown;
  TelemetryConvention leaning_ = TelemetryConvention::kUnknown;
  int votes_ = 0;
  std::uint64_t contradictions_ = 0;
};

}  // namespace rattle_fsw_bridge
