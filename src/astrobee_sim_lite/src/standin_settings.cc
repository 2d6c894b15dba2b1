#include "astrobee_sim_lite/standin_settings.h"

#include <diagnostic_msgs/DiagnosticArray.h>

#include "rattle_ros/ros_diagnostics.h"
#include "rattle_ros/ros_params.h"

namespace astrobee_sim_lite {

bool LoadStandInSettings(const ros::NodeHandle& pnh, const std::string& name, const ros::Publisher& diag,
                         const std::function<void(rattle::SettingsTable*)>& describe, std::string* error,
                         const std::function<void(const rattle::SettingsTable&)>& after) {
  bool shutdown_on_error = true;  // read by the nodelet
  try {
    rattle::SettingsTable table(rattle::ParamPrefix(pnh));
    describe(&table);
    table.Add("shutdown_on_error", &shutdown_on_error);
    table.Load(rattle::PrivateParams(pnh));
    if (after) after(table);
  } catch (const rattle::SettingsError& e) {
    *error = e.what();
    diagnostic_msgs::DiagnosticArray array;
    array.status.push_back(rattle::ConfigErrorStatus(name, *error));
    diag.publish(array);
    return false;
  }
  return true;
}

}  // namespace astrobee_sim_lite
