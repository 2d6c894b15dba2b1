#pragma once
// One table of settings keys per component, bound to the fields of its settings struct. The same
// table reads a YAML file, a scenario block or a node's ROS parameter tree (converted to YAML by
// rattle_ros/ros_params.h): unknown keys and wrong types are errors naming the key path, and
// Validate() checks every field's range on the values in force. The struct's in-class
// initialisers are the defaults; the table only knows keys, types and ranges.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "rattle_core/settings_error.h"

namespace rattle {

// The allowed interval of a number (applied to each element of a vector).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range Any() { return Range(); }
  static Range Positive() { return Range{0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range NonNegative() { return Range{0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range AtLeast(double v) { return Range{v, std::numeric_limits<double>::infinity(), false, false}; }
  static Range Between(double lo, double hi) { return Range{lo, hi, false, false}; }
  // Empty when `v` is finite and inside, else what is wrong ("must be > 0, got -1").
  std::string Violation(double v) const;
};

class SettingsTable {
 public:
  // `prefix` is put before every key in error messages: "" for a file, "/ns/node/" for ROS.
  explicit SettingsTable(std::string prefix = "") : prefix_(std::move(prefix)) {}

  void Add(const std::string& key, double* field, Range range = Range::Any());
  void Add(const std::string& key, int* field, Range range = Range::Any());
  void Add(const std::string& key, std::size_t* field, Range range = Range::NonNegative());
  void Add(const std::string& key, bool* field);
  // A string; when `choices` is not empty the value must be one of them.
  void Add(const std::string& key, std::string* field, std::vector<std::string> choices = {});
  void Add(const std::string& key, std::vector<std::string>* field);
  // A list of 3-vectors ([[x, y, z], ...]).
  void Add(const std::string& key, std::vector<Eigen::Vector3d>* field);
  template <int N>
  void Add(const std::string& key, Eigen::Matrix<double, N, 1>* field, Range range = Range::Any());
  // A key with its own reader (enums, structured lists); `read(node, path)` throws SettingsError.
  void AddCustom(const std::string& key, std::function<void(const YAML::Node&, const std::string&)> read);

  // Sets the fields of the keys present in the mapping `map` (null or empty: nothing). Throws
  // SettingsError for a key no entry knows or a value of the wrong type.
  void Apply(const YAML::Node& map) const;
  // Checks every entry's range on the current field values. Throws SettingsError.
  void Validate() const;
  // Apply, then Validate.
  void Load(const YAML::Node& map) const;
  // Sets only `key`'s field, when `map` has the key (for a key the others depend on, such as the
  // scenario file, read before the rest). Returns whether it was there.
  bool ApplyKey(const YAML::Node& map, const std::string& key) const;

  // Runs a struct's cross-field check (`validate` throws SettingsError with a bare field name) and
  // puts this table's prefix before the key of its error.
  void ValidateWith(const std::function<void()>& validate) const;

  std::vector<std::string> Keys() const;
  bool Has(const std::string& key) const;
  // prefix + key, as errors print it.
  std::string Path(const std::string& key) const;

 private:
  struct Entry {
    std::string key;
    std::function<void(const YAML::Node&, const std::string&)> read;
    std::function<void(const std::string&)> validate;  // may be empty
  };
  void AddEntry(Entry entry);
  void AddVector(const std::string& key, int size, std::function<void(const Eigen::VectorXd&)> set,
                 std::function<Eigen::VectorXd()> get, Range range);

  std::string prefix_;
  std::vector<Entry> entries_;
};

// Checks every range that `describe` declares for `settings` (on a copy: the table binds pointers).
// Throws SettingsError naming the first bad field.
template <typename Settings>
void ValidateRanges(const Settings& settings, void (*describe)(Settings*, SettingsTable*)) {
  Settings copy = settings;
  SettingsTable table;
  describe(&copy, &table);
  table.Validate();
}

template <int N>
void SettingsTable::Add(const std::string& key, Eigen::Matrix<double, N, 1>* field, Range range) {
  AddVector(
      key, N, [field](const Eigen::VectorXd& v) { *field = v; }, [field]() { return Eigen::VectorXd(*field); }, range);
}

}  // namespace rattle
