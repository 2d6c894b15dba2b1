#pragma once
// A scripted body-wrench profile: a sum of constant-wrench segments [t_start, t_end).

#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "rattle_core/rigid_body_model.h"

namespace astrobee_sim_lite {

struct WrenchSegment {
  double t_start = 0.0;                          // [s] sim time
  double t_end = 0.0;                            // [s] sim time, > t_start
  rattle::Input wrench = rattle::Input::Zero();  // [Fx Fy Fz (N), tx ty tz (N m)], body frame
};

class WrenchProfile {
 public:
  WrenchProfile() = default;
  explicit WrenchProfile(std::vector<WrenchSegment> segments);

  // Sum of the segments active at t.
  rattle::Input At(double t) const;

  // Latest segment end [s] (0 for an empty profile).
  double EndTime() const;

  const std::vector<WrenchSegment>& segments() const { return segments_; }

 private:
  std::vector<WrenchSegment> segments_;
};

// A YAML list of [t_start, t_end, Fx, Fy, Fz, tx, ty, tz] rows; throws rattle::SettingsError naming
// the bad row under `path`.
std::vector<WrenchSegment> ReadWrenchSegments(const YAML::Node& rows, const std::string& path);

// Reads `segments: [[t_start, t_end, Fx, Fy, Fz, tx, ty, tz], ...]` from a YAML file (the format the
// ScriptedWrench nodelet takes as rosparam). Throws rattle::SettingsError naming the bad row.
WrenchProfile LoadWrenchProfileFile(const std::string& path);

}  // namespace astrobee_sim_lite
