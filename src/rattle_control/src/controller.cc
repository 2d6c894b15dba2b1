#include "rattle_control/controller.h"

#include <algorithm>
#include <cmath>

#include "rattle_core/quaternion.h"

namespace rattle_control {

const char* ModeName(ControlMode mode) {
  switch (mode) {
    case ControlMode::kTracking:
      return "tracking";
    case ControlMode::kHoldNoPlan:
      return "holding: no plan";
    case ControlMode::kHoldStalePlan:
      return "holding: stale plan";
    case ControlMode::kHoldInfeasible:
      return "holding: nominal MPC infeasible";
    case ControlMode::kBadState:
      return "zero wrench: missing, stale or non-finite state";
    case ControlMode::kNoTube:
      return "zero wrench: no mass estimate yet";
    case ControlMode::kStopping:
      return "stopping: braking to rest for the coordinator's FAULT";
    case ControlMode::kBraking:
      return "braking to rest: the local planner's braking fallback";
  }
  return "unknown";
}

void Reference::Sample(double s, Eigen::Vector3d* p_out, Eigen::Vector3d* v_out, Eigen::Vector4d* q_out) const {
  if (s <= t.front() || t.size() == 1) {
    *p_out = p.front();
    *v_out = s <= t.front() ? v.front() : Eigen::Vector3d::Zero();
    *q_out = q.front();
    return;
  }
  if (s >= t.back()) {
    *p_out = p.back();
    *v_out = Eigen::Vector3d::Zero();
    *q_out = q.back();
    return;
  }
  const auto it = std::upper_bound(t.begin(), t.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;
  const double a = (s - t[i]) / (t[i + 1] - t[i]);
  *p_out = (1 - a) * p[i] + a * p[i + 1];
  *v_out = (1 - a) * v[i] + a * v[i + 1];
  const Eigen::Vector4d q1 = q[i + 1].dot(q[i]) < 0 ? Eigen::Vector4d(-q[i + 1]) : q[i + 1];
  *q_out = rattle::QuatNormalized((1 - a) * q[i] + a * q1);
}

TubeController::TubeController(const ControllerSettings& settings) : settings_(settings) {
  ref_buffer_.setZero(settings.mpc.horizon, 2);
  force_buffer_.setZero(settings.mpc.horizon);
  force_ref_buffer_.setZero(settings.mpc.horizon);
}

bool TubeController::WantsRedesign(double mass, double sigma) const {
  if (!std::isfinite(mass) || !(mass > 0.0) || !std::isfinite(sigma) || sigma < 0.0) return false;
  if (mass_ <= 0.0) return true;
  const bool mass_moved = std::abs(mass - mass_) > settings_.redesign_mass_change * std::max(mass_, 1e-9);
  const bool sigma_moved = std::abs(sigma - sigma_) > settings_.redesign_sigma_change * std::max(sigma_, 1e-9);
  return mass_moved || sigma_moved;
}

bool TubeController::SetMass(double mass, double sigma) {
  if (!WantsRedesign(mass, sigma)) return false;
  InstallTube(mass, sigma, DesignTube(mass, sigma, settings_.tube));
  return true;
}

void TubeController::InstallTube(double mass, double sigma, Tube tube) {
  mass_ = mass;
  sigma_ = sigma;
  tube_ = std::move(tube);
  step_model_ = DiscreteDoubleIntegrator(mass_, settings_.tube.sample_time);
  ++redesigns_;
  if (!tube_.ok) return;
  for (int axis = 0; axis < 3; ++axis) {
    AxisBounds b;
    b.force = tube_.u_nominal;  // the bound the tube's mass term assumed
    b.p_min = settings_.bounds.min(axis) + tube_.z_max(0);
    b.p_max = settings_.bounds.max(axis) - tube_.z_max(0);
    b.speed = std::max(0.0, settings_.speed_limit - tube_.z_max(1));
    mpc_[axis].Configure(mass_, b, settings_.mpc);
  }
  next_mpc_ = -1e300;  // re-solve at the next tick with the new model
}

void TubeController::Stop() {
  if (stopping_) return;
  stopping_ = true;
  reference_ = Reference();
  pending_ = Reference();
  holding_ = false;  // the hold point is taken at the next step
  next_mpc_ = -1e300;
}

void TubeController::SetReference(const Reference& reference) {
  if (stopping_) return;
  if (!reference.empty() && reference.t.front() > last_t_) {
    pending_ = reference;
    return;
  }
  pending_ = Reference();
  Activate(reference);
}

void TubeController::Activate(Reference reference) {
  const double late = last_t_ - (reference.empty() ? last_t_ : reference.t.front());
  if (late > 0.0 && !reference_.empty() && reference_.t.back() <= reference.t.front() + 1e-6) {
    for (double& s : reference.t) s += late;
  }
  Install(std::move(reference));
}

void TubeController::Install(Reference reference) {
  reference_ = std::move(reference);
  holding_ = false;
  next_mpc_ = -1e300;
}

void TubeController::ResetNominal(const Eigen::Vector3d& p, const Eigen::Vector3d& v) {
  for (int axis = 0; axis < 3; ++axis) z_bar_[axis] << p(axis), v(axis);
  last_step_time_ = -1e300;
  nominal_force_.setZero();
  have_nominal_ = true;
  next_mpc_ = -1e300;
}

ControlOutput TubeController::Step(double t, double state_time, const rattle::State& x,
                                   const Eigen::Vector3d& inertia) {
  ControlOutput out;
  if (std::isfinite(t)) last_t_ = std::max(last_t_, t);
  if (!pending_.empty() && last_t_ >= pending_.t.front()) {
    Install(std::move(pending_));  // starts now, on time: no shift
    pending_ = Reference();
  }
  const bool state_ok = x.allFinite() && std::isfinite(t) && std::isfinite(state_time) &&
                        t - state_time <= settings_.state_timeout && inertia.allFinite() &&
                        (inertia.array() > 0.0).all();
  if (!state_ok) {
    out.mode = ControlMode::kBadState;
    have_nominal_ = false;
    return out;
  }
  if (mass_ <= 0.0) {
    out.mode = ControlMode::kNoTube;
    return out;
  }
  const Eigen::Vector3d p = x.segment<3>(rattle::kPos), v = x.segment<3>(rattle::kVel);
  const Eigen::Vector4d q = rattle::QuatNormalized(x.segment<4>(rattle::kQuat));
  const Eigen::Vector3d w = x.segment<3>(rattle::kOmega);

  // Reference, or a hold point when there is none or it is stale.
  ControlMode mode = ControlMode::kTracking;
  const bool braking = stopping_ || (!reference_.empty() && reference_.brake);
  if (stopping_) {
    mode = ControlMode::kStopping;
  } else if (braking) {
    mode = ControlMode::kBraking;
  } else if (reference_.empty()) {
    mode = ControlMode::kHoldNoPlan;
  } else if (t > reference_.t.back() + settings_.plan_timeout) {
    mode = ControlMode::kHoldStalePlan;
  }
  if (mode != ControlMode::kTracking && !holding_) {
    holding_ = true;
    hold_p_ = p;
    hold_q_ = q;
    next_mpc_ = -1e300;
  }
  const bool feasible_tube = tube_.ok;
  if (!feasible_tube && !braking) mode = ControlMode::kHoldInfeasible;

  if (!have_nominal_) ResetNominal(p, v);
  // A late call (a missed timer tick) first advances the nominal by the ticks it missed, so z_bar
  // keeps to the clock.
  if (last_step_time_ > -1e299) {
    const double h = settings_.tube.sample_time;
    const int missed = std::min(100, static_cast<int>(std::lround((t - last_step_time_) / h)) - 1);
    for (int i = 0; i < missed; ++i) {
      for (int axis = 0; axis < 3; ++axis) {
        z_bar_[axis] = step_model_.A * z_bar_[axis] + step_model_.B * nominal_force_(axis);
      }
    }
  }
  // The measured error outside Z_meas is an excursion: counted (every tick, and each exit), and when it
  // is far (reinit_factor x Z_meas) or lasts (reinit_ticks), the nominal is re-initialised at the state,
  // deliberately and reported: from then on the tube's guarantee starts again.
  // Checked once per tick (Z_meas has thousands of facets): the error below is the same one, unless the
  // nominal was re-initialised, which puts it at zero, inside.
  bool outside = false;
  if (feasible_tube) {
    bool far = false;
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector2d e(p(axis) - z_bar_[axis](0), v(axis) - z_bar_[axis](1));
      if (tube_.z_measured.Contains(e, 1e-9)) continue;
      outside = true;
      if (!tube_.z_measured.Contains(e / settings_.reinit_factor, 1e-9)) far = true;
    }
    if (outside) {
      ++excursion_ticks_;
      if (outside_run_ == 0) ++excursions_;
      ++outside_run_;
    } else {
      outside_run_ = 0;
    }
    if (far || outside_run_ >= settings_.reinit_ticks) {
      ResetNominal(p, v);
      ++reinitialisations_;
      out.reinitialised = true;
      outside_run_ = 0;
    }
  }

  Eigen::Vector3d p_ref, v_ref;
  Eigen::Vector4d q_ref;
  if (holding_ || reference_.empty()) {
    p_ref = hold_p_;
    v_ref.setZero();
    q_ref = hold_q_;
  } else {
    reference_.Sample(t, &p_ref, &v_ref, &q_ref);
  }

  // Braking (see Stop): the nominal is a robot of the interval's heaviest mass pushed by the whole brake
  // force, per axis, the box less the feedback's share (a tube that does not exist leaves half the box).
  const double heavy = mass_ + 3.0 * sigma_;
  if (braking) {
    const double limit = settings_.tube.force_max;
    const double brake = feasible_tube && tube_.u_tightened > 0.1 * limit ? tube_.u_tightened : 0.5 * limit;
    for (int axis = 0; axis < 3; ++axis) {
      const double v_bar = z_bar_[axis](1);
      nominal_force_(axis) = std::max(-brake, std::min(brake, -heavy * v_bar / settings_.tube.sample_time));
    }
  } else if (t >= next_mpc_ && feasible_tube) {
    // Nominal MPC every mpc_period.
    next_mpc_ = t + settings_.mpc_period - 1e-9;
    const bool tracking = !holding_ && !reference_.empty();
    for (int axis = 0; axis < 3; ++axis) {
      double v_prev = tracking ? v_ref(axis) : 0.0;
      for (int k = 0; k < settings_.mpc.horizon; ++k) {
        Eigen::Vector3d pk = hold_p_, vk = Eigen::Vector3d::Zero();
        Eigen::Vector4d qk;
        if (tracking) reference_.Sample(t + (k + 1) * settings_.mpc.step, &pk, &vk, &qk);
        ref_buffer_.row(k) << pk(axis), vk(axis);
        force_ref_buffer_(k) = mass_ * (vk(axis) - v_prev) / settings_.mpc.step;
        v_prev = vk(axis);
      }
      const MpcStatus status = mpc_[axis].Solve(z_bar_[axis], ref_buffer_, &force_buffer_,
                                                settings_.force_reference ? &force_ref_buffer_ : nullptr);
      if (status == MpcStatus::kSolved) {
        nominal_force_(axis) = force_buffer_(0);
      } else {
        // Brake the nominal (not coast: the ancillary law follows it) at the nominal force bound.
        const double v_bar = z_bar_[axis](1);
        nominal_force_(axis) =
            std::max(-tube_.u_nominal, std::min(tube_.u_nominal, -mass_ * v_bar / settings_.mpc.step));
        ++mpc_failures_;
        if (mode == ControlMode::kTracking) mode = ControlMode::kHoldInfeasible;
      }
    }
  }
  if (!feasible_tube && !braking) {
    // No usable tube: the ancillary law alone holds the current nominal point.
    nominal_force_.setZero();
  }

  // Ancillary law per axis, saturated, then the nominal advances one tick.
  const double limit = settings_.tube.force_max;
  const Eigen::RowVector2d k = tube_.k;
  const bool inside = !outside || out.reinitialised;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector2d e(p(axis) - z_bar_[axis](0), v(axis) - z_bar_[axis](1));
    out.tube_error(axis) = e(0);
    out.tube_error_velocity(axis) = e(1);
    const double u = nominal_force_(axis) + k.dot(e);
    out.force_world(axis) = std::isfinite(u) ? std::min(limit, std::max(-limit, u)) : 0.0;
  }
  // The nominal advances to the next tick.
  last_step_time_ = t;
  const AxisModel& nominal_model = braking ? DiscreteDoubleIntegrator(heavy, settings_.tube.sample_time) : step_model_;
  for (int axis = 0; axis < 3; ++axis) {
    z_bar_[axis] = nominal_model.A * z_bar_[axis] + nominal_model.B * nominal_force_(axis);
  }
  out.inside_tube = inside;

  out.wrench.head<3>() = rattle::QuatRotate(rattle::QuatConjugate(q), out.force_world);
  out.wrench.tail<3>() = AttitudePdTorque(q, w, q_ref, Eigen::Vector3d::Zero(), inertia, settings_.attitude);
  out.position_error = p_ref - p;
  out.attitude_error = AttitudeError(q, q_ref);
  out.reference_position = p_ref;
  out.reference_velocity = v_ref;
  out.reference_attitude = q_ref;
  out.nominal_accel = mass_ > 0.0 ? Eigen::Vector3d(nominal_force_ / mass_) : Eigen::Vector3d::Zero();
  out.mode = mode;
  if (!out.wrench.allFinite()) {
    out.wrench.setZero();
    out.mode = ControlMode::kBadState;
  }
  return out;
}

void IcdCodes(ControlMode mode, std::uint8_t* status, std::uint8_t* control_mode) {
  // gnc/ctl's constants (ctl_idle_mode 0, ctl_stopping_mode 1, ctl_nominal_mode 2, ctl_stopped_mode 3).
  switch (mode) {
    case ControlMode::kTracking:
      *status = 2;
      *control_mode = 2;
      return;
    case ControlMode::kHoldNoPlan:
    case ControlMode::kHoldStalePlan:
    case ControlMode::kHoldInfeasible:
    case ControlMode::kStopping:
    case ControlMode::kBraking:
      *status = 1;  // holding a point: FSW's "stop" mode
      *control_mode = 1;
      return;
    case ControlMode::kBadState:
    case ControlMode::kNoTube:
      *status = 0;
      *control_mode = 0;
      return;
  }
}

}  // namespace rattle_control
