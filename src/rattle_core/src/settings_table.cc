#include "rattle_core/settings_table.h"

#include <cmath>
#include <set>
#include <sstream>

#include "rattle_core/yaml_read.h"

namespace rattle {
namespace {

std::string Number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

void Check(const Range& range, double v, const std::string& path) {
  const std::string problem = range.Violation(v);
  if (!problem.empty()) throw SettingsError(path, problem);
}

}  // namespace

std::string Range::Violation(double v) const {
  if (!std::isfinite(v)) return "must be finite, got " + Number(v);
  const bool low = min_open ? !(v > min) : !(v >= min);
  const bool high = max_open ? !(v < max) : !(v <= max);
  if (!low && !high) return "";
  std::string want;
  if (std::isfinite(min) && std::isfinite(max)) {
    want = "in " + std::string(min_open ? "(" : "[") + Number(min) + ", " + Number(max) + (max_open ? ")" : "]");
  } else if (std::isfinite(min)) {
    want = std::string(min_open ? "> " : ">= ") + Number(min);
  } else {
    want = std::string(max_open ? "< " : "<= ") + Number(max);
  }
  return "must be " + want + ", got " + Number(v);
}

void SettingsTable::AddEntry(Entry entry) {
  if (Has(entry.key)) throw SettingsError(Path(entry.key), "declared twice in the settings table");
  entries_.push_back(std::move(entry));
}

void SettingsTable::Add(const std::string& key, double* field, Range range) {
  AddEntry({key, [field](const YAML::Node& n, const std::string& p) { *field = yaml::ReadDouble(n, p); },
            [field, range](const std::string& p) { Check(range, *field, p); }});
}

void SettingsTable::Add(const std::string& key, int* field, Range range) {
  AddEntry({key,
            [field](const YAML::Node& n, const std::string& p) {
              const std::int64_t v = yaml::ReadInt(n, p);
              if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
                yaml::Fail(p, "is out of the integer range");
              }
              *field = static_cast<int>(v);
            },
            [field, range](const std::string& p) { Check(range, *field, p); }});
}

void SettingsTable::Add(const std::string& key, std::size_t* field, Range range) {
  AddEntry({key,
            [field](const YAML::Node& n, const std::string& p) {
              const std::int64_t v = yaml::ReadInt(n, p);
              if (v < 0) yaml::Fail(p, "must be >= 0, got " + std::to_string(v));
              *field = static_cast<std::size_t>(v);
            },
            [field, range](const std::string& p) { Check(range, static_cast<double>(*field), p); }});
}

void SettingsTable::Add(const std::string& key, bool* field) {
  AddEntry({key, [field](const YAML::Node& n, const std::string& p) { *field = yaml::ReadBool(n, p); }, {}});
}

void SettingsTable::Add(const std::string& key, std::string* field, std::vector<std::string> choices) {
  AddEntry({key, [field](const YAML::Node& n, const std::string& p) { *field = yaml::ReadString(n, p); },
            [field, choices](const std::string& p) {
              if (choices.empty()) return;
              std::string list;
              for (const auto& c : choices) {
                if (c == *field) return;
                list += (list.empty() ? "" : ", ") + c;
              }
              throw SettingsError(p, "must be one of " + list + ", got '" + *field + "'");
            }});
}

void SettingsTable::Add(const std::string& key, std::vector<std::string>* field) {
  AddEntry({key, [field](const YAML::Node& n, const std::string& p) { *field = yaml::ReadStringList(n, p); }, {}});
}

void SettingsTable::Add(const std::string& key, std::vector<Eigen::Vector3d>* field) {
  AddEntry({key,
            [field](const YAML::Node& n, const std::string& p) {
              if (!n.IsSequence()) yaml::Fail(p, "must be a list of [x, y, z] lists");
              std::vector<Eigen::Vector3d> out;
              for (std::size_t i = 0; i < n.size(); ++i) out.push_back(yaml::ReadFixed<3>(n[i], yaml::Index(p, i)));
              *field = out;
            },
            {}});
}

void SettingsTable::AddVector(const std::string& key, int size, std::function<void(const Eigen::VectorXd&)> set,
                              std::function<Eigen::VectorXd()> get, Range range) {
  AddEntry({key, [set, size](const YAML::Node& n, const std::string& p) { set(yaml::ReadVector(n, p, size)); },
            [get, range](const std::string& p) {
              const Eigen::VectorXd v = get();
              for (int i = 0; i < v.size(); ++i) Check(range, v(i), yaml::Index(p, i));
            }});
}

void SettingsTable::AddCustom(const std::string& key, std::function<void(const YAML::Node&, const std::string&)> read) {
  AddEntry({key, std::move(read), {}});
}

void SettingsTable::Apply(const YAML::Node& map) const {
  if (!map || map.IsNull()) return;
  if (!map.IsMap()) throw SettingsError(prefix_.empty() ? "<root>" : prefix_, "must be a mapping of keys to values");
  std::set<std::string> seen;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) throw SettingsError(prefix_.empty() ? "<root>" : prefix_, "keys must be plain strings");
    const std::string key = kv.first.Scalar();
    if (!seen.insert(key).second) throw SettingsError(Path(key), "given twice in the same mapping");
    const Entry* entry = nullptr;
    for (const Entry& e : entries_) {
      if (e.key == key) entry = &e;
    }
    if (entry == nullptr) {
      std::string list;
      for (const Entry& e : entries_) list += (list.empty() ? "" : ", ") + e.key;
      throw SettingsError(Path(key), "unknown key (known here: " + list + ")");
    }
    if (kv.second.IsNull()) throw SettingsError(Path(key), "has no value");
    entry->read(kv.second, Path(key));
  }
}

void SettingsTable::Validate() const {
  for (const Entry& e : entries_) {
    if (e.validate) e.validate(Path(e.key));
  }
}

void SettingsTable::Load(const YAML::Node& map) const {
  Apply(map);
  Validate();
}

bool SettingsTable::ApplyKey(const YAML::Node& map, const std::string& key) const {
  if (!map || !map.IsMap() || !map[key]) return false;
  for (const Entry& e : entries_) {
    if (e.key == key) {
      if (map[key].IsNull()) throw SettingsError(Path(key), "has no value");
      e.read(map[key], Path(key));
      return true;
    }
  }
  throw SettingsError(Path(key), "is not a key of this table");
}

void SettingsTable::ValidateWith(const std::function<void()>& validate) const {
  try {
    validate();
  } catch (const SettingsError& e) {
    throw SettingsError(Path(e.key()), e.problem());
  }
}

std::vector<std::string> SettingsTable::Keys() const {
  std::vector<std::string> keys;
  for (const Entry& e : entries_) keys.push_back(e.key);
  return keys;
}

bool SettingsTable::Has(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return true;
  }
  return false;
}

std::string SettingsTable::Path(const std::string& key) const { return yaml::Join(prefix_, key); }

}  // namespace rattle
