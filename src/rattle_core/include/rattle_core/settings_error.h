#pragma once
// The one error type for configuration problems: a bad settings key, ROS parameter or scenario
// field. `key()` is the offending key path ("robot.truth.mass", "/local_planner/dt").

#include <stdexcept>
#include <string>

namespace rattle {

class SettingsError : public std::runtime_error {
 public:
  SettingsError(const std::string& key, const std::string& problem);
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string key_;
  std::string problem_;
};

}  // namespace rattle
