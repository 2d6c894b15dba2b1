#include "astrobee_sim_lite/wrench_profile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <utility>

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

WrenchProfile LoadWrenchProfileFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const YAML::Node rows = root["segments"];
  if (!rows || !rows.IsSequence()) throw std::runtime_error(path + ": segments must be a list");
  std::vector<WrenchSegment> segments;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string key = path + ": segments[" + std::to_string(i) + "]";
    if (!rows[i].IsSequence() || rows[i].size() != 8) throw std::runtime_error(key + " must have 8 numbers");
    double v[8];
    for (int j = 0; j < 8; ++j) {
      try {
        v[j] = rows[i][j].as<double>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(key + "[" + std::to_string(j) + "] must be a number");
      }
      if (!std::isfinite(v[j])) throw std::runtime_error(key + "[" + std::to_string(j) + "] must be finite");
    }
    if (!(v[1] > v[0])) throw std::runtime_error(key + ": t_end must be greater than t_start");
    WrenchSegment s;
    s.t_start = v[0];
    s.t_end = v[1];
    for (int j = 0; j < 6; ++j) s.wrench(j) = v[2 + j];
    segments.push_back(s);
  }
  return WrenchProfile(segments);
}

}  // namespace astrobee_sim_lite
