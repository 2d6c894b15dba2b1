#pragma once
// The ROS side of the settings pipeline (library rattle_ros): a node's private parameter tree
// as a YAML mapping, so the same SettingsTable that reads config files reads the parameter server.
// Strings stay strings (tagged as quoted: "5" is not a number), XmlRpc ints are integers, doubles
// keep 17 digits.

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

#include <string>

namespace rattle {

// Every parameter under pnh's namespace as a mapping (empty when there is none).
YAML::Node PrivateParams(const ros::NodeHandle& pnh);

// The prefix errors put before a key: "<pnh namespace>/".
std::string ParamPrefix(const ros::NodeHandle& pnh);

}  // namespace rattle
