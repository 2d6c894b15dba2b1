#pragma once
// Parameter loading shared by the FSW stand-ins (Fam, Ctl, Choreographer): one settings table over the
// node's private parameters, and a bad configuration reported on diagnostics naming the key.

#include <ros/ros.h>

#include <functional>
#include <string>

#include "rattle_core/settings_table.h"

namespace astrobee_sim_lite {

// `describe` adds the node's keys (shutdown_on_error, read by the nodelet, is added here); `after`, when
// given, runs once the table has loaded and may throw rattle::SettingsError as well. On an error: *error
// names it, it is published on `diag` as `name`'s error status, and the result is false.
bool LoadStandInSettings(const ros::NodeHandle& pnh, const std::string& name, const ros::Publisher& diag,
                         const std::function<void(rattle::SettingsTable*)>& describe, std::string* error,
                         const std::function<void(const rattle::SettingsTable&)>& after = {});

}  // namespace astrobee_sim_lite
