#include "rattle_fsw_bridge/pmc_telemetry.h"

#include <cmath>

#include "rattle_core/fam_model.h"

namespace rattle_fsw_bridge {

namespace fam = rattle::fam;

const char* TelemetryConventionName(TelemetryConvention c) {
  switch (c) {
    case TelemetryConvention::kUnknown:
      return "unknown";
    case TelemetryConvention::kCounts:
      return "counts";
    case TelemetryConvention::kGazeboRpm:
      return "gazebo_rpm";
  }
  return "unknown";
}

TelemetryDecoder::TelemetryDecoder(double tolerance, int votes) : tolerance_(tolerance), votes_needed_(votes) {}

TelemetryConvention TelemetryDecoder::Observe(std::uint8_t reading, double expected) {
  if (!std::isfinite(expected)) return convention_;
  const bool counts = std::abs(fam::ImpellerTelemetryToSpeed(reading) - expected) <= tolerance_;
  // A Gazebo 0 is "at rest or above 255 rpm"; any other reading is rpm.
  const double clip = fam::GazeboRpmToSpeed(static_cast<std::uint8_t>(fam::kGazeboRpmClip));
  const bool rpm = reading == 0 ? (expected <= tolerance_ || expected >= clip - tolerance_)
                                : std::abs(fam::GazeboRpmToSpeed(reading) - expected) <= tolerance_;
  if (counts == rpm) return convention_;  // both (at rest) or neither (a model off): no evidence
  const TelemetryConvention vote = counts ? TelemetryConvention::kCounts : TelemetryConvention::kGazeboRpm;
  if (convention_ != TelemetryConvention::kUnknown) {
    if (vote != convention_) ++contradictions_;
    return convention_;
  }
  votes_ = vote == leaning_ ? votes_ + 1 : 1;
  leaning_ = vote;
  if (votes_ >= votes_needed_) convention_ = vote;
  return convention_;
}

bool TelemetryDecoder::Speed(std::uint8_t reading, double* speed, double* half_width) const {
  switch (convention_) {
    case TelemetryConvention::kCounts:
      *speed = fam::ImpellerTelemetryToSpeed(reading);
      *half_width = fam::ImpellerTelemetryResolution();
      return true;
    case TelemetryConvention::kGazeboRpm:
      if (reading == 0) return false;
      *speed = fam::GazeboRpmToSpeed(reading);
      *half_width = 0.5 * fam::GazeboRpmToSpeed(1);
      return true;
    case TelemetryConvention::kUnknown:
      return false;
  }
  return false;
}

}  // namespace rattle_fsw_bridge
