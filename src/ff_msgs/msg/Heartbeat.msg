# Heartbeat of a node, carrying its current faults. Field for field Astrobee's ff_msgs/Heartbeat.

std_msgs/Header header       # stamp

string nodelet_manager       # name of the nodelet manager the node runs in

string node                  # name of the node publishing the heartbeat

ff_msgs/Fault[] faults       # faults currently occurring in the node
