#include "rattle_core/nozzle_trims.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <vector>

#include "rattle_core/settings_error.h"

namespace rattle {
namespace fam {

namespace {
constexpr int kMaxTrim = 64;  // pmc_actuator_nodelet.cc MAX_TRIM

// {{l1, ..., l6}, {h1, ..., h6}} assigned to `key`, as 12 integers.
std::vector<int> ReadCalibration(const std::string& text, const std::string& key, const std::string& source) {
  const std::regex assignment(key + R"(\s*=\s*\{\s*\{([^}]*)\}\s*,\s*\{([^}]*)\}\s*,?\s*\})");
  std::smatch m;
  if (!std::regex_search(text, m, assignment)) {
    throw SettingsError(source + ": " + key, "missing (expected {{6 low trims}, {6 high trims}})");
  }
  std::vector<int> out;
  for (int row = 1; row <= 2; ++row) {
    std::stringstream list(m[row].str());
    std::string item;
    int count = 0;
    while (std::getline(list, item, ',')) {
      if (item.find_first_not_of(" \t\n") == std::string::npos) continue;
      std::size_t used = 0;
      int v = 0;
      try {
        v = std::stoi(item, &used);
      } catch (const std::exception&) {
        throw SettingsError(source + ": " + key, "'" + item + "' is not an integer");
      }
      if (v < 0 || v > kMaxTrim) {
        throw SettingsError(source + ": " + key,
                            "trim " + std::to_string(v) + " outside 0.." + std::to_string(kMaxTrim));
      }
      out.push_back(v);
      ++count;
    }
    if (count != kNozzlesPerModule) {
      throw SettingsError(source + ": " + key, "each row needs 6 trims, got " + std::to_string(count));
    }
  }
  return out;
}
}  // namespace

bool NozzleTrims::Empty() const {
  return std::all_of(low.begin(), low.end(), [](int v) { return v == 0; }) &&
         std::all_of(high.begin(), high.end(), [](int v) { return v == 0; });
}

int TrimPosition(int position, int low, int high) { return position * (255 - high - low) / 255 + low; }

NozzleVector TrimPositions(const NozzleVector& positions, const NozzleTrims& trims) {
  NozzleVector out;
  for (int n = 0; n < kNozzles; ++n) {
    const int x = static_cast<int>(std::clamp(std::lround(positions(n)), 0L, 255L));
    out(n) = TrimPosition(x, trims.low[n], trims.high[n]);
  }
  return out;
}

NozzleTrims ParseFswNozzleTrims(const std::string& text, const std::string& source) {
  NozzleTrims trims;
  const std::vector<int> stbd = ReadCalibration(text, "robot_stbd_nozzle_calibration", source);
  const std::vector<int> port = ReadCalibration(text, "robot_port_nozzle_calibration", source);
  for (int i = 0; i < kNozzlesPerModule; ++i) {
    trims.low[i] = stbd[i];
    trims.high[i] = stbd[kNozzlesPerModule + i];
    trims.low[kNozzlesPerModule + i] = port[i];
    trims.high[kNozzlesPerModule + i] = port[kNozzlesPerModule + i];
  }
  return trims;
}

NozzleTrims ReadFswNozzleTrims(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SettingsError(path, "cannot read the robot config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return ParseFswNozzleTrims(buffer.str(), path);
}

}  // namespace fam
}  // namespace rattle
