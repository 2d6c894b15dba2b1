<library path="lib/librattle_control_nodelet">
  <class name="rattle_control/Control" type="rattle_control::ControlNodelet" base_class_type="nodelet::Nodelet">
    <description>Robust tube MPC (translation) and quaternion PD (attitude): gnc/ctl/command at 62.5 Hz.</description>
  </class>
</library>
