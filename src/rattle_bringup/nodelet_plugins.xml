<library path="lib/librattle_bringup_nodelets">
  <class name="rattle_bringup/Recorder" type="rattle_bringup::RecorderNodelet" base_class_type="nodelet::Nodelet">
    <description>rattle_record's recorder inside a nodelet manager: the manager's topics into a bag, intraprocess.</description>
  </class>
</library>
