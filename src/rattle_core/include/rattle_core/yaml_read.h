#pragma once
// Strict YAML scalar and vector readers shared by the scenario parser and the settings tables:
// a quoted number is not a number, an integer key rejects 0.5, every error names its key path.
// All throw rattle::SettingsError.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "rattle_core/settings_error.h"

namespace rattle {
namespace yaml {

// "parent.key" (or "key" at the root).
std::string Join(const std::string& parent, const std::string& key);
// "parent[i]".
std::string Index(const std::string& parent, std::size_t i);

[[noreturn]] void Fail(const std::string& key, const std::string& problem);

void RequireMap(const YAML::Node& node, const std::string& path);
// Rejects keys of the mapping `map` not in `allowed`, listing the allowed ones.
void CheckKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed);

double ReadDouble(const YAML::Node& node, const std::string& path);
bool ReadBool(const YAML::Node& node, const std::string& path);
std::int64_t ReadInt(const YAML::Node& node, const std::string& path);
std::string ReadString(const YAML::Node& node, const std::string& path);  // non-empty
std::vector<std::string> ReadStringList(const YAML::Node& node, const std::string& path);
Eigen::VectorXd ReadVector(const YAML::Node& node, const std::string& path, int size);

template <int N>
Eigen::Matrix<double, N, 1> ReadFixed(const YAML::Node& node, const std::string& path) {
  return ReadVector(node, path, N);
}

// Applies `read(child, path)` to map[key] when present and not null.
template <typename Reader>
void Optional(const YAML::Node& map, const std::string& path, const char* key, Reader read) {
  const YAML::Node child = map[key];
  if (child && !child.IsNull()) read(child, Join(path, key));
}

// map[key], or a "is required" error.
YAML::Node Required(const YAML::Node& map, const std::string& path, const char* key);

}  // namespace yaml
}  // namespace rattle
