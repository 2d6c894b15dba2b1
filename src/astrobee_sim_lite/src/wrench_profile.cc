#include "astrobee_sim_lite/wrench_profile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "rattle_core/yaml_read.h"

namespace astrobee_sim_lite {

WrenchProfile::WrenchProfile(std::vector<WrenchSegment> segments) : segments_(std::move(segments)) {}

rattle::Input WrenchProfile::At(double t) const {
  rattle::Input sum = rattle::Input::Zero();
  for (const WrenchSegment& s : segments_) {
    if (t >= s.t_start && t < s.t_end) sum += s.wrench;
  }
  return sum;
}

double WrenchProfile::EndTime() const {
  double end = 0.0;
  for (const WrenchSegment& s : segments_) end = std::max(end, s.t_end);
  return end;
}

}  // namespace astrobee_sim_lite

namespace astrobee_sim_lite {

std::vector<WrenchSegment> ReadWrenchSegments(const YAML::Node& rows, const std::string& path) {
  if (!rows || !rows.IsSequence()) {
    throw rattle::SettingsError(path, "must be a list of [t_start, t_end, Fx, Fy, Fz, tx, ty, tz]");
  }
  std::vector<WrenchSegment> segments;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string key = rattle::yaml::Index(path, i);
    const Eigen::Matrix<double, 8, 1> v = rattle::yaml::ReadFixed<8>(rows[i], key);
    if (!(v(1) > v(0))) throw rattle::SettingsError(key, "t_end must be greater than t_start");
    WrenchSegment s;
    s.t_start = v(0);
    s.t_end = v(1);
    s.wrench = v.tail<6>();
    segments.push_back(s);
  }
  return segments;
}

WrenchProfile LoadWrenchProfileFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw rattle::SettingsError(path, e.what());
  }
  return WrenchProfile(ReadWrenchSegments(root["segments"], path + ": segments"));
}

}  // namespace astrobee_sim_lite
