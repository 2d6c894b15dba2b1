# One occurring fault. Field for field Astrobee's ROS 1 ff_msgs/Fault.

time time_of_fault        # when the fault occurred

uint32 id                 # fault id (FSW fault table)

string msg                # why the fault occurred

ff_msgs/FaultData[] data  # data for fault analysis
