#pragma once
// The nodelet of every RATTLE node (library rattle_ros, header-only): it starts the node's FSW
// heartbeat (rattle_ros/heartbeat.h, named after the nodelet), builds the node's ROS class, hands it
// the heartbeat when the class has AttachHeartbeat(Heartbeat*), calls Initialize(nh, pnh, &error) at
// load and Start() when the class has one. A configuration error is logged as FATAL naming the
// problem and raised as INITIALIZATION_FAILED in the heartbeat (the node itself keeps reporting it on
// diagnostics); when the node's ~shutdown_on_error is true the manager shuts down, so a launch fails
// visibly. Each package's nodelet file is then one RATTLE_NODELET line.

#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "rattle_core/fault_table.h"
#include "rattle_ros/heartbeat.h"

namespace rattle {

template <class Node>
class NodeletHost : public nodelet::Nodelet {
 public:
  // `name` prefixes log lines; `shutdown_on_error` is the default of ~shutdown_on_error; `init_fault` is
  // the node's INITIALIZATION_FAILED id (rattle_core/fault_table.h).
  NodeletHost(std::string name, bool shutdown_on_error, std::uint32_t init_fault)
      : name_(std::move(name)), shutdown_on_error_(shutdown_on_error), init_fault_(init_fault) {}

 protected:
  Node& node() { return *node_; }

 private:
  template <class T, class = void>
  struct HasStart : std::false_type {};
  template <class T>
  struct HasStart<T, std::void_t<decltype(std::declval<T&>().Start())>> : std::true_type {};
  template <class T, class = void>
  struct HasHeartbeat : std::false_type {};
  template <class T>
  struct HasHeartbeat<T, std::void_t<decltype(std::declval<T&>().AttachHeartbeat(std::declval<Heartbeat*>()))>>
      : std::true_type {};

  void onInit() override {
    // FSW names a node's heartbeat after the nodelet, without the robot namespace.
    const std::string& full = getName();
    heartbeat_.Start(getNodeHandle(), full.substr(full.find_last_of('/') + 1));
    node_ = std::make_unique<Node>();
    if constexpr (HasHeartbeat<Node>::value) node_->AttachHeartbeat(&heartbeat_);
    std::string error;
    if (!node_->Initialize(getNodeHandle(), getPrivateNodeHandle(), &error)) {
      NODELET_FATAL_STREAM(name_ << ": configuration error: " << error);
      heartbeat_.Raise(init_fault_, "configuration error: " + error);
      if (getPrivateNodeHandle().param("shutdown_on_error", shutdown_on_error_)) ros::requestShutdown();
      return;
    }
    if constexpr (HasStart<Node>::value) node_->Start();
  }

  std::string name_;
  bool shutdown_on_error_;
  std::uint32_t init_fault_;
  Heartbeat heartbeat_;  // outlives node_ (declared first), which may hold a pointer to it
  std::unique_ptr<Node> node_;
};

}  // namespace rattle

// Defines the nodelet class NS::NAME hosting ROS_CLASS (log name LOG_NAME, default of
// ~shutdown_on_error SHUTDOWN, INITIALIZATION_FAILED id INIT_FAULT from rattle_core/fault_table.h) and
// exports it to pluginlib (include pluginlib/class_list_macros.hpp).
#define RATTLE_NODELET(NS, NAME, ROS_CLASS, LOG_NAME, SHUTDOWN, INIT_FAULT) \
  namespace NS {                                                            \
  class NAME final : public rattle::NodeletHost<ROS_CLASS> {                \
   public:                                                                  \
    NAME() : NodeletHost(LOG_NAME, SHUTDOWN, rattle::faults::INIT_FAULT) {} \
  };                                                                        \
  }                                                                         \
  PLUGINLIB_EXPORT_CLASS(NS::NAME, nodelet::Nodelet)
