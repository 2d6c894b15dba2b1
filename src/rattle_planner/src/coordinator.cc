#include "rattle_planner/coordinator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rattle_core/quaternion.h"
#include "rattle_planner/global_planner_settings.h"

namespace rattle_planner {

const char* PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kIdle:
      return "IDLE";
    case Phase::kGlobalPlanning:
      return "GLOBAL_PLANNING";
    case Phase::kTracking:
      return "TRACKING";
    case Phase::kReplanning:
      return "REPLANNING";
    case Phase::kDone:
      return "DONE";
    case Phase::kFault:
      return "FAULT";
    case Phase::kStopping:
      return "STOPPING";
  }
  return "UNKNOWN";
}

void DescribeCoordinatorSettings(CoordinatorSettings* s, rattle::SettingsTable* t) {
  using rattle::Range;
  t->Add("position_tolerance", &s->position_tolerance, Range::Positive());
  t->Add("navigation_margin", &s->navigation_margin, Range::NonNegative());
  t->Add("attitude_tolerance", &s->attitude_tolerance, Range::Positive());
  t->Add("attitude_navigation_margin", &s->attitude_navigation_margin, Range::NonNegative());
  t->Add("speed_tolerance", &s->speed_tolerance, Range::Positive());
  t->Add("rate_tolerance", &s->rate_tolerance, Range::Positive());
  t->Add("duration_limit", &s->duration_limit, Range::Positive());
  t->Add("state_timeout", &s->state_timeout, Range::Positive());
  t->Add("local_plan_timeout", &s->local_plan_timeout, Range::Positive());
  t->Add("stopping_timeout", &s->stopping_timeout, Range::Positive());
}

void CoordinatorSettings::Validate() const {
  rattle::ValidateRanges(*this, &DescribeCoordinatorSettings);
  if (!goal_position.allFinite()) throw SettingsError("goal_position", "must be finite");
  if (!goal_attitude.allFinite() || std::abs(goal_attitude.norm() - 1.0) > 1e-3) {
    throw SettingsError("goal_attitude", "must be a unit quaternion");
  }
}

CoordinatorSettings CoordinatorSettingsFromScenario(const rattle::Scenario& scenario) {
  CoordinatorSettings s;
  s.goal_position = scenario.goal.position;
  s.goal_attitude = scenario.goal.orientation;
  s.position_tolerance = scenario.goal.tolerance;
  // gnc/ekf's position error at 3.9 sigma (white noise and the slow bias): the goal is reached when the
  // estimate is this much inside the tolerance, so the true robot is inside it too.
  s.navigation_margin = 3.9 * std::hypot(scenario.noise.measurement(0), scenario.nav.position_bias);
  s.attitude_tolerance = scenario.goal.attitude_tolerance;
  // ... and likewise for the attitude (white noise and the slow attitude bias).
  s.attitude_navigation_margin = 3.9 * std::hypot(scenario.noise.measurement(2), scenario.nav.attitude_bias);
  s.duration_limit = scenario.duration_limit;
  return s;
}

Coordinator::Coordinator(const CoordinatorSettings& settings) : settings_(settings) { settings_.Validate(); }

bool Coordinator::flying() const {
  return phase_ == Phase::kGlobalPlanning || phase_ == Phase::kTracking || phase_ == Phase::kReplanning;
}

bool Coordinator::active() const { return flying() || phase_ == Phase::kStopping; }

bool Coordinator::Enter(Phase phase, const std::string& reason) {
  const bool changed = phase != phase_ || reason != reason_;
  phase_ = phase;
  reason_ = reason;
  return changed;
}

bool Coordinator::Fault(const std::string& reason) {
  ++faults_;
  return Enter(Phase::kFault, reason);
}

bool Coordinator::Stop(double t, const std::string& reason) {
  if (!flying()) return false;
  stop_t_ = t;
  stop_reason_ = reason;
  return Enter(Phase::kStopping, "braking to rest before the FAULT: " + reason);
}

bool Coordinator::OnHandedBack(double, const std::string& reason) {
  if (!active()) return false;
  return Fault("control handed back to FSW's controller: " + reason);
}

bool Coordinator::Start(double t) {
  if (phase_ != Phase::kIdle) return false;
  t_start_ = t;
  last_state_t_ = t;
  return Enter(Phase::kGlobalPlanning, "planning the global path");
}

bool Coordinator::OnGlobalPlan(double t) {
  if (!flying()) return false;
  if (have_global_plan_ && phase_ == Phase::kReplanning) ++global_replans_;
  have_global_plan_ = true;
  last_local_t_ = t;  // the local planner answers a new global plan at once; the timeout starts now
  return Enter(Phase::kTracking, "tracking the global plan");
}

bool Coordinator::OnGlobalPlanningDone(double t) {
  if (phase_ != Phase::kReplanning || !have_global_plan_) return false;
  return OnGlobalPlan(t);
}

bool Coordinator::OnGlobalPlanKept(double, const std::string& reason) {
  if (phase_ != Phase::kReplanning || !have_global_plan_) return false;
  return Enter(Phase::kTracking, "global replan failed, tracking the current plan: " + reason);
}

bool Coordinator::OnGlobalPlanningStarted(double, const std::string& why) {
  if (phase_ != Phase::kTracking) return false;
  return Enter(Phase::kReplanning, "global replan: " + why);
}

bool Coordinator::OnGlobalPlanningFailed(double t, const std::string& reason) {
  return Stop(t, "global planning failed: " + reason);
}

bool Coordinator::OnLocalPlanningFailed(double t, const std::string& reason) {
  return Stop(t, reason.rfind("local planning failed", 0) == 0 ? reason : "local planning failed: " + reason);
}

bool Coordinator::OnLocalPlan(double t, bool fallback, const std::string& reason) {
  if (!flying()) return false;
  last_local_t_ = t;
  if (fallback) {
    ++local_fallbacks_;
    if (phase_ == Phase::kTracking) return Enter(Phase::kTracking, "tracking a fallback local plan: " + reason);
    return false;
  }
  if (phase_ == Phase::kTracking) return Enter(Phase::kTracking, "tracking the global plan");
  return false;
}

bool Coordinator::OnState(double t, const rattle::State& x) {
  if (!x.allFinite()) return false;
  last_state_t_ = t;
  if (phase_ == Phase::kStopping) {
    if (x.segment<3>(rattle::kVel).norm() > settings_.speed_tolerance ||
        x.segment<3>(rattle::kOmega).norm() > settings_.rate_tolerance) {
      return false;
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), " (at rest %.1f s after it)", t - stop_t_);
    return Fault(stop_reason_ + buf);
  }
  if (phase_ != Phase::kTracking) return false;
  const double position_error = (x.segment<3>(rattle::kPos) - settings_.goal_position).norm();
  const double attitude_error = rattle::QuatAngleBetween(x.segment<4>(rattle::kQuat), settings_.goal_attitude);
  const double inside =
      std::max(0.2 * settings_.position_tolerance, settings_.position_tolerance - settings_.navigation_margin);
  const double inside_attitude =
      std::max(0.2 * settings_.attitude_tolerance, settings_.attitude_tolerance - settings_.attitude_navigation_margin);
  if (position_error <= inside && attitude_error <= inside_attitude &&
      x.segment<3>(rattle::kVel).norm() <= settings_.speed_tolerance &&
      x.segment<3>(rattle::kOmega).norm() <= settings_.rate_tolerance) {
    time_to_goal_ = t - t_start_;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "goal reached after %.1f s (%.3f m, %.3f rad)", time_to_goal_, position_error,
                  attitude_error);
    return Enter(Phase::kDone, buf);
  }
  return false;
}

bool Coordinator::OnTick(double t) {
  if (!active()) return false;
  char buf[160];
  if (t - last_state_t_ > settings_.state_timeout) {  // nothing to brake with: at once
    std::snprintf(buf, sizeof(buf), "no state (gnc/ekf) for %.1f s", t - last_state_t_);
    return Fault(phase_ == Phase::kStopping ? stop_reason_ + "; then " + buf : std::string(buf));
  }
  if (phase_ == Phase::kStopping) {
    if (t - stop_t_ <= settings_.stopping_timeout) return false;
    std::snprintf(buf, sizeof(buf), " (not at rest %.0f s after it)", settings_.stopping_timeout);
    return Fault(stop_reason_ + buf);
  }
  if (t - t_start_ > settings_.duration_limit) {
    std::snprintf(buf, sizeof(buf), "duration limit %.0f s reached before the goal", settings_.duration_limit);
    return Stop(t, buf);
  }
  if (phase_ == Phase::kTracking && t - last_local_t_ > settings_.local_plan_timeout) {
    std::snprintf(buf, sizeof(buf), "no local plan for %.1f s", t - last_local_t_);
    return Stop(t, buf);
  }
  return false;
}

}  // namespace rattle_planner
