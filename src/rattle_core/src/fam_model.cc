#include "rattle_core/fam_model.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace rattle {
namespace fam {
namespace {

// ---- Constants. Sources (read with the search tool):
//   [pmc]  nasa/astrobee gnc/pmc/include/pmc/shared.h, gnc/pmc/src/shared.cc (PMCConstants)
//   [fam]  nasa/astrobee gnc/pmc/src/fam.cc (Fam::IMPELLER_SPEEDS, THRUST_LOOKUP_*)
//   [ref]  albee/rattle-iros-2022 inv_fam/scripts/FAM_constants.py (same numbers in metres, 4 digits)
//   [cfg]  nasa/astrobee astrobee/config/hw/pmc_actuator.config
constexpr double kInch = 0.0254;
constexpr double kPi = 3.14159265358979323846;
constexpr double kRpm = 2.0 * kPi / 60.0;

constexpr double kAirDensity = 1.2;                           // [kg/m^3] ISS air [pmc]
constexpr double kImpellerDiameter = 5.5 * kInch;             // [m] [pmc]
constexpr double kMaxOpenAngle = 79.91 * kPi / 180.0;         // [rad] nozzle fully open [pmc]
constexpr double kMinOpenAngle = 15.68 * kPi / 180.0;         // [rad] nozzle closed [pmc]
constexpr double kFlapLength = 0.5353 * kInch;                // [m] [pmc]
constexpr double kIntakeHeight = 0.5154 * kInch;              // [m] [pmc]
constexpr int kFlapsPerNozzle = 2;                            // [fam] nozzle_flap_count
constexpr double kSpeedToCommand = 0.792095;                  // [counts / (rad/s)] impeller_speed2pwm [pmc]
constexpr double kTelemetryScale = 1.34587;                   // [rad/s per count] state_telemetry_scale [cfg]
constexpr double kImpellerRpm[3] = {2000.0, 2500.0, 2800.0};  // quiet, nominal, aggressive [fam]

constexpr double kWidths[kNozzlesPerModule] = {5.0 * kInch, 5.0 * kInch, 2.8 * kInch,
                                               2.8 * kInch, 2.8 * kInch, 2.8 * kInch};  // [m] [pmc]
// Discharge coefficients, "determined by test" [pmc].
constexpr double kDischarge[kNozzles] = {0.914971062, 0.755778254, 0.940762925, 0.792109779, 0.92401881,  0.930319765,
                                         0.947114008, 0.764468916, 1.000000000, 0.90480943,  0.936555627, 0.893794766};
// Nozzle positions [in] and blowing directions [pmc] nozzle_offsets1/2, nozzle_orientations1/2.
constexpr double kOffsetsInch[kNozzles][3] = {{6.00, 4.01, -1.56},   {-6.00, 4.01, 1.56}, {2.83, 6.00, 2.83},
                                              {-2.83, 6.00, -2.83},  {-2.66, 4.01, 6.00}, {2.66, 4.01, -6.00},
                                              {-6.00, -4.01, -1.56}, {6.00, -4.01, 1.56}, {-2.83, -6.00, 2.83},
                                              {2.83, -6.00, -2.83},  {2.66, -4.01, 6.00}, {-2.66, -4.01, -6.00}};
constexpr double kDirections[kNozzles][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},  {0, 1, 0},  {0, 0, 1}, {0, 0, -1},
                                             {-1, 0, 0}, {1, 0, 0},  {0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
// Nozzles along each axis (0-based), for the FAM's null-space shift against negative thrust [fam].
constexpr int kAxisGroups[3][4] = {{0, 1, 6, 7}, {2, 3, 8, 9}, {4, 5, 10, 11}};

// Plenum curve: pressure coefficient Cdp = dP / (rho w^2 D^2) against x = (sum over a PMC of T_i / Cd_i) / w^2.
// The positive-thrust part of FSW's table [fam] (the 79 rows [ref] uses) plus the last row below zero, so
// that x = 0 interpolates as in FSW.
constexpr int kCdpRows = 80;
constexpr double kCdpX[kCdpRows] = {
    -4.597132e-08, 3.8366e-08, 1.2244e-07, 2.0623e-07, 2.8974e-07, 3.7294e-07, 4.5584e-07, 5.3841e-07, 6.2065e-07,
    7.0253e-07,    7.8406e-07, 8.6521e-07, 9.4597e-07, 1.0263e-06, 1.1063e-06, 1.1858e-06, 1.2648e-06, 1.3434e-06,
    1.4216e-06,    1.4992e-06, 1.5764e-06, 1.6530e-06, 1.7290e-06, 1.8046e-06, 1.8795e-06, 1.9539e-06, 2.0276e-06,
    2.1007e-06,    2.1732e-06, 2.2450e-06, 2.3162e-06, 2.3866e-06, 2.4563e-06, 2.5253e-06, 2.5935e-06, 2.6609e-06,
    2.7275e-06,    2.7933e-06, 2.8583e-06, 2.9223e-06, 2.9855e-06, 3.0477e-06, 3.1090e-06, 3.1694e-06, 3.2287e-06,
    3.2870e-06,    3.3443e-06, 3.4004e-06, 3.4555e-06, 3.5094e-06, 3.5622e-06, 3.6137e-06, 3.6641e-06, 3.7131e-06,
    3.7609e-06,    3.8073e-06, 3.8524e-06, 3.8960e-06, 3.9383e-06, 3.9790e-06, 4.0182e-06, 4.0558e-06, 4.0919e-06,
    4.1263e-06,    4.1590e-06, 4.1899e-06, 4.2190e-06, 4.2463e-06, 4.2717e-06, 4.2952e-06, 4.3166e-06, 4.3359e-06,
    4.3531e-06,    4.3680e-06, 4.3807e-06, 4.3911e-06, 4.3989e-06, 4.4043e-06, 4.4070e-06, 4.4071e-06};
constexpr double kCdp[kCdpRows] = {
    0.04969862, 0.049311, 0.048921, 0.048529, 0.048134, 0.047738, 0.047339, 0.046938, 0.046534, 0.046129,
    0.045721,   0.045311, 0.044899, 0.044484, 0.044068, 0.04365,  0.043229, 0.042806, 0.042382, 0.041955,
    0.041527,   0.041096, 0.040664, 0.040229, 0.039793, 0.039355, 0.038915, 0.038474, 0.03803,  0.037585,
    0.037138,   0.03669,  0.03624,  0.035788, 0.035335, 0.03488,  0.034423, 0.033966, 0.033506, 0.033046,
    0.032584,   0.032121, 0.031656, 0.031191, 0.030724, 0.030256, 0.029787, 0.029317, 0.028846, 0.028374,
    0.027901,   0.027427, 0.026953, 0.026477, 0.026001, 0.025525, 0.025048, 0.02457,  0.024092, 0.023613,
    0.023134,   0.022655, 0.022176, 0.021696, 0.021216, 0.020736, 0.020257, 0.019777, 0.019297, 0.018818,
    0.018339,   0.01786,  0.017382, 0.016904, 0.016427, 0.01595,  0.015475, 0.015,    0.014525, 0.014052};

constexpr double kRhoD2 = kAirDensity * kImpellerDiameter * kImpellerDiameter;

// Cdp(x), linear between rows, clamped outside the table (as FSW's Lookup).
double Cdp(double x) {
  if (x <= kCdpX[0]) return kCdp[0];
  if (x >= kCdpX[kCdpRows - 1]) return kCdp[kCdpRows - 1];
  const int k = static_cast<int>(std::upper_bound(kCdpX, kCdpX + kCdpRows, x) - kCdpX) - 1;
  const double r = (x - kCdpX[k]) / (kCdpX[k + 1] - kCdpX[k]);
  return (1.0 - r) * kCdp[k] + r * kCdp[k + 1];
}

// The blower's inverse of the allocation's lookup: for a PMC with sum_i 2 A_i Cd_i = s, the x at which
// s = x / (rho D^2 Cdp(x)) (monotone in x). Solved exactly on the piecewise-linear Cdp.
double SolvePlenumX(double s) {
  if (s <= 0.0) return 0.0;
  const auto h = [](int k) { return kCdpX[k] / (kRhoD2 * kCdp[k]); };
  if (s >= h(kCdpRows - 1)) return s * kRhoD2 * kCdp[kCdpRows - 1];
  int k = 0;
  while (k + 1 < kCdpRows - 1 && h(k + 1) <= s) ++k;
  const double slope = (kCdp[k + 1] - kCdp[k]) / (kCdpX[k + 1] - kCdpX[k]);
  const double a = s * kRhoD2;
  return a * (kCdp[k] - kCdpX[k] * slope) / (1.0 - a * slope);
}

// Plenum pressure [Pa] of one PMC from the requested thrusts (the FAM's lookup).
double PlenumPressure(const NozzleVector& thrust, int module, double speed) {
  double total = 0.0;
  for (int i = 0; i < kNozzlesPerModule; ++i) {
    const int n = module * kNozzlesPerModule + i;
    total += thrust(n) / kDischarge[n];
  }
  return speed * speed * kRhoD2 * Cdp(total / (speed * speed));
}

}  // namespace

double ImpellerSpeed(int speed_gain) {
  if (speed_gain == kSpeedOff) return 0.0;
  if (speed_gain < 0 || speed_gain > kSpeedAggressive) return -1.0;
  return kImpellerRpm[speed_gain - 1] * kRpm;
}

std::uint8_t ImpellerSpeedToCommand(double speed) {
  return static_cast<std::uint8_t>(std::clamp(kSpeedToCommand * speed + 0.5, 0.0, 255.0));
}

double ImpellerCommandToSpeed(std::uint8_t command) { return command / kSpeedToCommand; }

std::uint8_t ImpellerSpeedToTelemetry(double speed) {
  return static_cast<std::uint8_t>(std::clamp(speed / kTelemetryScale + 0.5, 0.0, 255.0));
}

double ImpellerTelemetryToSpeed(std::uint8_t counts) { return counts * kTelemetryScale; }

double ImpellerTelemetryResolution() { return 0.5 * kTelemetryScale; }

std::uint8_t ImpellerSpeedToGazeboRpm(double speed) {
  const double rpm = std::round(speed / kRpm);
  return (rpm < 0.0 || rpm > kGazeboRpmClip) ? 0 : static_cast<std::uint8_t>(rpm);
}

double GazeboRpmToSpeed(std::uint8_t rpm) { return rpm * kRpm; }

const Eigen::Matrix<double, kNozzles, 3>& NozzlePositions() {
  static const Eigen::Matrix<double, kNozzles, 3> p = [] {
    Eigen::Matrix<double, kNozzles, 3> m;
    for (int i = 0; i < kNozzles; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = kOffsetsInch[i][j] * kInch;
    }
    return m;
  }();
  return p;
}

const Eigen::Matrix<double, kNozzles, 3>& NozzleDirections() {
  static const Eigen::Matrix<double, kNozzles, 3> d = [] {
    Eigen::Matrix<double, kNozzles, 3> m;
    for (int i = 0; i < kNozzles; ++i) {
      for (int j = 0; j < 3; ++j) m(i, j) = kDirections[i][j];
    }
    return m;
  }();
  return d;
}

double NozzleAngle(double servo_position) {
  const double p = std::clamp(servo_position, 0.0, kServoMax);
  return kMinOpenAngle + p * (kMaxOpenAngle - kMinOpenAngle) / kServoMax;
}

double NozzleArea(int nozzle, double angle) {
  const double opening = std::max(0.0, kIntakeHeight - std::cos(angle) * kFlapLength);
  return opening * kFlapsPerNozzle * kWidths[nozzle % kNozzlesPerModule];
}

double DischargeCoefficient(int nozzle) { return kDischarge[nozzle]; }

Eigen::Matrix<double, 6, kNozzles> ThrustToWrench(const Eigen::Vector3d& point) {
  // A nozzle blowing along d pushes the body along -d.
  Eigen::Matrix<double, 6, kNozzles> m;
  const auto& pos = NozzlePositions();
  const auto& dir = NozzleDirections();
  for (int i = 0; i < kNozzles; ++i) {
    const Eigen::Vector3d f = -dir.row(i).transpose();
    const Eigen::Vector3d arm = pos.row(i).transpose() - point;
    m.col(i) << f, arm.cross(f);
  }
  return m;
}

FamAllocator::FamAllocator(const Eigen::Vector3d& center_of_mass) { SetCenterOfMass(center_of_mass); }

void FamAllocator::SetCenterOfMass(const Eigen::Vector3d& center_of_mass) {
  com_ = center_of_mass;
  const Eigen::Matrix<double, 6, kNozzles> m = ThrustToWrench(com_);
  // Pseudo-inverse (full row rank: 6 independent wrench directions from 12 nozzles).
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, kNozzles>> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& sv = svd.singularValues();
  Eigen::Matrix<double, kNozzles, 6> inv_s = Eigen::Matrix<double, kNozzles, 6>::Zero();
  for (int i = 0; i < 6; ++i) inv_s(i, i) = sv(i) > 1e-12 * sv(0) ? 1.0 / sv(i) : 0.0;
  wrench_to_thrust_ = svd.matrixV() * inv_s * svd.matrixU().transpose();
}

NozzleVector FamAllocator::Thrusts(const Input& wrench) const {
  NozzleVector t = wrench_to_thrust_ * wrench;
  // The pseudo-inverse spreads thrust over opposed nozzles on each axis; adding the same amount to all four
  // of an axis lies in the null space of the force and (by the nozzle layout) of the torque.
  for (const auto& group : kAxisGroups) {
    double lowest = 0.0;
    for (int n : group) lowest = std::min(lowest, t(n));
    for (int n : group) t(n) -= lowest;
  }
  return t;
}

Allocation FamAllocator::Allocate(const Input& wrench, double impeller_speed) const {
  Allocation a;
  a.thrust = Thrusts(wrench);
  if (!(impeller_speed > 0.0)) {
    a.impeller_off = true;
    a.positions.setConstant(kServoMax);
    return a;
  }
  const double min_cos = std::cos(kMaxOpenAngle);
  const double max_cos = std::cos(kMinOpenAngle);
  for (int m = 0; m < kModules; ++m) {
    const double dp = PlenumPressure(a.thrust, m, impeller_speed);
    for (int i = 0; i < kNozzlesPerModule; ++i) {
      const int n = m * kNozzlesPerModule + i;
      const double area = a.thrust(n) / (2.0 * kDischarge[n] * kDischarge[n] * dp);
      double c = (kIntakeHeight - area / (kFlapsPerNozzle * kWidths[i])) / kFlapLength;
      if (!(c >= min_cos)) {  // also catches NaN
        c = min_cos;
        ++a.clamped;
      } else if (c > max_cos) {
        c = max_cos;
      }
      a.positions(n) = (std::acos(c) - kMinOpenAngle) * kServoMax / (kMaxOpenAngle - kMinOpenAngle);
    }
  }
  a.positions = a.positions.cwiseMax(0.0).cwiseMin(kServoMax);
  return a;
}

BlowerOutput BlowerWrench(const NozzleVector& positions, const Eigen::Vector2d& impeller_speeds) {
  BlowerOutput out;
  NozzleVector area;
  for (int n = 0; n < kNozzles; ++n) area(n) = NozzleArea(n, NozzleAngle(positions(n)));
  for (int m = 0; m < kModules; ++m) {
    const double w = std::max(0.0, impeller_speeds(m));
    double s = 0.0;
    for (int i = 0; i < kNozzlesPerModule; ++i) {  // all six nozzles of the PMC share its plenum
      const int n = m * kNozzlesPerModule + i;
      s += 2.0 * area(n) * kDischarge[n];
    }
    const double dp = w * w * kRhoD2 * Cdp(SolvePlenumX(s));
    out.delta_pressure(m) = dp;
    for (int i = 0; i < kNozzlesPerModule; ++i) {
      const int n = m * kNozzlesPerModule + i;
      out.thrust(n) = 2.0 * area(n) * kDischarge[n] * kDischarge[n] * dp;
    }
  }
  static const Eigen::Matrix<double, 6, kNozzles> about_origin = ThrustToWrench(Eigen::Vector3d::Zero());
  out.wrench = about_origin * out.thrust;
  return out;
}

Input ShiftWrench(const Input& wrench, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  Input out = wrench;
  out.tail<3>() += (from - to).cross(wrench.head<3>());
  return out;
}

double MaxAlong(const FamAllocator& fam, const Input& direction, double impeller_speed) {
  if (!(impeller_speed > 0.0) || direction.isZero()) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (fam.Allocate(hi * direction, impeller_speed).clamped == 0) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) return lo;
  }
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (fam.Allocate(mid * direction, impeller_speed).clamped == 0 ? lo : hi) = mid;
  }
  return lo;
}

WrenchBox AchievableBox(const FamAllocator& fam, double impeller_speed, double torque_share) {
  WrenchBox box;
  if (!(impeller_speed > 0.0)) return box;
  torque_share = std::clamp(torque_share, 1e-3, 1.0 - 1e-3);
  Input axis_max;
  for (int j = 0; j < 6; ++j) {
    const Input e = Input::Unit(j);
    axis_max(j) = std::min(MaxAlong(fam, e, impeller_speed), MaxAlong(fam, -e, impeller_speed));
  }
  Input shape = axis_max;
  shape.head<3>() *= 1.0 - torque_share;
  shape.tail<3>() *= torque_share;
  const auto corners_fit = [&](double scale) {
    for (int c = 0; c < 64; ++c) {
      Input w;
      for (int j = 0; j < 6; ++j) w(j) = ((c >> j) & 1 ? 1.0 : -1.0) * scale * shape(j);
      if (fam.Allocate(w, impeller_speed).clamped > 0) return false;
    }
    return true;
  };
  double lo = 0.0, hi = 1.0 / std::max(1.0 - torque_share, torque_share);
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (corners_fit(mid) ? lo : hi) = mid;
  }
  box.force = lo * shape.head<3>();
  box.torque = lo * shape.tail<3>();
  return box;
}

}  // namespace fam
}  // namespace rattle
