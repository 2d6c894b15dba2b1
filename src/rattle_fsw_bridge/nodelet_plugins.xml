<library path="lib/librattle_fsw_bridge_nodelets">
  <class name="rattle_fsw_bridge/InverseFam" type="rattle_fsw_bridge::InverseFamNodelet" base_class_type="nodelet::Nodelet">
    <description>hw/pmc/command + mob/flight_mode + mob/inertia -> the applied wrench (rattle/applied_wrench).</description>
  </class>
  <class name="rattle_fsw_bridge/Handover" type="rattle_fsw_bridge::HandoverNodelet" base_class_type="nodelet::Nodelet">
    <description>Flight mode, PMC spin-up, gnc/ctl/enable: hands the FAM from FSW's controller to RATTLE's and back, with a command watchdog.</description>
  </class>
  <class name="rattle_fsw_bridge/InertiaRelay" type="rattle_fsw_bridge::InertiaRelayNodelet" base_class_type="nodelet::Nodelet">
    <description>On request (rattle/fsw/forward_inertia) RATTLE's mob/inertia_est to mob/set_inertia with FSW's centre of mass.</description>
  </class>
</library>
