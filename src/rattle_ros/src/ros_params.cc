#include "rattle_ros/ros_params.h"

#include <xmlrpcpp/XmlRpcValue.h>

#include <cstdio>

namespace rattle {
namespace {

YAML::Node ToYaml(XmlRpc::XmlRpcValue& v) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return YAML::Node(static_cast<bool>(v) ? "true" : "false");
    case XmlRpc::XmlRpcValue::TypeInt:
      return YAML::Node(std::to_string(static_cast<int>(v)));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      char buf[40];
      std::snprintf(buf, sizeof(buf), "%.17g", static_cast<double>(v));
      return YAML::Node(std::string(buf));
    }
    case XmlRpc::XmlRpcValue::TypeString: {
      YAML::Node node(static_cast<std::string>(v));
      node.SetTag("!");  // as a quoted scalar: a string, never a number
      return node;
    }
    case XmlRpc::XmlRpcValue::TypeArray: {
      YAML::Node seq(YAML::NodeType::Sequence);
      for (int i = 0; i < v.size(); ++i) seq.push_back(ToYaml(v[i]));
      return seq;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      YAML::Node map(YAML::NodeType::Map);
      for (auto& kv : v) map[kv.first] = ToYaml(kv.second);
      return map;
    }
    default:
      return YAML::Node(YAML::NodeType::Null);
  }
}

}  // namespace

YAML::Node PrivateParams(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue tree;
  if (!pnh.getParam(pnh.getNamespace(), tree) || tree.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
    return YAML::Node(YAML::NodeType::Map);
  }
  return ToYaml(tree);
}

std::string ParamPrefix(const ros::NodeHandle& pnh) { return pnh.getNamespace() + "/"; }

}  // namespace rattle
