// load_nodelet: `nodelet load` that exits once the manager has loaded the nodelet.
//   load_nodelet load TYPE MANAGER [--no-bond] [ARGS...]   (nodelet's own command line; ROS remappings and
//   __name as for any node: roslaunch's <node pkg="rattle_bringup" type="load_nodelet" args="load ..."> )
// nodelet's client stays up for the whole run, so that it can unload its nodelet when it is stopped. In
// simulation every such process is a node on sim time, subscribed to /clock: a run's 13 clients received
// each /clock over TCP, about 50 of a deterministic run's 68 context switches per navigation update and
// a sixth of its CPU. This loader asks the manager once, with the same request nodelet's client sends (its
// name, remappings and arguments), and exits: 0 when loaded, 1 with the manager's refusal otherwise. The
// nodelet then lives as long as its manager (a manager unloads its nodelets when it shuts down). There is
// no bond: `--no-bond` is accepted and implied.
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

int Usage(const char* what) {
  std::fprintf(stderr, "load_nodelet: %s\nusage: load_nodelet load TYPE MANAGER [--no-bond] [ARGS...]\n", what);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "load_nodelet", ros::init_options::NoSigintHandler);  // takes the remappings out
  const std::vector<std::string> args(argv, argv + argc);
  if (args.size() < 4 || args[1] != "load") return Usage("expects 'load TYPE MANAGER'");
  nodelet::NodeletLoad load;
  load.request.name = ros::this_node::getName();
  load.request.type = args[2];
  const std::string manager = args[3];
  for (std::size_t i = 4; i < args.size(); ++i) {
    if (args[i] != "--no-bond") load.request.my_argv.push_back(args[i]);
  }
  for (const auto& remap : ros::names::getRemappings()) {
    load.request.remap_source_args.push_back(remap.first);
    load.request.remap_target_args.push_back(remap.second);
  }

  ros::NodeHandle nh;
  ros::ServiceClient client = nh.serviceClient<nodelet::NodeletLoad>(manager + "/load_nodelet");
  client.waitForExistence();
  if (!client.call(load) || !load.response.success) {
    std::fprintf(stderr, "load_nodelet: manager %s did not load %s (%s); see the manager's log\n",
                 client.getService().c_str(), load.request.name.c_str(), load.request.type.c_str());
    return 1;
  }
  return 0;
}
