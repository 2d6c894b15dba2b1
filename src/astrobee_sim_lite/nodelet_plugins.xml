<library path="lib/libastrobee_sim_lite_nodelets">
  <class name="astrobee_sim_lite/Sim" type="astrobee_sim_lite::SimNodelet" base_class_type="nodelet::Nodelet">
    <description>Lightweight 6-DOF Astrobee simulator speaking Astrobee's topics.</description>
  </class>
  <class name="astrobee_sim_lite/ScriptedWrench" type="astrobee_sim_lite::ScriptedWrenchNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Publishes a scripted body-wrench profile on gnc/ctl/command.</description>
  </class>
  <class name="astrobee_sim_lite/Viz" type="astrobee_sim_lite::VizNodelet" base_class_type="nodelet::Nodelet">
    <description>rviz markers for obstacles and the robot, and the truth path.</description>
  </class>
  <class name="astrobee_sim_lite/Fam" type="astrobee_sim_lite::FamNodelet" base_class_type="nodelet::Nodelet">
    <description>Stand-in for FSW's FAM: gnc/ctl/command to hw/pmc/command (nozzle positions, impeller speed).</description>
  </class>
  <class name="astrobee_sim_lite/Ctl" type="astrobee_sim_lite::CtlNodelet" base_class_type="nodelet::Nodelet">
    <description>Stand-in for FSW's controller: holds the pose while enabled; gnc/ctl/enable switches it.</description>
  </class>
  <class name="astrobee_sim_lite/Choreographer" type="astrobee_sim_lite::ChoreographerNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Stand-in for FSW's choreographer: latched mob/flight_mode and mob/inertia, mob/set_inertia.</description>
  </class>
</library>
