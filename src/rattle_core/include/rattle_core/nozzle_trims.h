#pragma once
// Per-robot nozzle trims, as FSW's PMC actuator applies them (hardware/pmc_actuator/src/pmc_actuator_nodelet/
// pmc_actuator_nodelet.cc Trim()): every commanded servo position x of a PMC's nozzle n is sent as
// x (255 - high - low) / 255 + low, in integer arithmetic, with the nozzle's low and high trims [counts]
// from the robot's config (astrobee/config/robots/<robot>.config: robot_stbd_nozzle_calibration and
// robot_port_nozzle_calibration, each {{6 low trims}, {6 high trims}}; the starboard PMC is FAM module 0).
// The null positions of a PMC timeout are not trimmed. ROS-free.

#include <array>
#include <string>

#include "rattle_core/fam_model.h"

namespace rattle {
namespace fam {

struct NozzleTrims {
  std::array<int, kNozzles> low{};   // [counts], nozzles 1-6 starboard, 7-12 port
  std::array<int, kNozzles> high{};  // [counts]
  bool Empty() const;
};

// FSW's Trim() of one position (0..255).
int TrimPosition(int position, int low, int high);
// Every nozzle's commanded position trimmed (positions rounded to counts first, as the command carries them).
NozzleVector TrimPositions(const NozzleVector& positions, const NozzleTrims& trims);

// The trims of an FSW robot config file. Throws rattle::SettingsError naming the file and the key when
// the file cannot be read, a key is missing, or a trim is outside 0..64 (FSW's MAX_TRIM).
NozzleTrims ReadFswNozzleTrims(const std::string& path);
// The same from the file's text (`source` names it in errors).
NozzleTrims ParseFswNozzleTrims(const std::string& text, const std::string& source);

}  // namespace fam
}  // namespace rattle
