<launch>
  <!-- The information-aware local planner nodelet, into an existing manager (default: the sim's). -->
  <arg name="ns" default=""/>
  <arg name="manager" default="rattle_manager"/>
  <arg name="scenario"/>
  <arg name="info_aware" default="true"/>
  <group ns="/$(arg ns)">
    <node pkg="nodelet" type="nodelet" name="local_planner" output="screen"
          args="load rattle_planner/LocalPlanner $(arg manager) --no-bond">
      <param name="scenario" value="$(arg scenario)"/>
      <param name="info_aware" value="$(arg info_aware)"/>
      <rosparam command="load" file="$(find rattle_planner)/config/local_planner.yaml"/>
    </node>
  </group>
</launch>
