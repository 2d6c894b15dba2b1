# Command from the force allocation module (FAM) to the two PMCs on hw/pmc/command.
# Field for field Astrobee's ff_hw_msgs/PmcCommand.

std_msgs/Header header        # stamp = command time, frame_id = body

ff_hw_msgs/PmcGoal[] goals    # [0] starboard PMC (nozzles 1-6), [1] port PMC (nozzles 7-12)
