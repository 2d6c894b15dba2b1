#include "rattle_core/yaml_read.h"

#include <cmath>
#include <set>

namespace rattle {

SettingsError::SettingsError(const std::string& key, const std::string& problem)
    : std::runtime_error(key + ": " + problem), key_(key), problem_(problem) {}

namespace yaml {

std::string Join(const std::string& parent, const std::string& key) {
  if (parent.empty()) return key;
  // A ROS namespace prefix ("/node/") already ends in its separator.
  return parent.back() == '/' ? parent + key : parent + "." + key;
}

std::string Index(const std::string& parent, std::size_t i) { return parent + "[" + std::to_string(i) + "]"; }

void Fail(const std::string& key, const std::string& problem) { throw SettingsError(key, problem); }

void RequireMap(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) Fail(path.empty() ? "<root>" : path, "must be a mapping of keys to values");
}

void CheckKeys(const YAML::Node& map, const std::string& path, const std::set<std::string>& allowed) {
  RequireMap(map, path);
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) Fail(path.empty() ? "<root>" : path, "keys must be plain strings");
    const std::string key = kv.first.Scalar();
    // yaml-cpp keeps both entries of a repeated key and a lookup finds the first: refuse it.
    if (!seen.insert(key).second) Fail(Join(path, key), "given twice in the same mapping");
    if (allowed.count(key) == 0) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      Fail(Join(path, key), "unknown key (allowed here: " + list + ")");
    }
  }
}

double ReadDouble(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar()) Fail(path, "must be a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value) || node.Tag() == "!") {
    Fail(path, "must be a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) Fail(path, "must be finite, got '" + node.Scalar() + "'");
  return value;
}

bool ReadBool(const YAML::Node& node, const std::string& path) {
  bool value = false;
  if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<bool>::decode(node, value)) {
    Fail(path, "must be true or false");
  }
  return value;
}

std::int64_t ReadInt(const YAML::Node& node, const std::string& path) {
  long long value = 0;
  if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<long long>::decode(node, value)) {
    Fail(path, "must be an integer");
  }
  return value;
}

std::string ReadString(const YAML::Node& node, const std::string& path) {
  if (!node.IsScalar() || node.Scalar().empty()) Fail(path, "must be a non-empty string");
  return node.Scalar();
}

std::vector<std::string> ReadStringList(const YAML::Node& node, const std::string& path) {
  if (!node.IsSequence()) Fail(path, "must be a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) out.push_back(ReadString(node[i], Index(path, i)));
  return out;
}

Eigen::VectorXd ReadVector(const YAML::Node& node, const std::string& path, int size) {
  if (!node.IsSequence() || node.size() != static_cast<std::size_t>(size)) {
    Fail(path, "must be a list of " + std::to_string(size) + " numbers");
  }
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v(i) = ReadDouble(node[i], Index(path, i));
  return v;
}

YAML::Node Required(const YAML::Node& map, const std::string& path, const char* key) {
  const YAML::Node child = map[key];
  if (!child || child.IsNull()) Fail(Join(path, key), "is required");
  return child;
}

}  // namespace yaml
}  // namespace rattle
