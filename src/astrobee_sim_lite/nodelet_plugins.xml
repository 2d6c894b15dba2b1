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
</library>
